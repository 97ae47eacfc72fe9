#pragma once
// Shared by the BulletWorld tests: the bundled IRB 120 (alone and with the gripper on tool0),
// loaded once per suite, and small helpers.

#include "sim/physics/bullet_world.hpp"

#include "robots/kinematics.hpp"
#include "robots/tool_mount.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace armsight::sim::test_bullet {

class BulletWorldTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new RobotModel(LoadRobot(test::BundledRobot()));
    with_gripper_ = new RobotModel(MountTool(
        *robot_, LoadRobot(test::SourceDir() + "/robots/end_effectors/two_finger_gripper")));
  }
  static void TearDownTestSuite() {
    delete robot_;
    delete with_gripper_;
  }
  static const RobotModel& Robot() { return *robot_; }
  static const RobotModel& WithGripper() { return *with_gripper_; }
  static Eigen::VectorXd Zero() { return Eigen::VectorXd::Zero(6); }
  static Eigen::VectorXd Speed(const RobotModel& r) {
    Eigen::VectorXd v(r.dof());
    for (int i = 0; i < r.dof(); ++i) v[i] = r.joints[r.q_joints[i]].max_velocity;
    return v;
  }
  static Eigen::VectorXd Effort(const RobotModel& r) {
    Eigen::VectorXd e(r.dof());
    for (int i = 0; i < r.dof(); ++i) e[i] = r.joints[r.q_joints[i]].max_effort;
    return e;
  }
  static double MaxPoseError(const LinkPoses& a, const LinkPoses& b) {
    double e = 0;
    for (size_t i = 0; i < a.size(); ++i)
      e = std::max(e, (a[i].matrix() - b[i].matrix()).cwiseAbs().maxCoeff());
    return e;
  }
  inline static RobotModel* robot_ = nullptr;
  inline static RobotModel* with_gripper_ = nullptr;
};

inline WorldConfig Kinematic() {
  WorldConfig c;
  c.kinematic = true;
  return c;
}

/// A 6 cm cube at the height of the forearm (link_4), 0.2 m from the base axis at azimuth 0.6
/// rad: joint 1 turning toward +y sweeps link_4 into it.
inline Obstacle BoxInThePath() {
  Obstacle box;
  box.name = "box";
  box.shape = Shape::Box({0.06, 0.06, 0.06});
  box.T_world_object.translation() =
      Eigen::Vector3d(0.2 * std::cos(0.6), 0.2 * std::sin(0.6), 0.63);
  return box;
}

/// (a, b) names of the events, as a set.
inline std::set<std::pair<std::string, std::string>> Pairs(
    const std::vector<ContactEvent>& events) {
  std::set<std::pair<std::string, std::string>> s;
  for (const auto& e : events) s.insert({e.body_a, e.body_b});
  return s;
}

}  // namespace armsight::sim::test_bullet
