// Damped least-squares IK (servo_target.hpp): poses of random configurations recovered from
// nearby starts, an unreachable pose reported as data, bad arguments with their messages.

#include "control/servo_target.hpp"
#include "robots/kinematics.hpp"
#include "bundled_kinematics.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace armsight::control {
namespace {

constexpr double kDeg = M_PI / 180;

class ServoTargetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = &test::BundledKinematics(); }
  static const RobotModel* robot_;
};
const RobotModel* ServoTargetTest::robot_ = nullptr;

TEST_F(ServoTargetTest, RecoversPosesOfRandomConfigurationsFromNearbyStarts) {
  const RobotModel& r = *robot_;
  const int tool0 = r.LinkIndex("tool0");
  const Eigen::VectorXd lower = r.LowerLimits(), upper = r.UpperLimits();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> nudge(-0.3, 0.3);  // rad, up to ~17° per joint
  int iterations = 0;
  for (int trial = 0; trial < 30; ++trial) {
    // Away from the limits, so that the start is nearby in every direction.
    Eigen::VectorXd q = RandomConfiguration(r, rng);
    q = q.cwiseMax(lower * 0.8).cwiseMin(upper * 0.8);
    const Eigen::Isometry3d T_base_tcp = ForwardKinematics(r, q)[tool0];
    Eigen::VectorXd q_start = q;
    for (int j = 0; j < r.dof(); ++j) q_start[j] += nudge(rng);
    const IkResult ik = SolveTcpTarget(r, tool0, T_base_tcp, q_start);
    ASSERT_TRUE(ik.converged) << "trial " << trial << ": " << ik.position_error_m * 1e3 << " mm, "
                              << ik.orientation_error_rad / kDeg << " deg";
    const Eigen::Isometry3d T = ForwardKinematics(r, ik.q)[tool0];
    EXPECT_LT((T.translation() - T_base_tcp.translation()).norm(), 1e-4) << "trial " << trial;
    EXPECT_LT(Eigen::AngleAxisd(T.linear().transpose() * T_base_tcp.linear()).angle(), 0.01 * kDeg)
        << trial;
    // The reported errors are the pose's.
    EXPECT_NEAR(ik.position_error_m, (T.translation() - T_base_tcp.translation()).norm(), 1e-12);
    EXPECT_TRUE((ik.q.array() >= lower.array()).all() && (ik.q.array() <= upper.array()).all());
    iterations += ik.iterations;
  }
  EXPECT_LT(iterations, 30 * 50);  // a few dozen at most each
}

TEST_F(ServoTargetTest, StartAtTheAnswerTakesNoIteration) {
  const RobotModel& r = *robot_;
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -0.5, 0.5);
  const int tool0 = r.LinkIndex("tool0");
  const IkResult ik = SolveTcpTarget(r, tool0, ForwardKinematics(r, q)[tool0], q);
  EXPECT_TRUE(ik.converged);
  EXPECT_EQ(ik.iterations, 0);
  EXPECT_EQ(ik.q, q);
}

TEST_F(ServoTargetTest, UnreachablePoseIsNotConvergedAndNotAnError) {
  const RobotModel& r = *robot_;
  const int tool0 = r.LinkIndex("tool0");
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6);
  Eigen::Isometry3d T = ForwardKinematics(r, q0)[tool0];
  T.translation() += Eigen::Vector3d(2, 0, 0);  // the arm reaches ~0.6 m
  const IkResult ik = SolveTcpTarget(r, tool0, T, q0);
  EXPECT_FALSE(ik.converged);
  EXPECT_GT(ik.position_error_m, 1.0);
  EXPECT_LT(ik.position_error_m, 2.0);  // it got closer than the start
  EXPECT_EQ(ik.iterations, 200);
  const Eigen::VectorXd lower = r.LowerLimits(), upper = r.UpperLimits();
  EXPECT_TRUE((ik.q.array() >= lower.array()).all() && (ik.q.array() <= upper.array()).all());
  EXPECT_NEAR(ik.position_error_m,
              (ForwardKinematics(r, ik.q)[tool0].translation() - T.translation()).norm(), 1e-12);
}

TEST_F(ServoTargetTest, BadArgumentsThrow) {
  const RobotModel& r = *robot_;
  const Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  try {
    SolveTcpTarget(r, 1, T, Eigen::VectorXd::Zero(5));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "expected 6 joint values, got 5");
  }
  try {
    SolveTcpTarget(r, 99, T, Eigen::VectorXd::Zero(6));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "SolveTcpTarget: tcp_link: expected a link index in [0, " +
                                         std::to_string(r.links.size()) + "), got 99");
  }
}

}  // namespace
}  // namespace armsight::control
