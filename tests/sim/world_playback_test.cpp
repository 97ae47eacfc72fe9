#include "sim/physics/world_playback.hpp"

#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight::sim {
namespace {

std::shared_ptr<const Trajectory> Swing(const RobotModel& robot) {
  SineSegment sine;
  sine.amplitude = Eigen::VectorXd::Constant(6, 0.3);
  sine.peak_speed = Eigen::VectorXd::Constant(6, 0.6);
  sine.duration = 4;
  return std::make_shared<Trajectory>(robot, Eigen::VectorXd::Zero(6), std::vector<Segment>{sine});
}

TEST(WorldPlayback, KinematicIsTheTrajectoryExactly) {
  const RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  const auto traj = Swing(robot);
  WorldConfig config;
  config.kinematic = true;
  WorldPlayback playback(robot, Environment{}, traj, config);
  for (double t = 0; t < 2; t += 1.0 / 60) {
    const JointState s = playback.AdvanceTo(t);
    ASSERT_EQ(s.q, traj->Position(t));
  }
  EXPECT_THROW(playback.AdvanceTo(1.0), std::invalid_argument);  // time goes forward only
}

TEST(WorldPlayback, DynamicFollowsTheTrajectoryClosely) {
  const RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  const auto traj = Swing(robot);
  WorldConfig config;
  config.kinematic = false;
  WorldPlayback playback(robot, Environment{}, traj, config);
  double worst = 0;
  for (double t = 0; t < 3; t += 1.0 / 60) {
    const JointState s = playback.AdvanceTo(t);
    worst = std::max(worst, (s.q - traj->Position(t)).cwiseAbs().maxCoeff());
  }
  // rad, physics (the motors' tracking lag on a 0.6 rad/s swing): measured 2.6e-5.
  EXPECT_LT(worst, 3e-4);
  EXPECT_GT(worst, 0.0);  // but it is physics, not playback
}

TEST(WorldPlayback, ContactsWithAnObstacleInThePath) {
  const RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  // Joint 1 turns +90 deg: the forearm sweeps through a post at (0.25, 0.25).
  MoveSegment move;
  move.target = Eigen::VectorXd::Zero(6);
  move.target[0] = M_PI / 2;
  const auto traj =
      std::make_shared<Trajectory>(robot, Eigen::VectorXd::Zero(6), std::vector<Segment>{move});
  Environment env;
  Obstacle post;
  post.name = "post";
  post.shape = Shape::Cylinder(0.03, 1.4);
  post.T_world_object = Eigen::Translation3d(0.25, 0.25, 0.7) * Eigen::Isometry3d::Identity();
  env.obstacles.push_back(post);
  WorldConfig config;
  config.kinematic = true;
  WorldPlayback playback(robot, env, traj, config);
  bool hit = false;
  for (double t = 0; t <= traj->Duration(); t += 0.01) {
    playback.AdvanceTo(t);
    for (const auto& e : playback.TakeContacts()) hit |= e.body_b == "post" && e.depth_m > 0;
  }
  EXPECT_TRUE(hit);
}

}  // namespace
}  // namespace armsight::sim
