// The servo controller's motion against a simulated plant (tests/control/servo_loop.hpp): the
// offset removed in closed loop and kept open loop, the limits every cycle without overshoot, the
// default limits, latency compensation. Every test asserts on the true joints or the reference.
#include "control/servo_controller.hpp"

#include "config/config_error.hpp"
#include "servo_loop.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace armsight::control {
namespace {

TEST_F(ServoControllerTest, StateNames) {
  EXPECT_STREQ(ServoStateName(ServoState::kMoving), "moving");
  EXPECT_STREQ(ServoStateName(ServoState::kSettled), "settled");
  EXPECT_STREQ(ServoStateName(ServoState::kSlowed), "slowed");
  EXPECT_STREQ(ServoStateName(ServoState::kStoppingLost), "stopping_lost");
  EXPECT_STREQ(ServoStateName(ServoState::kStoppingUnobservable), "stopping_unobservable");
  EXPECT_STREQ(ServoStateName(ServoState::kProtectiveStop), "protective_stop");
}

TEST_F(ServoControllerTest, ClosedLoopRemovesEncoderOffset) {
  const Eigen::VectorXd target = Deg({10, 20, -18, 5, 37, -8});
  ServoController ctrl(*robot_, Config(target));
  Plant plant;
  plant.tau = 0.02;
  FakeTracker tracker;
  tracker.noise = 0.1 * kDeg;
  const auto log = Run(ctrl, plant, tracker, 1500);  // 6 s
  // Over the last second: the true joints on target within 0.05°, on average and at the end.
  Eigen::VectorXd mean_abs = Eigen::VectorXd::Zero(6);
  int n = 0;
  for (size_t k = log.size() - 250; k < log.size(); ++k, ++n)
    mean_abs += (log[k].q_true - target).cwiseAbs();
  mean_abs /= n;
  for (int j = 0; j < 6; ++j) {
    EXPECT_LT(mean_abs[j], 0.05 * kDeg) << "joint " << j;
    EXPECT_LT(std::fabs(log.back().q_true[j] - target[j]), 0.05 * kDeg) << "joint " << j;
  }
  // The encoders carry the offset: they end at target + offset, not at the target.
  EXPECT_LT((log.back().in.feedback.q - (target + Offset())).cwiseAbs().maxCoeff(), 0.05 * kDeg);
  // q̂ (the estimate carried to now) is the true joints within the noise.
  EXPECT_LT((log.back().cmd.q_compensated - log.back().q_true).cwiseAbs().maxCoeff(), 0.5 * kDeg);
}

TEST_F(ServoControllerTest, OpenLoopKeepsTheOffset) {
  const Eigen::VectorXd target = Deg({10, 20, -18, 5, 37, -8});
  ServoConfig c = Config(target);
  c.enabled = false;
  ServoController ctrl(*robot_, c);
  Plant plant;
  FakeTracker tracker;
  // The estimates (even lost ones, with unobservable joints) do not move an open loop.
  const auto log = Run(ctrl, plant, tracker, 1500, [](int k, ServoInput& in) {
    in.lost = k % 3 == 0;
    if (in.has_estimate) in.q_std[1] = INFINITY;
  });
  EXPECT_EQ(log.back().cmd.state, ServoState::kSettled);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(log.back().in.feedback.q[j], target[j], 0.05 * kDeg) << "joint " << j;
    EXPECT_NEAR(log.back().q_true[j] - target[j], -Offset()[j], 0.05 * kDeg) << "joint " << j;
  }
  // It moved from the first cycle: no waiting for estimates.
  EXPECT_EQ(log[0].cmd.state, ServoState::kMoving);
  EXPECT_GT(log[1].cmd.reference.qd.cwiseAbs().maxCoeff(), 0);
}

TEST_F(ServoControllerTest, VelocityAndAccelerationLimitsHoldEveryCycleWithoutOvershoot) {
  // Gain 2 slows down by itself (gain x v_max < a_max); gain 20 would not: it brakes on the
  // braking-distance bound, at a_max.
  for (const double gain : {2.0, 20.0}) {
    SCOPED_TRACE("gain " + std::to_string(gain));
    const Eigen::VectorXd target = Deg({40, -30, 35, -45, 30, 60});
    ServoConfig c = Config(Start() + target);
    c.gain = gain;
    c.max_velocity = Deg({20, 25, 30, 35, 40, 45});
    c.max_acceleration = Deg({100, 80, 120, 150, 200, 250});
    ServoController ctrl(*robot_, c);
    Plant plant;
    FakeTracker tracker;
    const auto log = Run(ctrl, plant, tracker, 1500);
    Eigen::VectorXd v_prev = Eigen::VectorXd::Zero(6), r_prev = Start(),
                    v_peak = Eigen::VectorXd::Zero(6);
    Eigen::VectorXd brake_peak = Eigen::VectorXd::Zero(6);  // the largest deceleration, rad/s²
    for (const Cycle& k : log) {
      const Eigen::VectorXd& v = k.cmd.reference.qd;
      for (int j = 0; j < 6; ++j) {
        ASSERT_LE(std::fabs(v[j]), c.max_velocity[j] * (1 + 1e-12))
            << "t " << k.t << " joint " << j;
        ASSERT_LE(std::fabs(v[j] - v_prev[j]), c.max_acceleration[j] * kDt * (1 + 1e-9))
            << "t " << k.t << " joint " << j;
        ASSERT_NEAR(k.cmd.reference.q[j] - r_prev[j], v[j] * kDt, 1e-15)
            << "t " << k.t << " joint " << j;
        // No overshoot: the reference never passes its goal, the true joints never the target.
        const double dir = target[j] > 0 ? 1 : -1;
        ASSERT_LE(dir * (k.cmd.reference.q[j] - k.cmd.goal[j]), 1e-12)
            << "t " << k.t << " joint " << j;
        ASSERT_LE(dir * (k.q_true[j] - c.target_q[j]), c.dead_band)
            << "t " << k.t << " joint " << j;
        v_peak[j] = std::max(v_peak[j], std::fabs(v[j]));
        brake_peak[j] = std::max(brake_peak[j], dir * (v_prev[j] - v[j]) / kDt);
      }
      v_prev = v;
      r_prev = k.cmd.reference.q;
    }
    for (int j = 0; j < 6; ++j) {
      EXPECT_GT(v_peak[j], 0.999 * c.max_velocity[j]) << "joint " << j;  // it did saturate
      if (gain > 10) { EXPECT_NEAR(brake_peak[j], c.max_acceleration[j], 1e-9) << "joint " << j; }
    }
    EXPECT_EQ(log.back().cmd.state, ServoState::kSettled);
    EXPECT_LT((log.back().q_true - c.target_q).cwiseAbs().maxCoeff(), c.dead_band);
  }
}

TEST_F(ServoControllerTest, DefaultLimitsAndTheUrdfVelocityCap) {
  RobotModel slow = *robot_;
  slow.joints[slow.q_joints[0]].max_velocity = 10 * kDeg;  // below the 30°/s default
  ServoController ctrl(slow, Config(Start() + Deg({40, 40, 20, 40, 40, 40})));
  Plant plant;
  FakeTracker tracker;
  const auto log = Run(ctrl, plant, tracker, 1000);
  Eigen::VectorXd v_prev = Eigen::VectorXd::Zero(6), v_peak = Eigen::VectorXd::Zero(6);
  double a_peak = 0;
  for (const Cycle& k : log) {
    v_peak = v_peak.cwiseMax(k.cmd.reference.qd.cwiseAbs());
    a_peak = std::max(a_peak, (k.cmd.reference.qd - v_prev).cwiseAbs().maxCoeff() / kDt);
    v_prev = k.cmd.reference.qd;
  }
  EXPECT_NEAR(v_peak[0], 10 * kDeg, 1e-12);
  for (int j = 1; j < 6; ++j) EXPECT_NEAR(v_peak[j], 30 * kDeg, 1e-12) << "joint " << j;
  EXPECT_NEAR(a_peak, 120 * kDeg, 1e-9);
}

/// The largest excursion of the true joints past the target, against the direction of the step.
double Overshoot(const std::vector<Cycle>& log, const Eigen::VectorXd& target,
                 const Eigen::VectorXd& step) {
  double worst = 0;
  for (const Cycle& k : log)
    for (int j = 0; j < 6; ++j)
      worst = std::max(worst, (step[j] > 0 ? 1 : -1) * (k.q_true[j] - target[j]));
  return worst;
}

TEST_F(ServoControllerTest, LatencyCompensationPreventsOvershoot) {
  const Eigen::VectorXd step = Deg({10, -10, 8, -6, 12, -10});
  double overshoot[2];
  ServoState end[2];
  for (int comp = 0; comp < 2; ++comp) {
    ServoConfig c = Config(Start() + step);
    c.gain = 4;
    c.latency_compensation = comp == 1;
    ServoController ctrl(*robot_, c);
    Plant plant;
    FakeTracker tracker;
    tracker.latency = 0.15;
    const auto log = Run(ctrl, plant, tracker, 1500);
    overshoot[comp] = Overshoot(log, c.target_q, step);
    end[comp] = log.back().cmd.state;
  }
  // Compensated: c = q_v - e(t_v) is the offset exactly, the goal never moves, nothing passes it.
  EXPECT_LE(overshoot[1], 1e-9);
  EXPECT_EQ(end[1], ServoState::kSettled);
  // Uncompensated, the 150 ms old estimate reads as now: gain x latency = 0.6 overshoots.
  EXPECT_GT(overshoot[0], 0.5 * kDeg);
}

}  // namespace
}  // namespace armsight::control
