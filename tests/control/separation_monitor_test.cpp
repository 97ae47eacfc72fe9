// Speed and separation monitoring: S_p by hand, the slow ramp, the latched stop and its resume,
// confirm_frames against a one-frame spike, the closing speed and time to contact of a steady
// approach, and the messages of bad input.
#include "control/separation_monitor.hpp"

#include "config/config_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace armsight::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SafetyInput At(double t, double d, double v_r = 0) {
  SafetyInput in;
  in.time = t;
  in.distance_m = d;
  in.robot_speed_m_s = v_r;
  return in;
}

TEST(SeparationMonitor, ProtectiveDistanceByHand) {
  const SeparationMonitor m(SeparationConfig{});  // v_h 1.6, T_r 0.1, T_s 0.25, C 0.05, Z 0.02
  // v_r = 0.5, tracker 0.01, latency 0.05 (T_r = 0.15):
  // 1.6 (0.15 + 0.25) + 0.5 0.15 + 0.5 0.25 / 2 + 0.05 + 0.02 + 0.01 = 0.8575
  EXPECT_NEAR(m.ProtectiveDistance(0.5, 0.01, 0.05), 0.8575, 1e-12);
  EXPECT_NEAR(m.ProtectiveDistance(0, 0), 1.6 * 0.35 + 0.07, 1e-12);  // 0.63
  SeparationMonitor live(SeparationConfig{});
  SafetyInput in = At(0, kInf, 0.5);
  in.tracking_uncertainty_m = 0.01;
  in.extra_reaction_time_s = 0.05;
  EXPECT_NEAR(live.Update(in).protective_distance_m, 0.8575, 1e-12);
}

TEST(SeparationMonitor, SlowsLinearlyWithinTheSlowMargin) {
  SeparationConfig c;
  c.confirm_frames = 1;
  const double S_p =
      SeparationMonitor(c).ProtectiveDistance(0, 0);  // 0.63 (v_r = 0); slow_margin 0.25
  const struct {
    double d;
    SafetyState state;
    double scale;
  } cases[] = {{kInf, SafetyState::kClear, 1},
               {2.0, SafetyState::kClear, 1},
               {S_p + 0.25, SafetyState::kClear, 1},
               {S_p + 0.2, SafetyState::kSlow, 0.8},
               {S_p + 0.125, SafetyState::kSlow, 0.5},
               {S_p + 0.025, SafetyState::kSlow, 0.1},
               {S_p, SafetyState::kSlow, 0}};
  for (const auto& k : cases) {
    SeparationMonitor m(c);  // fresh: no latch from the previous case
    const SafetyDecision d = m.Update(At(0, k.d));
    SCOPED_TRACE(k.d);
    EXPECT_EQ(d.state, k.state);
    EXPECT_NEAR(d.speed_scale, k.scale, 1e-9);
    EXPECT_NEAR(d.protective_distance_m, S_p, 1e-12);
  }
  // The robot's speed moves the ramp out with S_p: 0.5 m/s adds 0.5 (0.1 + 0.125) = 0.1125.
  SeparationMonitor m(c);
  EXPECT_EQ(m.Update(At(0, S_p + 0.2, 0.5)).state, SafetyState::kSlow);
  EXPECT_NEAR(m.Update(At(0.1, S_p + 0.2, 0.5)).speed_scale, (0.2 - 0.1125) / 0.25, 1e-9);
}

TEST(SeparationMonitor, StopLatchesUntilClearForResumeTime) {
  SeparationConfig c;
  c.confirm_frames = 1;  // resume_margin 0.05, resume_clear_s 0.5
  SeparationMonitor m(c);
  const double S_p = m.ProtectiveDistance(0, 0),
               dt = 0.0625;  // dt: binary, so that the times add exactly
  double t = 0;
  EXPECT_EQ(m.Update(At(t, 1.0)).state, SafetyState::kClear);
  const SafetyDecision stop = m.Update(At(t += dt, S_p - 0.01));
  EXPECT_EQ(stop.state, SafetyState::kStop);
  EXPECT_EQ(stop.speed_scale, 0);
  // Back in the slow band but within the resume margin: stays stopped however long.
  for (int i = 0; i < 20; ++i)
    EXPECT_EQ(m.Update(At(t += dt, S_p + 0.04)).state, SafetyState::kStop);
  // Beyond it: stopped for 0.5 s more (clear from t0), then slow by the ramp.
  const double t0 = t += dt;
  EXPECT_EQ(m.Update(At(t0, S_p + 0.2)).state, SafetyState::kStop);
  while (t + dt < t0 + 0.5 - 1e-9)
    EXPECT_EQ(m.Update(At(t += dt, S_p + 0.2)).state, SafetyState::kStop) << t - t0;
  // One frame back inside the margin restarts the clock.
  EXPECT_EQ(m.Update(At(t += dt, S_p + 0.01)).state, SafetyState::kStop);
  const double t1 = t += dt;
  EXPECT_EQ(m.Update(At(t1, S_p + 0.2)).state, SafetyState::kStop);
  while (t + dt < t1 + 0.5 - 1e-9)
    EXPECT_EQ(m.Update(At(t += dt, S_p + 0.2)).state, SafetyState::kStop) << t - t1;
  const SafetyDecision resumed = m.Update(At(t1 + 0.5, S_p + 0.2));
  EXPECT_EQ(resumed.state, SafetyState::kSlow);
  EXPECT_NEAR(resumed.speed_scale, 0.8, 1e-9);
  EXPECT_EQ(m.Update(At(t1 + 0.5625, 2.0)).state, SafetyState::kClear);
  // Reset forgets the latch and the time.
  m.Update(At(t1 + 0.625, 0.1));
  m.Reset();
  EXPECT_EQ(m.Update(At(0, 2.0)).state, SafetyState::kClear);
}

TEST(SeparationMonitor, ASingleFrameSpikeNeverActs) {
  SeparationMonitor m(SeparationConfig{});  // confirm_frames 2
  const double spikes[] = {kInf, 0.1, kInf, kInf, 0.05, kInf, 0.0, kInf};
  double t = 0;
  for (double d : spikes) {
    const SafetyDecision s = m.Update(At(t += 1.0 / 30, d));
    EXPECT_EQ(s.state, SafetyState::kClear) << "t " << t;
    EXPECT_EQ(s.distance_m, kInf);
    EXPECT_EQ(s.speed_scale, 1);
  }
  // Seen twice in a row: acts on the second.
  EXPECT_EQ(m.Update(At(t += 1.0 / 30, 0.1)).distance_m, kInf);
  const SafetyDecision second = m.Update(At(t += 1.0 / 30, 0.1));
  EXPECT_EQ(second.distance_m, 0.1);
  EXPECT_EQ(second.state, SafetyState::kStop);
}

TEST(SeparationMonitor, ClosingSpeedAndTimeToContactOfASteadyApproach) {
  SeparationMonitor m(SeparationConfig{});
  const double v = 0.8, rate = 30;
  SafetyDecision last;
  for (int i = 0; i <= 45; ++i) {  // 1.5 s from 3 m
    const double t = i / rate, d = 3.0 - v * t;
    last = m.Update(At(t, d));
    if (i < 2) {  // not yet confirmed, then no previous distance
      EXPECT_EQ(last.closing_speed_m_s, 0) << i;
      EXPECT_EQ(last.time_to_contact_s, kInf) << i;
    }
    if (i >= 6) {
      EXPECT_NEAR(last.closing_speed_m_s, v, 0.05 * v) << i;
      EXPECT_NEAR(last.time_to_contact_s, d / v, 0.05 * d / v) << i;
    }
  }
  // Moving away: closing speed 0, no contact.
  for (int i = 1; i <= 15; ++i) last = m.Update(At(1.5 + i / rate, 1.8 + 0.5 * i / rate));
  EXPECT_EQ(last.closing_speed_m_s, 0);
  EXPECT_EQ(last.time_to_contact_s, kInf);
  // The obstacle gone: 0.
  last = m.Update(At(2.1, kInf));
  EXPECT_EQ(last.closing_speed_m_s, 0);
}

TEST(SeparationMonitor, TimeGoingBackIsAnError) {
  SeparationMonitor m(SeparationConfig{});
  m.Update(At(1.0, kInf));
  EXPECT_NO_THROW(m.Update(At(1.0, kInf)));  // the same time again is fine
  try {
    m.Update(At(0.5, kInf));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SeparationMonitor::Update: time went back from 1 s to 0.5 s");
  }
  try {
    m.Update(At(2.0, std::nan("")));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "SeparationMonitor::Update: expected a distance (+inf: no obstacle), got nan");
  }
  EXPECT_THROW(m.Update(At(2.0, 1.0, -0.1)), std::invalid_argument);
}

TEST(SeparationMonitor, BadConfigNamesTheField) {
  SeparationConfig c;
  c.confirm_frames = 0;
  try {
    SeparationMonitor m(c);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "safety.confirm_frames: expected an integer in [1, 100], got 0");
  }
  c = SeparationConfig{};
  c.reaction_time_s = -0.1;
  try {
    SeparationMonitor m(c);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "safety.reaction_time_s: expected in [0, 10], got -0.1");
  }
  // The whole section checks both parts, the separation first.
  SafetyConfig s;
  s.obstacles.voxel_m = 0;
  try {
    s.ValidateOrThrow();
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "safety.voxel_m: expected in [0.001, 1], got 0");
  }
}

TEST(SeparationMonitor, StateNames) {
  EXPECT_STREQ(SafetyStateName(SafetyState::kClear), "clear");
  EXPECT_STREQ(SafetyStateName(SafetyState::kSlow), "slow");
  EXPECT_STREQ(SafetyStateName(SafetyState::kStop), "stop");
}

}  // namespace
}  // namespace armsight::control
