#include "sim/cameras/camera_capture.hpp"

#include "robots/kinematics.hpp"
#include "robots/urdf_loader.hpp"
#include "sim/render/scene_builder.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace armsight::sim {
namespace {

struct World {
  RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  Environment env;
  Scene scene;
  std::vector<CameraConfig> rig =
      LoadRig(armsight::test::SourceDir() + "/scenarios/rigs/paper_2xr200.yaml");
  Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, 0.4, -0.2, 0.5, 0.7, 0.0).finished();
  World() { scene = BuildScene(robot, env); }
  ScenePoser Poser(double speed = 0) {
    return [this, speed](Scene& s, double t) {
      Eigen::VectorXd qt = q;
      qt[0] += speed * t;  // joint 1 turning at `speed` rad/s
      PoseScene(s, robot, ForwardKinematics(robot, qt), env, t);
    };
  }
};

TEST(CameraCapture, IdealSensorReportsTheExactView) {
  World w;
  CameraConfig cam = w.rig[0];
  cam.sensor = SensorPreset("ideal");
  Renderer r;
  const CapturedFrame f = CaptureFrame(r, w.scene, w.Poser(), cam, 0.0, 1);
  ASSERT_EQ(f.depth.size(), f.truth.depth.size());
  EXPECT_TRUE(f.depth == f.truth.depth);
  std::set<std::uint16_t> labels(f.truth.label.begin(), f.truth.label.end());
  for (int link = 1; link <= 5; ++link)
    EXPECT_TRUE(labels.count(kFirstLinkLabel + link)) << "link_" << link << " not seen";
  EXPECT_TRUE(labels.count(kTableLabel));
}

TEST(CameraCapture, R200FrameIsNoisyDeterministicAndSeeded) {
  World w;
  Renderer r;
  const CameraConfig& cam = w.rig[0];
  const CapturedFrame a = CaptureFrame(r, w.scene, w.Poser(), cam, 0.1, FrameSeed(7, 0, 3));
  const CapturedFrame b = CaptureFrame(r, w.scene, w.Poser(), cam, 0.1, FrameSeed(7, 0, 3));
  const CapturedFrame c = CaptureFrame(r, w.scene, w.Poser(), cam, 0.1, FrameSeed(8, 0, 3));
  EXPECT_TRUE(a.depth == b.depth);
  EXPECT_FALSE(a.depth == c.depth);
  // Noise of the order of the model (sigma ~ 2.7 mm at 1 m, ~6 mm at 1.5 m), holes at shadows
  // and edges, nothing where the exact view saw nothing.
  double sum2 = 0;
  int both = 0, holes = 0, invented = 0;
  for (size_t k = 0; k < a.depth.size(); ++k) {
    const bool truth = a.truth.depth[k] > 0, seen = a.depth[k] > 0;
    if (truth && seen) {
      const double e = a.depth[k] - a.truth.depth[k];
      sum2 += e * e;
      ++both;
    }
    holes += truth && !seen;
    invented += !truth && seen;
  }
  ASSERT_GT(both, 1000);
  const double rms = std::sqrt(sum2 / both);
  EXPECT_GT(rms, 0.002);
  EXPECT_LT(rms, 0.02);
  EXPECT_GT(holes, 0);
  EXPECT_EQ(invented, 0);
}

TEST(CameraCapture, MotionSmearsOnlyWhenMoving) {
  World w;
  Renderer r;
  CameraConfig cam = w.rig[1];
  cam.sensor.structured_light.noise = false;  // isolate the motion effect
  const CapturedFrame still = CaptureFrame(r, w.scene, w.Poser(0.0), cam, 0.0, 1);
  const CapturedFrame moving = CaptureFrame(r, w.scene, w.Poser(3.0), cam, 0.0, 1);  // ~170 deg/s
  int still_holes = 0, moving_holes = 0;
  for (size_t k = 0; k < still.depth.size(); ++k) {
    still_holes += still.truth.depth[k] > 0 && still.depth[k] == 0;
    moving_holes += moving.truth.depth[k] > 0 && moving.depth[k] == 0;
  }
  EXPECT_GT(moving_holes, still_holes + 20);
}

// Two routes to one ToF frame: from the renderer's views, whose hit spans let the model skip the
// pixels no view saw (sim/sensors/tof.cpp, ReachedColumns), and from the same views without them.
// The robot turns, so the four phase views differ and both the static and the moving pixels count.
// A second frame from recycled views (Renderer::Recycle) is the fresh renderer's too.
TEST(CameraCapture, AToFFrameFromTheViewsHitSpansIsTheFrameWithoutThem) {
  World w;
  CameraConfig cam = LoadRig(armsight::test::SourceDir() + "/scenarios/rigs/tof_2x.yaml")[0];
  const ViewRequest req = RequiredViews(cam.sensor);
  ASSERT_GT(req.supersample, 1);
  const CameraIntrinsics K_render = SupersampledIntrinsics(cam.intrinsics, req.supersample);
  Renderer r;
  std::vector<DepthView> views, bare;
  for (double t : ExposureSubTimes(req, 0.2)) {
    w.Poser(3.0)(w.scene, t);
    views.push_back(r.Render(w.scene, K_render, cam.T_world_camera, t));
    bare.push_back(views.back());
    bare.back().hit_span.clear();
  }
  SensorInputs with, without;
  with.supersample = without.supersample = req.supersample;
  for (size_t k = 0; k < views.size(); ++k) {
    ASSERT_EQ(views[k].hit_span.size(), static_cast<size_t>(K_render.height));
    with.exposure.push_back(&views[k]);
    without.exposure.push_back(&bare[k]);
  }
  const std::vector<float> a = SimulateDepth(cam.sensor, cam.intrinsics, with, 5);
  const std::vector<float> b = SimulateDepth(cam.sensor, cam.intrinsics, without, 5);
  EXPECT_GT(std::count_if(a.begin(), a.end(), [](float z) { return z > 0; }), 5000);
  EXPECT_TRUE(a == b);
  Renderer fresh;
  const CapturedFrame once =
      CaptureFrame(r, w.scene, w.Poser(3.0), cam, 0.4, 9);  // r's views were handed back
  const CapturedFrame again = CaptureFrame(r, w.scene, w.Poser(3.0), cam, 0.4, 9);
  const CapturedFrame first = CaptureFrame(fresh, w.scene, w.Poser(3.0), cam, 0.4, 9);
  EXPECT_TRUE(once.depth == first.depth);
  EXPECT_TRUE(again.depth == first.depth);
}

TEST(CameraCapture, FrameSeedsDiffer) {
  std::set<std::uint64_t> seeds;
  for (int c = 0; c < 3; ++c) {
    for (int f = 0; f < 100; ++f) seeds.insert(FrameSeed(1, c, f));
  }
  EXPECT_EQ(seeds.size(), 300u);
}

}  // namespace
}  // namespace armsight::sim
