// The servo controller's stops and inputs against a simulated plant (tests/control/servo_loop.hpp):
// a lost track, an unobservable needed joint (and a one-frame spike that is not), the first
// estimates, the speed scale, the joint limits, a TCP target, and the exact error texts.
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

TEST_F(ServoControllerTest, LostStopsWithinBrakingDistanceHoldsAndResumes) {
  ServoConfig c = Config(Start() + Deg({60, 0, 0, 0, 0, 0}));
  ServoController ctrl(*robot_, c);
  Plant plant;
  FakeTracker tracker;
  const int lost_from = 250, lost_to = 500;  // 1 s to 2 s: moving at 30°/s on joint 0
  int new_after_loss = 0, resumed_at = -1;
  double last_time = -1;
  const auto log = Run(ctrl, plant, tracker, 1250, [&](int k, ServoInput& in) {
    in.lost = k >= lost_from && k < lost_to;
    if (k >= lost_to && in.estimate_time != last_time && ++new_after_loss == c.resume_frames)
      resumed_at = k;
    last_time = in.estimate_time;
  });
  const double v0 = log[lost_from - 2].cmd.reference.qd[0];
  ASSERT_NEAR(v0, 30 * kDeg, 1e-12);
  const double a = 120 * kDeg;
  const int stop_cycles = static_cast<int>(std::ceil(v0 / (a * kDt) - 1e-9)) + 1;
  const double r_lost = log[lost_from - 2].cmd.reference.q[0];
  for (int k = lost_from; k < lost_to; ++k) {
    const Cycle& cy = log[k - 1];
    ASSERT_EQ(cy.cmd.state, ServoState::kStoppingLost) << "cycle " << k;
    if (k - lost_from + 1 >= stop_cycles) { ASSERT_EQ(cy.cmd.reference.qd[0], 0) << "cycle " << k; }
    ASSERT_LE(cy.cmd.reference.q[0] - r_lost, v0 * v0 / (2 * a) + v0 * kDt) << "cycle " << k;
  }
  const double r_held = log[lost_to - 2].cmd.reference.q[0];
  // Held: not moving while lost, nor after until resume_frames new good estimates have come.
  ASSERT_GT(resumed_at, lost_to);
  for (int k = lost_from + stop_cycles; k < resumed_at; ++k)
    ASSERT_EQ(log[k - 1].cmd.reference.q[0], r_held);
  EXPECT_EQ(log[resumed_at - 2].cmd.state, ServoState::kStoppingLost);
  EXPECT_EQ(log[resumed_at - 1].cmd.state, ServoState::kMoving);
  EXPECT_GT(log[resumed_at - 1].cmd.reference.qd[0], 0);
}

TEST_F(ServoControllerTest, NeededJointUnobservableStops) {
  ServoController ctrl(*robot_, Config(Start() + Deg({30, 30, 0, 0, 0, 0})));
  Plant plant;
  FakeTracker tracker;
  const auto log = Run(ctrl, plant, tracker, 750, [](int k, ServoInput& in) {
    if (k >= 400 && in.has_estimate) in.q_std[1] = INFINITY;
  });
  EXPECT_GT(log[398].cmd.reference.qd.cwiseAbs().maxCoeff(), 0);
  // unobservable_frames (3) new estimates (one every 8 cycles) above max_std stop it: by cycle
  // 400 + 3 x 8, and not before the second of them.
  EXPECT_EQ(ctrl.config().unobservable_frames, 3);
  for (int k = 400; k < 400 + 8; ++k)
    ASSERT_NE(log[k - 1].cmd.state, ServoState::kStoppingUnobservable) << k;
  for (int k = 400 + 3 * 8; k <= 750; ++k)
    ASSERT_EQ(log[k - 1].cmd.state, ServoState::kStoppingUnobservable) << k;
  EXPECT_EQ(log.back().cmd.reference.qd.cwiseAbs().maxCoeff(), 0);
  EXPECT_GT((log.back().q_true - ctrl.target()).cwiseAbs().maxCoeff(), 1 * kDeg);  // stopped short
}

TEST_F(ServoControllerTest, AOneFrameStdSpikeOnANeededJointDoesNotStop) {
  // A tracker's std jumps for one frame while it probes a joint: not a reason to stop.
  ServoController ctrl(*robot_, Config(Start() + Deg({30, 30, 0, 0, 0, 0})));
  Plant plant;
  FakeTracker tracker;
  const auto log = Run(ctrl, plant, tracker, 2000, [](int, ServoInput& in) {
    if (in.has_estimate && std::fmod(in.estimate_time, 0.32) < 0.016)
      in.q_std[1] = 10 * kDeg;  // every 10th frame
  });
  int moving = 0;
  for (int k = 300; k <= 400; ++k) moving += log[k - 1].cmd.state == ServoState::kMoving;
  EXPECT_EQ(moving, 101);
  EXPECT_LT((log.back().q_true - ctrl.target()).cwiseAbs().maxCoeff(), 0.05 * kDeg);
}

TEST_F(ServoControllerTest, UnneededJointUnobservableDoesNotStop) {
  // Joint 5's target is its start: not needed (required_joints empty). Its estimate is useless
  // (+inf std, NaN), so its correction stays 0: its reference never moves.
  ServoController ctrl(*robot_, Config(Start() + Deg({10, -10, 5, 0, 5, 0})));
  Plant plant;
  plant.offset = Deg({2, -2, 1.5, 0, 2, -2});
  FakeTracker tracker;
  const auto log = Run(ctrl, plant, tracker, 1000, [](int, ServoInput& in) {
    if (!in.has_estimate) return;
    in.q_std[5] = INFINITY;
    in.q_estimate[5] = NAN;
  });
  bool started = false;
  for (const Cycle& k : log) {
    started = started || k.cmd.state != ServoState::kStoppingUnobservable;
    if (started) { ASSERT_NE(k.cmd.state, ServoState::kStoppingUnobservable) << "t " << k.t; }
    ASSERT_EQ(k.cmd.reference.q[5], Start()[5]);
  }
  EXPECT_TRUE(started);
  EXPECT_EQ(log.back().cmd.state, ServoState::kSettled);
  for (int j = 0; j < 5; ++j)
    EXPECT_NEAR(log.back().q_true[j], ctrl.target()[j], 0.05 * kDeg) << "joint " << j;
  // With required_joints naming joint 5, the same input stops it.
  ServoConfig c = Config(Start() + Deg({10, -10, 5, 0, 5, 0}));
  c.required_joints = {0, 5};
  ServoController strict(*robot_, c);
  Plant p2;
  FakeTracker t2;
  const auto log2 = Run(strict, p2, t2, 500, [](int, ServoInput& in) {
    if (in.has_estimate) in.q_std[5] = INFINITY;
  });
  for (const Cycle& k : log2) ASSERT_EQ(k.cmd.state, ServoState::kStoppingUnobservable);
  EXPECT_EQ(log2.back().cmd.reference.q, Start());
}

TEST_F(ServoControllerTest, HoldsUntilTheFirstEstimates) {
  ServoConfig c = Config(Start() + Deg({10, 0, 0, 0, 0, 0}));
  ServoController ctrl(*robot_, c);
  Plant plant;
  FakeTracker tracker;
  tracker.latency = 0.5;  // the first estimate is out at 0.532 s, frames every 32 ms
  const auto log = Run(ctrl, plant, tracker, 300);
  int first_move = -1;
  for (const Cycle& k : log) {
    if (k.cmd.state != ServoState::kStoppingUnobservable) {
      first_move = static_cast<int>(std::lround(k.t / kDt));
      break;
    }
    ASSERT_EQ(k.cmd.reference.q, Start());
    ASSERT_EQ(k.cmd.reference.qd.cwiseAbs().maxCoeff(), 0);
  }
  // The third new estimate (resume_frames) comes out at frame time 0.096 s + 0.5 s.
  EXPECT_EQ(first_move, 149);
}

TEST_F(ServoControllerTest, SpeedScaleZeroIsAProtectiveStopAndHalfIsHalfSpeed) {
  ServoConfig c = Config(Start() + Deg({60, 0, 0, 0, 0, 0}));
  {
    ServoController ctrl(*robot_, c);
    Plant plant;
    FakeTracker tracker;
    const auto log = Run(ctrl, plant, tracker, 1000, [](int k, ServoInput& in) {
      if (k >= 250 && k < 350) in.speed_scale = 0;
    });
    const double v0 = log[248].cmd.reference.qd[0];
    ASSERT_NEAR(v0, 30 * kDeg, 1e-12);
    for (int k = 250; k < 350; ++k) {
      ASSERT_EQ(log[k - 1].cmd.state, ServoState::kProtectiveStop);
      if (k >= 250 + 63) {
        ASSERT_EQ(log[k - 1].cmd.reference.qd[0], 0);  // 0.25 s at 120°/s²
      }
    }
    // The safety monitor lets go: it moves on at once (the estimates were good throughout).
    EXPECT_EQ(log[349].cmd.state, ServoState::kMoving);
    EXPECT_GT(log[349].cmd.reference.qd[0], 0);
  }
  {
    ServoController ctrl(*robot_, c);
    Plant plant;
    FakeTracker tracker;
    const auto log =
        Run(ctrl, plant, tracker, 2000, [](int, ServoInput& in) { in.speed_scale = 0.5; });
    double v_peak = 0;
    for (const Cycle& k : log) {
      v_peak = std::max(v_peak, k.cmd.reference.qd.cwiseAbs().maxCoeff());
      ASSERT_EQ(k.cmd.speed_scale, 0.5);
    }
    EXPECT_NEAR(v_peak, 15 * kDeg, 1e-12);
    EXPECT_EQ(log[500].cmd.state, ServoState::kSlowed);
    EXPECT_EQ(log.back().cmd.state, ServoState::kSettled);
  }
}

TEST_F(ServoControllerTest, ReferenceStaysWithinJointLimits) {
  const double upper = robot_->UpperLimits()[2];
  Eigen::VectorXd target = Start();
  target[2] = upper + 5 * kDeg;  // beyond the limit: the reference stops at it
  ServoConfig c = Config(target);
  c.enabled = false;
  ServoController ctrl(*robot_, c);
  Plant plant;
  FakeTracker tracker;
  const auto log = Run(ctrl, plant, tracker, 1500);
  for (const Cycle& k : log) ASSERT_LE(k.cmd.reference.q[2], upper);
  EXPECT_NEAR(log.back().cmd.reference.q[2], upper, c.dead_band);
  EXPECT_EQ(log.back().cmd.state, ServoState::kSettled);
}

TEST_F(ServoControllerTest, TcpTargetIsSolvedAtReset) {
  const Eigen::VectorXd q_goal = Start() + Deg({15, 10, -10, 20, -15, 30});
  const int tool0 = robot_->LinkIndex("tool0");
  ServoConfig c;
  c.target_kind = ServoConfig::TargetKind::kTcp;
  c.T_base_tcp_target = ForwardKinematics(*robot_, q_goal)[tool0];
  ServoController ctrl(*robot_, c);
  ctrl.Reset({0, Start(), Eigen::VectorXd::Zero(6)});
  const Eigen::Isometry3d T = ForwardKinematics(*robot_, ctrl.target())[tool0];
  EXPECT_LT((T.translation() - c.T_base_tcp_target.translation()).norm(), 1e-4);
  EXPECT_LT(Eigen::AngleAxisd(T.linear().transpose() * c.T_base_tcp_target.linear()).angle(),
            0.01 * kDeg);

  c.T_base_tcp_target.translation() += Eigen::Vector3d(2, 0, 0);  // 2 m further: out of reach
  ServoController far(*robot_, c);
  try {
    far.Reset({0, Start(), Eigen::VectorXd::Zero(6)});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("servo.target_tcp: cannot be reached from the start configuration: the "
                      "closest pose of tool0 "
                      "found is ",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find(" mm and "), std::string::npos) << m;
  }

  c.tcp_link = "no_such_link";
  try {
    ServoController bad(*robot_, c);
    FAIL() << "expected config::ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "servo.tcp_link: expected a link of abb_irb120_3_58, got no_such_link");
  }
}

template <typename E, typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const E& e) { return e.what(); }
  return "(no exception)";
}

TEST_F(ServoControllerTest, BadConfigAndInputThrowWithTheirMessages) {
  ServoConfig c = Config(Start());
  c.gain = 0;
  EXPECT_EQ(ErrorOf<config::ConfigError>([&] { ServoController x(*robot_, c); }),
            "servo.gain: expected in [0.01, 100], got 0");
  c = Config(Deg({1, 2, 3, 4, 5}));
  EXPECT_EQ(ErrorOf<config::ConfigError>([&] { ServoController x(*robot_, c); }),
            "servo.target_deg: expected 6 values, got 5");

  ServoController ctrl(*robot_, Config(Start()));
  ServoInput in;
  in.time = 1;
  in.feedback = {1, Start(), {}};
  EXPECT_EQ(ErrorOf<std::logic_error>([&] { ctrl.Update(in); }),
            "ServoController::Update: called before Reset()");
  ctrl.Reset({0, Start(), {}});
  ctrl.Update(in);

  ServoInput back = in;
  back.time = back.feedback.time = 0.5;
  EXPECT_EQ(ErrorOf<std::invalid_argument>([&] { ctrl.Update(back); }),
            "ServoController::Update: time: expected >= 1 s (the last cycle's), got 0.5 s");
  ServoInput old_feedback = in;
  old_feedback.time = 1.1;
  old_feedback.feedback.time = 0.9;
  EXPECT_EQ(
      ErrorOf<std::invalid_argument>([&] { ctrl.Update(old_feedback); }),
      "ServoController::Update: feedback.time: expected >= 1 s (the last feedback's), got 0.9 s");
  ServoInput short_q = in;
  short_q.feedback.q = Deg({1, 2, 3, 4, 5});
  EXPECT_EQ(ErrorOf<std::invalid_argument>([&] { ctrl.Update(short_q); }),
            "ServoController::Update: feedback.q: expected 6 values, got 5");
  ServoInput nan_q = in;
  nan_q.feedback.q[2] = NAN;
  EXPECT_EQ(ErrorOf<std::invalid_argument>([&] { ctrl.Update(nan_q); }),
            "ServoController::Update: feedback.q: expected finite values, got nan for joint_3");
  ServoInput short_std = in;
  short_std.has_estimate = true;
  short_std.q_estimate = Start();
  short_std.q_std = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(ErrorOf<std::invalid_argument>([&] { ctrl.Update(short_std); }),
            "ServoController::Update: q_std: expected 6 values, got 3");
  ServoInput nan_scale = in;
  nan_scale.speed_scale = NAN;
  EXPECT_EQ(ErrorOf<std::invalid_argument>([&] { ctrl.Update(nan_scale); }),
            "ServoController::Update: speed_scale: expected a number in [0, 1], got nan");
  EXPECT_EQ(ErrorOf<std::invalid_argument>([&] {
              ctrl.Reset({0, Deg({1, 2}), {}});
            }),
            "ServoController::Reset: start.q: expected 6 values, got 2");
}

}  // namespace
}  // namespace armsight::control
