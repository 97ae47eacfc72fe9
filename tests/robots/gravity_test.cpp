// Gravity torques (robots/gravity.hpp): two routes to one answer, tau = -dU/dq of the potential
// energy U = -sum m_l g . c_l by central differences; and a hand-computed case.
#include "robots/gravity.hpp"
#include "robots/kinematics.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {

double PotentialEnergy(const RobotModel& robot, const Eigen::VectorXd& q,
                       const Eigen::Vector3d& g) {
  const LinkPoses poses = ForwardKinematics(robot, q);
  double u = 0;
  for (size_t l = 0; l < robot.links.size(); ++l)
    u -= robot.links[l].inertial.mass * g.dot(poses[l] * robot.links[l].inertial.com);
  return u;
}

TEST(Gravity, TorquesAreMinusTheGradientOfThePotentialEnergy) {
  const RobotModel robot = LoadRobot(test::BundledRobot());
  const Eigen::Vector3d g(0, 0, -9.81);
  for (const Eigen::VectorXd& q :
       {Eigen::VectorXd(Eigen::VectorXd::Zero(6)),
        Eigen::VectorXd((Eigen::VectorXd(6) << 0.3, 0.6, -0.4, 1.0, 0.8, -0.5).finished())}) {
    const Eigen::VectorXd tau = GravityTorques(robot, q, g);
    for (int j = 0; j < 6; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd a = q, b = q;
      a[j] += h;
      b[j] -= h;
      const double numeric =
          -(PotentialEnergy(robot, a, g) - PotentialEnergy(robot, b, g)) / (2 * h);
      EXPECT_NEAR(tau[j], numeric, 1e-5 * (1 + std::abs(numeric))) << "joint " << j + 1;
    }
  }
  // Joint 1 turns about the vertical: gravity never turns it. Shoulder forward (joint 2 at
  // +0.6 rad tips the arm towards +x): gravity pulls it further, tau_2 > 0.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[1] = 0.6;
  const Eigen::VectorXd tau = GravityTorques(robot, q, g);
  EXPECT_NEAR(tau[0], 0, 1e-9);
  EXPECT_GT(tau[1], 5);
  EXPECT_TRUE(GravityTorques(robot, q, Eigen::Vector3d::Zero()).isZero(0));
  EXPECT_TRUE(GravitySag(robot, q, g, 1000).isApprox(tau / 1000, 1e-15));
  EXPECT_THROW(GravitySag(robot, q, g, 0), std::invalid_argument);
}

}  // namespace
}  // namespace armsight
