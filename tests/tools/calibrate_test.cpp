#include "harness/jobs/calibrate_job.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight::harness {
namespace {

TEST(Calibrate, PaperRigRobotTargetWithinTwoMillimetresAndFifthOfADegree) {
  const Scenario s = LoadScenario(test::SourceDir() + "/scenarios/paper_2xr200.yaml");
  CalibrateOptions o;
  // ABB's CAD robot (the scenario's): 3 poses leave the front camera 2.3 mm / 0.14 deg off, 5
  // poses 1.2 mm / 0.05 deg (docs/cli.md, "calibrate").
  o.robot_poses = 5;
  const auto result = CalibrateScenario(s, o);
  ASSERT_EQ(result.size(), 2u);
  for (const auto& r : result) {
    EXPECT_NEAR(r.nominal_error.translation_mm(), 30.0, 1e-6) << r.camera;
    EXPECT_TRUE(r.plane_converged) << r.camera << ": " << r.reason;
    EXPECT_EQ(r.plane_dofs, "z roll pitch");
    EXPECT_TRUE(r.robot_converged) << r.camera << ": " << r.reason;
    EXPECT_LT(r.robot_error.translation_mm(), 2.0) << r.camera;
    EXPECT_LT(r.robot_error.rotation_deg(), 0.2) << r.camera;
  }
  // The written rig loads and puts the cameras where the estimate says.
  test::TempDir dir;
  WriteCalibratedRig(dir / "rig.yaml", s, result);
  const auto rig = sim::LoadRig(dir / "rig.yaml");
  ASSERT_EQ(rig.size(), 2u);
  for (size_t i = 0; i < rig.size(); ++i) {
    EXPECT_LT((rig[i].T_world_camera.matrix() - result[i].T_world_camera_robot.matrix()).norm(),
              1e-6);
  }
}

}  // namespace
}  // namespace armsight::harness
