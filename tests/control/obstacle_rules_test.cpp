// The obstacle detector's two rules for what the robot's own depth looks like when it is wrong:
// its shadow (a robot patch pushed back is explained, pulled forward is not) and space carving
// (what another camera sees through is not there; a real ball is), and no false obstacle at the
// true pose under the Kinect v2's ToF model (multipath, flying pixels).
#include "control/obstacle_detector.hpp"

#include "rendered_obstacles.hpp"
#include "sim/render/frame_memory.hpp"
#include "tracker/rendered_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <set>

namespace armsight::control {
namespace {

// ---- The robot's shadow and what another camera sees through -----------------------------

/// A patch of the left camera's robot pixels at a pose where the forearm's edge is in view
/// against the background: pushed back 8 cm, part of it lands more than robot_margin_m from
/// every link (behind a thin edge), so that only the shadow rule can explain it; pulled 15 cm
/// towards the camera, the front camera sees the background past it. Found by a scan of both
/// cameras at a few poses for windows where both hold (few do: the IRB 120 is thick enough that
/// 8 cm behind most of its surface is still within 5 cm of it).
class RenderedPatch : public Rendered {
 protected:
  static constexpr size_t kA = 1, kB = 0;  // r200_left has the patch, r200_front looks past it
  static void SetUpTestSuite() {
    Rendered::SetUpTestSuite();
    ObstacleConfig c;
    c.min_cluster_voxels = 2;
    small_ =
        std::make_unique<ObstacleDetector>(robot(), std::vector<KnownObject>{Table(*ideal_)}, c);
    q_ = Q({0, 60, -30, 0, 60, 0}) * (M_PI / 180);
    frames_ = std::make_unique<tracker::FrameSet>(ideal_->Render(q_, 0, 5));
    // The patch: the robot's pixels (within 5 mm of its mesh) of a 24 x 16 window.
    const tracker::DepthFrame& a = frames_->frames.at(kA);
    for (int v = 208; v < 224; ++v) {
      for (int u = 88; u < 112; ++u) {
        const float z = a.depth[Index(a, u, v)];
        if (z > 0 && MeshDistance(q_, Point(a, u, v, z)).first < 0.005)
          patch_.push_back(Index(a, u, v));
      }
    }
  }
  static void TearDownTestSuite() {
    small_.reset();
    frames_.reset();
    patch_.clear();
    Rendered::TearDownTestSuite();
  }
  static size_t Index(const tracker::DepthFrame& f, int u, int v) {
    return static_cast<size_t>(v) * f.intrinsics.width + u;
  }
  /// World point of pixel (u, v) of `f` at depth z (the rig's cameras have no distortion).
  static Eigen::Vector3d Point(const tracker::DepthFrame& f, int u, int v, double z) {
    const CameraIntrinsics& K = f.intrinsics;
    return f.T_world_camera * Eigen::Vector3d(z * (u - K.cx) / K.fx, z * (v - K.cy) / K.fy, z);
  }
  /// The frames with the patch moved by dz (m, > 0: away from camera A), and only camera A's
  /// frame unless `both`.
  static tracker::FrameSet Moved(float dz, bool both) {
    tracker::FrameSet s = *frames_;
    for (size_t i : patch_) s.frames[kA].depth[i] += dz;
    if (!both) s.frames.erase(s.frames.begin() + kB);
    return s;
  }

  static std::unique_ptr<ObstacleDetector> small_;
  static Eigen::VectorXd q_;
  static std::unique_ptr<tracker::FrameSet> frames_;
  static std::vector<size_t> patch_;
};
std::unique_ptr<ObstacleDetector> RenderedPatch::small_;
Eigen::VectorXd RenderedPatch::q_;
std::unique_ptr<tracker::FrameSet> RenderedPatch::frames_;
std::vector<size_t> RenderedPatch::patch_;

TEST_F(RenderedPatch, TheRobotsShadowExplainsWhatIsBehindItOnly) {
  ASSERT_EQ(frames_->frames.size(), 2u);
  ASSERT_GE(patch_.size(), 100u);
  ASSERT_EQ(small_->Detect(*frames_, q_).clusters, 0);
  // What makes the test able to fail: of the pixels the detector uses (every 2nd), the points
  // 8 cm behind the robot's surface that no other rule explains (farther than robot_margin_m
  // from the mesh, so from every surface sample; off the table; in the workspace) fill at least
  // two neighbouring voxels: a cluster, were it not for the shadow.
  const ObstacleConfig c;
  const KnownObject table = Table(*ideal_);
  const tracker::DepthFrame& a = frames_->frames[kA];
  std::set<std::array<int, 3>> voxels;
  for (size_t i : patch_) {
    const int u = static_cast<int>(i % a.intrinsics.width),
              v = static_cast<int>(i / a.intrinsics.width);
    if (u % c.pixel_stride != 0 || v % c.pixel_stride != 0) continue;
    const Eigen::Vector3d p = Point(a, u, v, a.depth[i] + 0.08f);
    if (MeshDistance(q_, p).first > c.robot_margin_m &&
        table.SignedDistance(p) > c.environment_margin_m && c.workspace.contains(p)) {
      voxels.insert({static_cast<int>(std::floor(p.x() / c.voxel_m)),
                     static_cast<int>(std::floor(p.y() / c.voxel_m)),
                     static_cast<int>(std::floor(p.z() / c.voxel_m))});
    }
  }
  bool neighbours = false;
  for (const auto& x : voxels) {
    for (const auto& y : voxels) {
      neighbours |= x != y && std::abs(x[0] - y[0]) <= 1 && std::abs(x[1] - y[1]) <= 1 &&
                    std::abs(x[2] - y[2]) <= 1;
    }
  }
  ASSERT_TRUE(neighbours) << voxels.size() << " voxels";

  // Behind the robot where it covers the image: the robot's own (ToF multipath) measurement.
  const ObstacleCloud behind = small_->Detect(Moved(0.08f, false), q_);
  EXPECT_EQ(behind.clusters, 0);
  EXPECT_TRUE(behind.points.empty());
  // In front of it: something between the camera and the robot, even with one camera.
  const ObstacleCloud in_front = small_->Detect(Moved(-0.15f, false), q_);
  EXPECT_EQ(in_front.clusters, 1);
  ASSERT_GE(in_front.points.size(), 2u);
  for (const Eigen::Vector3d& p : in_front.points)
    EXPECT_GT(MeshDistance(q_, p).first, c.robot_margin_m);
}

TEST_F(RenderedPatch, WhatAnotherCameraSeesThroughIsNotThere) {
  // The patch pulled 15 cm towards camera A: camera B sees the background past every point of
  // it, so it is A's artefact; without B it is an obstacle (as above).
  ASSERT_EQ(small_->Detect(Moved(-0.15f, false), q_).clusters, 1);
  const ObstacleCloud carved = small_->Detect(Moved(-0.15f, true), q_);
  EXPECT_EQ(carved.clusters, 0);
  EXPECT_TRUE(carved.points.empty());

  // A real object: a 6 cm ball 25 cm from the forearm towards camera A, so A sees it in front
  // of the robot; B sees it from the side. Each camera alone finds it, and together they still
  // do: what B sees of the ball is in front of what A saw, never past it.
  const LinkPoses T = ForwardKinematics(robot(), q_);
  const Eigen::Vector3d eye = frames_->frames[kA].T_world_camera.translation();
  const Eigen::Vector3d from = T[robot().LinkIndex("link_4")].translation();
  const Eigen::Vector3d centre = from + 0.25 * (eye - from).normalized();
  const double radius = 0.06;
  ASSERT_GT(MeshDistance(q_, centre).first, radius + 0.1);
  // In front of the robot for A: A's ray through the centre meets the robot farther on.
  {
    const tracker::DepthFrame& a = frames_->frames[kA];
    const CameraIntrinsics& K = a.intrinsics;
    const Eigen::Vector3d x = a.T_world_camera.inverse() * centre;
    const int u = static_cast<int>(std::lround(K.fx * x.x() / x.z() + K.cx)),
              v = static_cast<int>(std::lround(K.fy * x.y() / x.z() + K.cy));
    const float z = a.depth.at(Index(a, u, v));
    ASSERT_GT(z, x.z() + radius);
    ASSERT_LT(MeshDistance(q_, Point(a, u, v, z)).first, 0.005);
  }
  sim::Obstacle ball;
  ball.name = "ball";
  ball.shape = sim::Shape::Sphere(radius);
  ball.T_world_object = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
  ideal_->environment().obstacles = {ball};
  ideal_->RebuildScene();
  const tracker::FrameSet frames = ideal_->Render(q_, 0, 5);
  ideal_->environment().obstacles.clear();
  ideal_->RebuildScene();
  for (size_t only : {kA, kB}) {
    SCOPED_TRACE("camera " + std::to_string(only) + " alone");
    tracker::FrameSet one = frames;
    one.frames.erase(one.frames.begin() + (only == kA ? kB : kA));
    EXPECT_EQ(small_->Detect(one, q_).clusters, 1);
  }
  const ObstacleCloud both = small_->Detect(frames, q_);
  EXPECT_EQ(both.clusters, 1);
  ASSERT_GE(both.points.size(), 4u);
  for (const Eigen::Vector3d& p : both.points)
    EXPECT_LT((p - centre).norm(), radius + 0.03);  // only the ball
}

// ---- Time-of-Flight: no false obstacles at the true pose -----------------------------------

/// The tof_2x rig (two Kinect v2 in the paper's layout, the rig's own ToF model: noise, flying
/// pixels, multipath), the default config. Poses within the paper_2xr200 trajectory's sine
/// segment (working pose [20, 25, -15, 0, 40, 0] deg, wrist +-30 deg, joint 5 +-15 deg).
class RenderedTof : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::KeepFrameMemory();  // as armsight's main(): a ToF frame set renders ~5x faster
    world_ = std::make_unique<tracker::test::RenderedWorld>("tof_2x.yaml");
    detector_ = std::make_unique<ObstacleDetector>(
        world_->robot(), std::vector<KnownObject>{Rendered::Table(*world_)}, ObstacleConfig{});
  }
  static void TearDownTestSuite() {
    detector_.reset();
    world_.reset();
  }
  static void ExpectNothing(std::initializer_list<double> q_deg,
                            std::initializer_list<std::uint64_t> seeds) {
    Eigen::VectorXd q(6);
    int i = 0;
    for (double x : q_deg) q[i++] = x * M_PI / 180;
    for (std::uint64_t seed : seeds) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      const tracker::FrameSet frames = world_->Render(q, 0, seed);
      const ObstacleCloud out = detector_->Detect(frames, q);
      EXPECT_GT(out.observed, 10000);
      EXPECT_EQ(out.clusters, 0) << out.points.size() << " voxels";
    }
  }
  static std::unique_ptr<tracker::test::RenderedWorld> world_;
  static std::unique_ptr<ObstacleDetector> detector_;
};
std::unique_ptr<tracker::test::RenderedWorld> RenderedTof::world_;
std::unique_ptr<ObstacleDetector> RenderedTof::detector_;

TEST_F(RenderedTof, NothingAtTheWorkingPose) { ExpectNothing({20, 25, -15, 0, 40, 0}, {1, 2, 3}); }
TEST_F(RenderedTof, NothingWithTheWristTurnedUp) {
  ExpectNothing({20, 25, -15, 30, 55, 0}, {4, 5, 6});
}
TEST_F(RenderedTof, NothingWithTheWristTurnedDown) {
  ExpectNothing({20, 25, -15, -30, 25, 0}, {7, 8, 9});
}

}  // namespace
}  // namespace armsight::control
