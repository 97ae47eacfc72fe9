#include "robots/kinematics.hpp"
#include "robots/tool_mount.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {

const std::string kGripper = test::SourceDir() + "/robots/end_effectors/two_finger_gripper";

TEST(ToolMount, GripperOnTool0) {
  const RobotModel arm = LoadRobot(test::BundledRobot());
  const RobotModel tool = LoadRobot(kGripper);
  const RobotModel r = MountTool(arm, tool);
  EXPECT_EQ(r.dof(), 6);
  EXPECT_EQ(r.links.size(), arm.links.size() + tool.links.size());
  const LinkPoses T = ForwardKinematics(r, Eigen::VectorXd::Zero(6));
  // tool0's z points along base +x at home: the TCP 90 mm out of the flange.
  EXPECT_LT(
      (T[r.LinkIndex("gripper_tcp")].translation() - Eigen::Vector3d(0.374 + 0.09, 0, 0.63)).norm(),
      1e-12);
  // The gripper is not symmetric about the flange axis (so joint 6 is visible).
  const Mesh& g = r.links[r.LinkIndex("gripper_base")].visual;
  const Eigen::AlignedBox3d b = Bounds(g);
  EXPECT_GT(b.max().x() + b.min().x(), 0.01);
  EXPECT_GT(r.links[r.LinkIndex("gripper_base")].inertial.mass, 0.1);
}

TEST(ToolMount, ClearErrors) {
  const RobotModel arm = LoadRobot(test::BundledRobot());
  try {
    MountTool(arm, arm);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "cannot mount tool 'abb_irb120_3_58': link name 'base_link' is already used by "
                 "robot 'abb_irb120_3_58'");
  }
  try {
    MountTool(arm, LoadRobot(kGripper), "hand");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(
        e.what(),
        "cannot mount tool 'two_finger_gripper': robot 'abb_irb120_3_58' has no link 'hand'");
  }
}

}  // namespace
}  // namespace armsight
