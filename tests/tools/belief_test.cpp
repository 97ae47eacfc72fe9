// The tracker's belief (tools/harness/scenario/belief.hpp): seeded camera errors of exactly the
// configured size, explicit offsets composed exactly, capture delays rendered at their own instant
// (two routes to one frame), latency scored against the later truth, exact messages for bad values,
// and the accuracy a wrong belief costs.
#include "harness/scenario/belief.hpp"
#include "harness/jobs/run_job.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "harness/pipeline/sim_frames.hpp"
#include "sim/render/scene_builder.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace armsight::harness {
namespace {

using test::ErrorOf;
using test::TempDir;

std::string Static() { return test::PaperStaticScenario(); }
std::string Moving() { return test::PaperScenario(); }

double AngleBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(Belief, AbsentOrZeroIsTheTruth) {
  const Scenario s = LoadScenario(Static());
  EXPECT_TRUE(s.belief.IsTruth());
  const Scenario z =
      LoadScenario(Static(), {"belief.extrinsics.error_mm=0", "belief.time.latency_s=0"});
  EXPECT_TRUE(z.belief.IsTruth());
  const auto b = ResolveBelief(z.belief, z.cameras, z.seed);
  ASSERT_EQ(b.size(), z.cameras.size());
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_TRUE(b[i].T_world_camera.isApprox(z.cameras[i].T_world_camera, 0));
    EXPECT_EQ(b[i].intrinsics.fx, z.cameras[i].intrinsics.fx);
    EXPECT_EQ(b[i].capture_delay_s, 0.0);
  }
}

TEST(Belief, SeededErrorsHaveExactlyTheirSizeAndDifferPerCameraAndSeed) {
  const std::vector<std::string> set = {
      "belief.extrinsics.error_mm=3", "belief.extrinsics.error_deg=0.5",
      "belief.intrinsics.focal_error_pct=2", "belief.intrinsics.principal_point_error_px=1.5"};
  const Scenario s = LoadScenario(Static(), set);
  const auto b = ResolveBelief(s.belief, s.cameras, s.seed);
  ASSERT_EQ(b.size(), 2u);
  for (size_t i = 0; i < b.size(); ++i) {
    const Eigen::Isometry3d T_true_believed =
        s.cameras[i].T_world_camera.inverse() * b[i].T_world_camera;
    EXPECT_NEAR(T_true_believed.translation().norm(), 3e-3, 1e-12);
    EXPECT_NEAR(AngleBetween(s.cameras[i].T_world_camera, b[i].T_world_camera), 0.5 * M_PI / 180,
                1e-12);
    EXPECT_NEAR(b[i].pose_error_m, 3e-3, 1e-12);
    EXPECT_NEAR(std::abs(b[i].intrinsics.fx / s.cameras[i].intrinsics.fx - 1), 0.02, 1e-12);
    EXPECT_DOUBLE_EQ(b[i].intrinsics.fx / s.cameras[i].intrinsics.fx,
                     b[i].intrinsics.fy / s.cameras[i].intrinsics.fy);
    EXPECT_NEAR(std::hypot(b[i].intrinsics.cx - s.cameras[i].intrinsics.cx,
                           b[i].intrinsics.cy - s.cameras[i].intrinsics.cy),
                1.5, 1e-9);
  }
  // Two cameras, two directions; the same seed, the same draw; another seed, another.
  EXPECT_FALSE(b[0].T_world_camera.translation().isApprox(
      s.cameras[0].T_world_camera.translation() +
          (b[1].T_world_camera.translation() - s.cameras[1].T_world_camera.translation()),
      1e-6));
  const auto again = ResolveBelief(s.belief, s.cameras, s.seed);
  EXPECT_TRUE(again[0].T_world_camera.isApprox(b[0].T_world_camera, 0));
  const auto other = ResolveBelief(s.belief, s.cameras, s.seed + 1);
  EXPECT_FALSE(other[0].T_world_camera.isApprox(b[0].T_world_camera, 1e-9));
}

TEST(Belief, ExplicitOffsetsAreComposedInTheCameraFrame) {
  const Scenario s = LoadScenario(
      Static(),
      {"belief.cameras.r200_left.xyz_mm=[0, 0, 5]", "belief.cameras.r200_left.rpy_deg=[0, 0, 90]",
       "belief.cameras.r200_left.fx_scale=1.01", "belief.cameras.r200_left.cx_px=-2",
       "belief.cameras.r200_left.time_offset_s=0.004", "belief.time.stagger_s=0.001"});
  const auto b = ResolveBelief(s.belief, s.cameras, s.seed);
  const sim::CameraConfig& left = s.cameras[1];
  ASSERT_EQ(left.name, "r200_left");
  // 5 mm along the optical axis (z forward), then 90 deg about it.
  const Eigen::Vector3d expected_position = left.T_world_camera * Eigen::Vector3d(0, 0, 0.005);
  EXPECT_LT((b[1].T_world_camera.translation() - expected_position).norm(), 1e-12);
  EXPECT_LT((b[1].T_world_camera.linear() * Eigen::Vector3d::UnitX() -
             left.T_world_camera.linear() * Eigen::Vector3d::UnitY())
                .norm(),
            1e-12);
  EXPECT_DOUBLE_EQ(b[1].intrinsics.fx, left.intrinsics.fx * 1.01);
  EXPECT_DOUBLE_EQ(b[1].intrinsics.fy, left.intrinsics.fy);
  EXPECT_DOUBLE_EQ(b[1].intrinsics.cx, left.intrinsics.cx - 2);
  EXPECT_DOUBLE_EQ(b[1].capture_delay_s, 0.001 + 0.004);  // stagger x index 1, plus its own
  // The other camera: only its stagger (index 0: none).
  EXPECT_TRUE(b[0].T_world_camera.isApprox(s.cameras[0].T_world_camera, 0));
  EXPECT_EQ(b[0].capture_delay_s, 0.0);
}

TEST(Belief, BadValuesNameTheirKey) {
  TempDir dir;
  test::WriteText(dir / "s.yaml",
                  "extends: " + Static() + "\nbelief:\n  extrinsics: {error_mm: -1}\n");
  EXPECT_EQ(ErrorOf([&] { LoadScenario(dir / "s.yaml"); }),
            dir / "s.yaml" + ":3: belief.extrinsics.error_mm: expected >= 0, got -1");
  test::WriteText(dir / "t.yaml",
                  "extends: " + Static() + "\nbelief:\n  cameras:\n    nope: {cx_px: 1}\n");
  const std::string e = ErrorOf([&] { LoadScenario(dir / "t.yaml"); });
  EXPECT_NE(e.find(":4: belief.cameras.nope: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("r200_front, r200_left"), std::string::npos) << e;
  test::WriteText(dir / "u.yaml", "extends: " + Static() + "\nbelief:\n  time: {latency: 0.1}\n");
  const std::string u = ErrorOf([&] { LoadScenario(dir / "u.yaml"); });
  EXPECT_NE(u.find(":3: belief.time.latency: unknown key (did you mean 'latency_s'?)"),
            std::string::npos)
      << u;
  EXPECT_NE(ErrorOf([&] {
              LoadScenario(Static(), {"belief.cameras.r200_left.fx_scale=0"});
            }).find("belief.cameras.r200_left.fx_scale: expected > 0, got 0"),
            std::string::npos);
}

// Two routes to one frame: the source's frame of a camera that captures 40 ms late equals a
// capture made directly at t + 40 ms; the frame carries the believed pose and the set's stamp.
TEST(Belief, ADelayedCameraCapturesTheRobotAtItsOwnInstant) {
  const Scenario s =
      LoadScenario(Moving(), {"duration_s=0.3", "belief.cameras.r200_left.time_offset_s=0.04",
                              "belief.cameras.r200_left.xyz_mm=[1, 0, 0]"});
  SimFrameSource source(s);
  std::optional<tracker::FrameSet> set;
  for (int k = 0; k <= 12; ++k) set = source.Next();  // frame 12: t = 0.2 s, the robot moving
  ASSERT_TRUE(set);
  const double t = 12 / s.cameras[0].rate_hz;
  EXPECT_DOUBLE_EQ(set->time, t);
  sim::Renderer renderer;
  sim::Scene scene = sim::BuildScene(s.robot, s.environment);
  sim::JointState unused;
  const sim::ScenePoser pose = TruthPoser(s, unused);
  std::vector<const sim::CameraConfig*> all;
  for (const auto& c : s.cameras) all.push_back(&c);
  const sim::CapturedFrame late = sim::CaptureFrame(renderer, scene, pose, s.cameras[1], t + 0.04,
                                                    sim::FrameSeed(s.seed, 1, 12), all);
  const sim::CapturedFrame on_time =
      sim::CaptureFrame(renderer, scene, pose, s.cameras[1], t, sim::FrameSeed(s.seed, 1, 12), all);
  EXPECT_EQ(set->frames[1].depth, late.depth);
  EXPECT_NE(set->frames[1].depth, on_time.depth);  // the robot moved in those 40 ms
  EXPECT_DOUBLE_EQ(set->frames[1].time, t);        // stamped with the set's instant
  const auto b = ResolveBelief(s.belief, s.cameras, s.seed);
  EXPECT_TRUE(set->frames[1].T_world_camera.isApprox(b[1].T_world_camera, 0));
  EXPECT_TRUE(source.Cameras()[1].T_world_camera.isApprox(b[1].T_world_camera, 0));
  const sim::CapturedFrame front =
      sim::CaptureFrame(renderer, scene, pose, s.cameras[0], t, sim::FrameSeed(s.seed, 0, 12), all);
  EXPECT_EQ(set->frames[0].depth, front.depth);  // the other camera: on time
}

TEST(Belief, LockstepScoresALatencyAgainstTheLaterTruth) {
  TempDir dir;
  const Scenario s = LoadScenario(Moving(), {"duration_s=0.5", "belief.time.latency_s=0.05"});
  RunOptions o;
  o.overlays = 0;
  RunScenario(s, dir / "run", o);
  const auto rows = test::ReadCsv(dir / "run/frames.csv");
  ASSERT_GT(rows.size(), 10u);
  const auto& header = rows[0];
  const size_t t_col = std::find(header.begin(), header.end(), "t") - header.begin();
  const size_t q_col = std::find(header.begin(), header.end(), "q_true_2") - header.begin();
  ASSERT_LT(q_col, header.size());
  for (size_t r = 1; r < rows.size(); ++r) {
    const double t = std::stod(rows[r][t_col]);
    EXPECT_NEAR(std::stod(rows[r][q_col]), s.trajectory->Position(t + 0.05)[1] * 180 / M_PI, 1e-3)
        << "t = " << t;
  }
}

// What a wrong belief costs: the same frames, the tracker told a camera pose 10 mm and 1 deg off
// or a 30 ms latency, scores worse than told the truth.
TEST(Belief, AWrongBeliefCostsAccuracy) {
  TempDir dir;
  RunOptions o;
  o.overlays = 0;
  const std::vector<std::string> base = {"duration_s=1"};
  const RunSummary truth = RunScenario(LoadScenario(Moving(), base), dir / "truth", o);
  auto with = [&](const std::string& set) {
    std::vector<std::string> v = base;
    v.push_back(set);
    return v;
  };
  const RunSummary pose =
      RunScenario(LoadScenario(Moving(), with("belief.extrinsics.error_mm=10")), dir / "pose", o);
  const RunSummary angle =
      RunScenario(LoadScenario(Moving(), with("belief.extrinsics.error_deg=1")), dir / "angle", o);
  EXPECT_GT(pose.tcp_rms_mm, truth.tcp_rms_mm + 2.0)
      << truth.tcp_rms_mm << " vs " << pose.tcp_rms_mm;
  EXPECT_GT(angle.joint_rms_deg_mean, truth.joint_rms_deg_mean + 0.1)
      << truth.joint_rms_deg_mean << " vs " << angle.joint_rms_deg_mean;
  const nlohmann::json j = nlohmann::json::parse(test::ReadText(dir / "pose/summary.json"));
  ASSERT_TRUE(j.contains("belief"));
  EXPECT_NEAR(j["belief"]["cameras"][0]["pose_error_mm"].get<double>(), 10.0, 1e-9);
  const nlohmann::json t = nlohmann::json::parse(test::ReadText(dir / "truth/summary.json"));
  EXPECT_FALSE(t.contains("belief"));  // the truth: summary.json as before
}

}  // namespace
}  // namespace armsight::harness
