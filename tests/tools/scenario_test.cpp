// Scenario files (tools/harness/scenario/scenario.hpp, scenario_tree.hpp): `extends`, `--set`, the
// bundled scenarios, and messages that name the file, line and key.
#include "harness/scenario/scenario.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight::harness {
namespace {

using test::TempDir;
using test::WriteText;

std::string ErrorOf(const std::string& path, const std::vector<std::string>& set = {}) {
  try {
    LoadScenario(path, set);
  } catch (const std::exception& e) { return e.what(); }
  return "(no error)";
}

TEST(Scenario, BundledScenariosLoad) {
  for (const char* name :
       {"paper_2xr200", "paper_2xr200_static", "paper_2xr200_static_precise", "tof_2x",
        "three_cameras_60deg", "occlusion_human_arm", "occlusion_tcp_negative_y", "fast_motion"}) {
    const Scenario s = LoadScenario(test::SourceDir() + "/scenarios/" + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_GE(s.cameras.size(), 2u) << name;
    EXPECT_GT(s.duration_s, 0) << name;
    EXPECT_EQ(s.tracker.config.method, "articulated") << name;
    EXPECT_FALSE(s.timing.realtime) << name;
    EXPECT_EQ(s.scored_joints, (std::vector<int>{0, 1, 2, 3, 4}))
        << name;  // bare flange: joint 6 unscored
  }
  const Scenario tof = LoadScenario(test::SourceDir() + "/scenarios/tof_2x.yaml");
  EXPECT_EQ(tof.cameras[0].sensor.type, sim::SensorType::kTof);
  const Scenario three = LoadScenario(test::SourceDir() + "/scenarios/three_cameras_60deg.yaml");
  EXPECT_EQ(three.cameras.size(), 3u);
  const Scenario still = LoadScenario(test::SourceDir() + "/scenarios/paper_2xr200_static.yaml");
  EXPECT_DOUBLE_EQ(still.duration_s, 3.0);
  EXPECT_TRUE(still.trajectory->Position(2.0).isZero());
  const Scenario arm = LoadScenario(test::SourceDir() + "/scenarios/occlusion_human_arm.yaml");
  ASSERT_EQ(arm.environment.occluders.size(), 1u);
  EXPECT_TRUE(
      arm.environment.table.enabled);  // inherited from paper_2xr200.yaml, merged key by key
}

TEST(Scenario, ExtendsMergesMapsAndResolvesPathsPerFile) {
  TempDir dir;
  // The base lives elsewhere; its relative robot path and rig must still resolve against it.
  const std::string base = dir / "base/base.yaml";
  WriteText(dir / "base/rig.yaml",
            test::ReadText(test::SourceDir() + "/scenarios/rigs/paper_2xr200.yaml"));
  WriteText(
      base,
      "name: base\nrobot: {path: " + test::BundledRobot() +
          "}\nrig: rig.yaml\n"
          "joints_deg: [0, 10, 0, 0, 0, 0]\ntracker: {method: paper, paper: {max_iterations: 50}}\n"
          "duration_s: 2\nseed: 4\n");
  WriteText(dir / "child.yaml",
            "extends: base/base.yaml\nname: child\ntracker: {paper: {max_iterations: 20}}\n"
            "timing: {mode: realtime, slowdown: 3}\n");
  const Scenario s = LoadScenario(dir / "child.yaml");
  EXPECT_EQ(s.name, "child");
  EXPECT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.tracker.config.method, "paper");           // from the base
  EXPECT_EQ(s.tracker.config.paper.max_iterations, 20);  // overridden inside the same map
  EXPECT_TRUE(s.timing.realtime);
  EXPECT_DOUBLE_EQ(s.timing.slowdown, 3.0);
  EXPECT_EQ(s.seed, 4u);
  EXPECT_NEAR(s.trajectory->Position(1.0)[1], 10 * M_PI / 180, 1e-12);
  // --set over everything, with list indices and YAML values.
  const Scenario t = LoadScenario(dir / "child.yaml",
                                  {"tracker.method=articulated", "seed=9", "joints_deg.1=20",
                                   "tracker.articulated.max_iterations=3", "timing.mode=lockstep"});
  EXPECT_EQ(t.tracker.config.method, "articulated");
  EXPECT_EQ(t.tracker.config.articulated.max_iterations, 3);
  EXPECT_EQ(t.seed, 9u);
  EXPECT_FALSE(t.timing.realtime);
  EXPECT_NEAR(t.trajectory->Position(1.0)[1], 20 * M_PI / 180, 1e-12);
}

// camera_distance_scale (the noise sweep's distance axis): each camera moves along its own
// optical axis, its distance to where that axis passes the robot base scaled exactly; its
// orientation, and so the robot's place in its image, stays.
TEST(Scenario, CameraDistanceScaleMovesEachCameraAlongItsAxis) {
  const std::string path = test::SourceDir() + "/scenarios/paper_2xr200_static.yaml";
  const Scenario a = LoadScenario(path), b = LoadScenario(path, {"camera_distance_scale=1.5"});
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (size_t i = 0; i < a.cameras.size(); ++i) {
    const Eigen::Isometry3d& Ta = a.cameras[i].T_world_camera;
    const Eigen::Isometry3d& Tb = b.cameras[i].T_world_camera;
    EXPECT_TRUE(Ta.linear().isApprox(Tb.linear(), 0));
    const Eigen::Vector3d d = Ta.linear().col(2);
    const Eigen::Vector3d p =
        Ta.translation() - Ta.translation().dot(d) * d;  // axis point nearest the base
    EXPECT_NEAR((Tb.translation() - p).norm(), 1.5 * (Ta.translation() - p).norm(), 1e-12);
    EXPECT_NEAR((Tb.translation() - p).normalized().dot(-d), 1.0,
                1e-12);  // still behind p on the axis
  }
  EXPECT_NE(test::ErrorOf([&] {
              LoadScenario(path, {"camera_distance_scale=0"});
            }).find("camera_distance_scale: expected in [0.1, 10], got 0"),
            std::string::npos);
}

TEST(Scenario, ErrorsNameFileLineAndKey) {
  TempDir dir;
  const std::string base = dir / "base.yaml";
  WriteText(base, "name: base\nrobot: {path: " + test::BundledRobot() +
                      "}\nrig: " + test::SourceDir() +
                      "/scenarios/rigs/paper_2xr200.yaml\njoints_deg: [0, 0, 0, 0, 0, 0]\n"
                      "timing: {mode: lockstep}\n");
  WriteText(dir / "typo.yaml", "extends: base.yaml\n\ntrackr: {method: paper}\n");
  EXPECT_EQ(ErrorOf(dir / "typo.yaml"),
            dir / "typo.yaml" +
                ":3: trackr: unknown key (did you mean 'tracker'?); valid keys: name, duration_s, "
                "seed, camera_distance_scale, camera_preset, robot, rig, cameras, sensor, environment, "
                "trajectory, joints_deg, physics, tracker, timing, scoring, belief, servo, safety");
  WriteText(dir / "method.yaml", "extends: base.yaml\ntracker:\n  method: icp\n");
  EXPECT_EQ(ErrorOf(dir / "method.yaml"),
            dir / "method.yaml" + ":3: tracker.method: expected articulated or paper, got 'icp'");
  WriteText(dir / "range.yaml",
            "extends: base.yaml\ntracker:\n  articulated:\n    max_iterations: 0\n");
  EXPECT_EQ(ErrorOf(dir / "range.yaml"),
            dir / "range.yaml" +
                ":4: tracker.articulated.max_iterations: expected an integer in [1, 10000], got 0");
  WriteText(dir / "setting.yaml",
            "extends: base.yaml\ntracker:\n  articulated: {max_iteration: 3}\n");
  EXPECT_EQ(ErrorOf(dir / "setting.yaml")
                .rfind(dir / "setting.yaml" +
                           ":3: tracker.articulated.max_iteration: unknown key "
                           "(did you mean 'max_iterations'?); valid keys: max_observed_points, ",
                       0),
            0u)
      << ErrorOf(dir / "setting.yaml");
  WriteText(dir / "missing.yaml", "extends: nope.yaml\n");
  EXPECT_EQ(ErrorOf(dir / "missing.yaml"),
            dir / "missing.yaml" + ":1: extends: file not found: " + dir / "nope.yaml");
  WriteText(dir / "a.yaml", "extends: b.yaml\n");
  WriteText(dir / "b.yaml", "extends: a.yaml\n");
  EXPECT_NE(ErrorOf(dir / "a.yaml").find("extends: cycle"), std::string::npos);
  // A value inherited from the base is reported in the base file.
  WriteText(dir / "bad_base.yaml", "name: x\nrobot: {path: " + test::BundledRobot() +
                                       "}\nrig: " + test::SourceDir() +
                                       "/scenarios/rigs/paper_2xr200.yaml\njoints_deg: [0, 0, 0, "
                                       "0, 0, 0]\ntiming: {slowdown: -2}\n");
  WriteText(dir / "inherits.yaml", "extends: bad_base.yaml\nseed: 3\n");
  EXPECT_EQ(ErrorOf(dir / "inherits.yaml"),
            dir / "bad_base.yaml" + ":5: timing.slowdown: expected > 0, got -2");
  // --set values: wrong type, out of range, malformed.
  EXPECT_EQ(ErrorOf(base, {"timing.slowdown=fast"}),
            "--set timing.slowdown=fast: timing.slowdown: expected a number, got 'fast'");
  EXPECT_EQ(
      ErrorOf(base, {"timing.mode=sometimes"}),
      "--set timing.mode=sometimes: timing.mode: expected lockstep or realtime, got 'sometimes'");
  EXPECT_EQ(ErrorOf(base, {"seed"}), "--set seed: expected key=value");
  EXPECT_EQ(ErrorOf(base, {"joints_deg.9=1"}),
            "--set joints_deg.9=1: index 9 is past the end of the list (6 items)");
  EXPECT_EQ(ErrorOf(base, {"scoring.joints=[0]"}),
            "--set scoring.joints=[0]: scoring.joints: expected an integer in [1, 6], got 0");
}

}  // namespace
}  // namespace armsight::harness
