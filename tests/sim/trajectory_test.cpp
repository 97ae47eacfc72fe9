// Joint-space trajectories: exact endpoints, continuity, derivatives, caps, synchronisation,
// sines, holds, validation messages and the YAML form. Limits are the bundled IRB 120's:
// joint_1 ±165, joint_2 ±110, joint_3 [-110, 70], joint_4 ±160, joint_5 ±120, joint_6 ±400 deg;
// velocity 250, 250, 250, 320, 320, 420 deg/s.
#include "sim/world/trajectory.hpp"

#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "trajectory_test_util.hpp"

namespace armsight::sim {
namespace {

using namespace trajectory_test;

TEST(TrajectoryMove, EndpointsAreExactAndRestOutsideTheTimeLine) {
  const Eigen::VectorXd q0 = Deg({10, -20, 30, 0, 40, -50});
  const Eigen::VectorXd q1 = Deg({30.3, 20.7, -10.1, 0, 45.9, 0.3});
  const Trajectory traj(Robot(), q0, {Move(q1)});
  const double T = traj.Duration();
  ASSERT_GT(T, 0);
  ExpectExact(traj.Position(0), q0);
  ExpectExact(traj.Position(-1), q0);
  ExpectExact(traj.Position(T), q1);
  ExpectExact(traj.Position(T + 1), q1);
  EXPECT_LT((traj.Position(std::nextafter(T, 0.0)) - q1).norm(), 1e-12);
  ExpectExact(traj.Velocity(-1), Zero());
  ExpectExact(traj.Velocity(T + 1), Zero());
  ExpectExact(traj.Start(), q0);
  ExpectExact(traj.End(), q1);
}

TEST(TrajectoryMove, ExampleMoveDurationAndPeakSpeeds) {
  // 45 deg on joint_5 at 90 deg/s, 360 deg/s²: 0.25 s accel, 0.25 s cruise, 0.25 s decel.
  const Trajectory traj(Robot(), Zero(), {Move(Deg({30, 20, -10, 0, 45, 0}), 90, 360)});
  EXPECT_NEAR(traj.Duration(), 0.75, 1e-12);
  const Eigen::VectorXd peak = traj.PeakSpeed() / kDeg;
  const double expected[] = {60, 40, 20, 0, 90, 0};  // distance / 45 × 90 deg/s
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(peak[i], expected[i], 1e-9) << i;
  const Eigen::VectorXd v = traj.Velocity(0.375) / kDeg;  // mid-cruise
  EXPECT_NEAR(v[4], 90, 1e-9);
  EXPECT_NEAR(v[2], -20, 1e-9);
  EXPECT_NEAR(traj.Acceleration(0.1)[4] / kDeg, 360, 1e-9);
  EXPECT_NEAR(traj.Acceleration(0.7)[4] / kDeg, -360, 1e-9);
}

TEST(TrajectoryMove, DefaultCapsAreTheUrdfVelocityAndFourTimesThatPerSecond) {
  // joint_1: 150 deg at 250 deg/s and 1000 deg/s²: T = 150/250 + 250/1000 = 0.85 s.
  const Trajectory traj(Robot(), Deg({-75, 0, 0, 0, 0, 0}), {Move(Deg({75, 0, 0, 0, 0, 0}))});
  EXPECT_NEAR(traj.Duration(), 0.85, 1e-12);
  EXPECT_NEAR(traj.PeakSpeed()[0], Robot().joints[Robot().q_joints[0]].max_velocity, 1e-12);
  EXPECT_NEAR(traj.Acceleration(0.1)[0] / kDeg, 1000, 1e-9);
}

TEST(TrajectoryMove, AllJointsArriveTogetherWithTheSameProfileShape) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-60, 60);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q0 = Deg({u(rng), u(rng), u(rng) / 2, u(rng), u(rng), u(rng)});
    const Eigen::VectorXd q1 = Deg({u(rng), u(rng), u(rng) / 2, u(rng), u(rng), u(rng)});
    const Trajectory traj(Robot(), q0, {Move(q1)});
    const double T = traj.Duration();
    // Default caps scale together (accel = 4 × speed), so the slowest joint sets both T and the
    // shape and T is its own minimum time.
    double slowest = 0;
    for (int i = 0; i < 6; ++i) {
      const double d = std::abs(q1[i] - q0[i]);
      const double v = Robot().joints[Robot().q_joints[i]].max_velocity, a = 4 * v;
      slowest = std::max(slowest, d >= v * v / a ? d / v + v / a : 2 * std::sqrt(d / a));
    }
    EXPECT_NEAR(T, slowest, 1e-12);
    for (int k = 1; k < 200; ++k) {
      const double t = T * k / 200.0;
      const Eigen::VectorXd q = traj.Position(t), v = traj.Velocity(t);
      const double s = (q[0] - q0[0]) / (q1[0] - q0[0]);  // progress of joint_1, 0..1
      ASSERT_GT(s, 0);
      ASSERT_LT(s, 1);
      for (int i = 1; i < 6; ++i) {
        EXPECT_NEAR((q[i] - q0[i]) / (q1[i] - q0[i]), s, 1e-9) << "trial " << trial << " t " << t;
        EXPECT_GT(v[i] * (q1[i] - q0[i]), 0) << "joint " << i << " stopped early at t " << t;
      }
    }
  }
}

TEST(TrajectoryMove, ShortMoveIsATriangle) {
  // 2 deg at ≤ 90 deg/s, 360 deg/s²: cruise speed is never reached; T = 2 sqrt(d / a).
  const Trajectory traj(Robot(), Zero(), {Move(Deg({2, 0, 0, 0, 0, 0}), 90, 360)});
  const double T = 2 * std::sqrt(2.0 / 360);
  EXPECT_NEAR(traj.Duration(), T, 1e-12);
  const double peak = std::sqrt(2.0 * 360);  // deg/s, = a T / 2, below the 90 deg/s cap
  EXPECT_LT(peak, 90);
  EXPECT_NEAR(traj.PeakSpeed()[0] / kDeg, peak, 1e-9);
  EXPECT_NEAR(traj.Velocity(T / 2)[0] / kDeg, peak, 1e-9);
  for (int k = 1; k < 100; ++k) {
    const double t = T * k / 100.0;
    const double v = traj.Velocity(t)[0] / kDeg;
    EXPECT_NEAR(v, 360 * std::min(t, T - t), 1e-9) << t;  // no flat top
    if (k == 50) continue;                                // the switch itself: either side is right
    EXPECT_NEAR(traj.Acceleration(t)[0] / kDeg, t < T / 2 ? 360 : -360, 1e-9) << t;
  }
}

TEST(TrajectoryMove, MixedBottlenecksStillRespectEveryCap) {
  // joint_1 is speed-bound (100 deg at 10 deg/s, 100 deg/s²: alone 10.1 s with 0.1 s ramps);
  // joint_2 is acceleration-bound (10 deg at 10 deg/s, 1 deg/s²: alone 6.32 s). Giving joint_2
  // joint_1's shape would need 10 deg/s² on it; the common shape is T = 11 s with 1 s ramps.
  MoveSegment m;
  m.target = Deg({100, 10, 0, 0, 0, 0});
  m.max_speed = Deg({10, 10, 10, 10, 10, 10});
  m.max_accel = Deg({100, 1, 100, 100, 100, 100});
  const Trajectory traj(Robot(), Zero(), {m});
  EXPECT_NEAR(traj.Duration(), 11, 1e-12);
  EXPECT_NEAR(traj.PeakSpeed()[0] / kDeg, 10, 1e-9);
  EXPECT_NEAR(traj.PeakSpeed()[1] / kDeg, 1, 1e-9);
  EXPECT_NEAR(traj.Acceleration(0.5)[0] / kDeg, 10, 1e-9);
  EXPECT_NEAR(traj.Acceleration(0.5)[1] / kDeg, 1, 1e-9);
  for (int k = 0; k <= 11000; ++k) {
    const Eigen::VectorXd a = traj.Acceleration(k * 1e-3).cwiseAbs() / kDeg;
    ASSERT_LE(a[1], 1 + 1e-9) << k;
  }
}

TEST(TrajectoryMove, RandomMovesNeverExceedTheirCapsAndSaturateOne) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-100, 60), frac(0.05, 1), acc(50, 2000);
  for (int trial = 0; trial < 30; ++trial) {
    MoveSegment m;
    m.target = Deg({pos(rng), pos(rng), pos(rng), pos(rng), pos(rng), pos(rng)});
    m.max_speed.resize(6);
    m.max_accel.resize(6);
    for (int i = 0; i < 6; ++i) {
      m.max_speed[i] = frac(rng) * Robot().joints[Robot().q_joints[i]].max_velocity;
      m.max_accel[i] = acc(rng) * kDeg;
    }
    const Trajectory traj(Robot(), Deg({5, -5, 10, -10, 20, -20}), {m});
    const int n = 5000;
    double speed_use = 0, accel_use = 0;  // largest fraction of a cap used by any joint
    for (int k = 0; k <= n; ++k) {
      const double t = traj.Duration() * k / n;
      const Eigen::VectorXd v = traj.Velocity(t), a = traj.Acceleration(t);
      for (int i = 0; i < 6; ++i) {
        ASSERT_LE(std::abs(v[i]), m.max_speed[i] * (1 + 1e-9)) << trial << " joint " << i;
        ASSERT_LE(std::abs(a[i]), m.max_accel[i] * (1 + 1e-9)) << trial << " joint " << i;
        speed_use = std::max(speed_use, std::abs(v[i]) / m.max_speed[i]);
        accel_use = std::max(accel_use, std::abs(a[i]) / m.max_accel[i]);
      }
    }
    // Time-optimal within the common shape: some joint always uses its full acceleration.
    EXPECT_NEAR(accel_use, 1, 1e-9) << trial;
    for (int i = 0; i < 6; ++i) EXPECT_LE(traj.PeakSpeed()[i], m.max_speed[i] * (1 + 1e-12));
    EXPECT_LE(speed_use, 1 + 1e-9);
  }
}

TEST(TrajectoryMove, MoveToTheCurrentPositionTakesNoTime) {
  const Eigen::VectorXd q = Deg({1, 2, 3, 4, 5, 6});
  const Trajectory traj(Robot(), q, {Move(q), HoldSegment{1}, Move(q)});
  EXPECT_DOUBLE_EQ(traj.Duration(), 1);
  ExpectExact(traj.Position(0.5), q);
  ExpectExact(traj.PeakSpeed(), Zero());
}

// ---- sines and holds -----------------------------------------------------------------------

/// Length of a sine joint's oscillation: whole half periods that fit in the duration, s.
double Window(double amplitude_deg, double peak_speed_deg_s, double duration) {
  const double half = M_PI / (peak_speed_deg_s / std::abs(amplitude_deg));
  return std::floor(duration / half) * half;
}

TEST(TrajectorySine, SteadyPeakSpeedAndAmplitudeMatchTheRequest) {
  const Eigen::VectorXd c = Deg({10, -20, 30, 5, 40, -50});
  const Eigen::VectorXd A = Deg({20, 10, 0, -30, 0, 0});
  const Eigen::VectorXd v = Deg({90, 45, 0, 120, 0, 0});
  const Trajectory traj(Robot(), c, {Sine(A, v, 4, 0.5)});
  EXPECT_DOUBLE_EQ(traj.Duration(), 4);
  // Windows: joints 1 and 2 five half periods of 0.698 s, joint 4 five of 0.785 s.
  const double window[] = {Window(20, 90, 4), Window(10, 45, 4), 0, Window(-30, 120, 4), 0, 0};
  EXPECT_NEAR(window[0], 5 * M_PI / 4.5, 1e-12);
  Eigen::VectorXd max_speed = Zero(), max_dev = Zero(), all_speed = Zero();
  for (int k = 0; k <= 40000; ++k) {
    const double t = 4.0 * k / 40000;
    const Eigen::VectorXd q = traj.Position(t), qd = traj.Velocity(t);
    all_speed = all_speed.cwiseMax(qd.cwiseAbs());
    for (int i = 0; i < 6; ++i) {
      if (t >= window[i]) {  // zero amplitude, or done: exactly still at the centre
        ASSERT_EQ(q[i], c[i]) << i << " " << t;
        ASSERT_EQ(qd[i], 0) << i << " " << t;
      } else if (t >= 0.5 && t <= window[i] - 0.5) {  // the steady part
        max_speed[i] = std::max(max_speed[i], std::abs(qd[i]));
        max_dev[i] = std::max(max_dev[i], std::abs(q[i] - c[i]));
      }
    }
  }
  for (int i : {0, 1, 3}) {
    EXPECT_NEAR(max_speed[i], v[i], 0.01 * v[i]) << i;
    EXPECT_NEAR(max_speed[i], v[i], 1e-6) << i;  // in fact exact up to the sampling
    EXPECT_NEAR(max_dev[i], std::abs(A[i]), 1e-6) << i;
    // Ramps of 0.5 s are longer than 0.3 period: no overshoot, the peak is the request.
    EXPECT_NEAR(traj.PeakSpeed()[i], v[i], 1e-12) << i;
    EXPECT_NEAR(traj.PeakSpeed()[i], all_speed[i], 1e-6) << i;
  }
  // Negative amplitude: joint_4 starts downwards.
  EXPECT_LT(traj.Position(0.3)[3], c[3]);
  ExpectExact(traj.Position(4), c);
  ExpectExact(traj.Velocity(4 - 1e-6), Zero());
}

TEST(TrajectorySine, SteadyPartIsThePureSinusoidAndTheRampIsClamped) {
  const Eigen::VectorXd c = Deg({0, 10, 0, 0, 0, 0});
  const double A = 10 * kDeg, w = (90 * kDeg) / A;  // period 0.698 s
  // Duration 1 s holds two half periods (window 0.698 s): the 0.5 s ramp is clamped to 0.175 s.
  const Trajectory traj(Robot(), c,
                        {Sine(Deg({10, 10, 0, 0, 0, 0}), Deg({90, 90, 0, 0, 0, 0}), 1)});
  const double window = 2 * M_PI / w;
  for (double f : {0.25, 0.3, 0.5, 0.6, 0.75}) {
    const double t = f * window;
    EXPECT_NEAR(traj.Position(t)[1], c[1] + A * std::sin(w * t), 1e-15) << t;
    EXPECT_NEAR(traj.Velocity(t)[1], A * w * std::cos(w * t), 1e-14) << t;
  }
  // Inside the ramps the envelope is below 1: raised cosine, 0.5 at half the ramp.
  EXPECT_NEAR(traj.Position(window / 8)[0], 0.5 * A * std::sin(w * window / 8), 1e-15);
  EXPECT_NEAR(traj.Position(7 * window / 8)[0], 0.5 * A * std::sin(w * 7 * window / 8), 1e-15);
  EXPECT_LT(std::abs(traj.Position(window / 4 - 0.01)[0]), A * std::sin(w * (window / 4 - 0.01)));
  // After the window: at the centre, at rest, until the segment ends.
  for (double t : {window, 0.8, 0.9, 1.0}) {
    ExpectExact(traj.Position(t), c);
    ExpectExact(traj.Velocity(t), Zero());
  }
}

TEST(TrajectorySine, ShortRampsOvershootAndPeakSpeedReportsIt) {
  // 30 deg at 30 deg/s (period 6.28 s) with a 0.2 s ramp: w ramp = 0.2, well below 2.
  const Trajectory traj(Robot(), Zero(),
                        {Sine(Deg({30, 0, 0, 0, 0, 0}), Deg({30, 0, 0, 0, 0, 0}), 7, 0.2)});
  double measured = 0;
  for (int k = 0; k <= 70000; ++k)
    measured = std::max(measured, std::abs(traj.Velocity(k * 1e-4)[0]));
  EXPECT_GT(measured, 1.5 * 30 * kDeg);
  EXPECT_NEAR(traj.PeakSpeed()[0], measured, 1e-5 * measured);
}

TEST(TrajectoryHold, StaysStill) {
  const Eigen::VectorXd q1 = Deg({30, 20, -10, 0, 45, 0});
  const Trajectory traj(Robot(), Zero(),
                        {Move(q1, 90, 360), HoldSegment{1.5}, Move(Zero(), 90, 360)});
  EXPECT_NEAR(traj.Duration(), 0.75 + 1.5 + 0.75, 1e-12);
  EXPECT_NEAR(traj.SegmentStart(1), 0.75, 1e-12);
  EXPECT_NEAR(traj.SegmentEnd(1), 2.25, 1e-12);
  for (int k = 0; k < 100; ++k) {
    const double t = traj.SegmentStart(1) + (traj.SegmentEnd(1) - traj.SegmentStart(1)) * k / 100;
    ExpectExact(traj.Position(t), q1);
    ExpectExact(traj.Velocity(t), Zero());
    ExpectExact(traj.Acceleration(t), Zero());
  }
  ExpectExact(traj.Position(traj.Duration()), Zero());
}

// ---- continuity and derivatives ------------------------------------------------------------

TEST(TrajectoryContinuity, PositionAndVelocityAreContinuousAcrossSegments) {
  const Trajectory traj = Mixed();
  ASSERT_EQ(traj.SegmentCount(), 6);
  double max_accel = 0;
  for (int k = 0; k <= 100000; ++k) {
    max_accel =
        std::max(max_accel, traj.Acceleration(traj.Duration() * k / 1e5).cwiseAbs().maxCoeff());
  }
  const double max_speed = traj.PeakSpeed().maxCoeff();
  for (int i = 0; i + 1 < traj.SegmentCount(); ++i) {
    const double tb = traj.SegmentEnd(i);
    EXPECT_EQ(tb, traj.SegmentStart(i + 1));
    EXPECT_LT(traj.Velocity(tb).cwiseAbs().maxCoeff(), 1e-12) << "boundary " << i;
    for (double eps : {1e-4, 1e-6, 1e-8}) {
      const double dq = (traj.Position(tb + eps) - traj.Position(tb - eps)).cwiseAbs().maxCoeff();
      const double dv = (traj.Velocity(tb + eps) - traj.Velocity(tb - eps)).cwiseAbs().maxCoeff();
      EXPECT_LE(dq, 2 * eps * max_speed + 1e-14) << "boundary " << i << " eps " << eps;
      EXPECT_LE(dv, 2 * eps * max_accel * 1.01 + 1e-14) << "boundary " << i << " eps " << eps;
    }
  }
}

TEST(TrajectoryContinuity, VelocityAndAccelerationAreDerivatives) {
  const Trajectory traj = Mixed();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, traj.Duration());
  const double h = 1e-6;
  int smooth = 0, total = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t = k < 10000 ? traj.Duration() * k / 10000 : u(rng);
    const Eigen::VectorXd fd = (traj.Position(t + h) - traj.Position(t - h)) / (2 * h);
    ASSERT_LT((traj.Velocity(t) - fd).cwiseAbs().maxCoeff(), 2e-5) << t;
    // Acceleration jumps at profile switches: compare where both one-sided differences agree.
    const Eigen::VectorXd v = traj.Velocity(t);
    const Eigen::VectorXd fwd = (traj.Velocity(t + h) - v) / h,
                          bwd = (v - traj.Velocity(t - h)) / h;
    ++total;
    // (h × jerk is below 1e-3 rad/s² here; the jumps are ~1-20 rad/s².)
    if ((fwd - bwd).cwiseAbs().maxCoeff() > 1e-2) continue;
    ++smooth;
    ASSERT_LT((traj.Acceleration(t) - (fwd + bwd) / 2).cwiseAbs().maxCoeff(), 1e-2) << t;
  }
  EXPECT_GT(smooth, 0.99 * total);
}

TEST(TrajectoryContinuity, SineRampsStayBelowTheVelocityLimits) {
  const Trajectory traj = Mixed();
  for (int k = 0; k <= 100000; ++k) {
    const Eigen::VectorXd v = traj.Velocity(traj.Duration() * k / 1e5);
    for (int i = 0; i < 6; ++i) {
      ASSERT_LE(std::abs(v[i]), Robot().joints[Robot().q_joints[i]].max_velocity);
      ASSERT_LE(std::abs(v[i]), traj.PeakSpeed()[i] * (1 + 1e-4));
    }
  }
}

// ---- validation ----------------------------------------------------------------------------

TEST(TrajectoryValidation, MessagesNameSegmentJointAndDegrees) {
  const Eigen::VectorXd z = Zero();
  EXPECT_EQ(
      BuildError(z, {HoldSegment{1}, HoldSegment{1}, Move(Deg({0, 0, 95, 0, 0, 0}))}),
      "trajectory segment 2 (move): joint_3 target 95 deg is outside the limits [-110, 70] deg");
  EXPECT_EQ(BuildError(Deg({0, 0, 0, 0, 0}), {}), "trajectory start: expected 6 values, got 5");
  EXPECT_EQ(BuildError(Deg({0, 120, 0, 0, 0, 0}), {}),
            "trajectory start: joint_2 at 120 deg is outside the limits [-110, 110] deg");
  EXPECT_EQ(BuildError(z, {Move(Deg({0, 0, 0, 0, 0}))}),
            "trajectory segment 0 (move): target: expected 6 values, got 5");
  EXPECT_EQ(BuildError(z, {Move(z, 300)}),
            "trajectory segment 0 (move): joint_1 speed cap 300 deg/s is above the joint's "
            "velocity limit 250 deg/s");
  MoveSegment bad_caps = Move(z);
  bad_caps.max_speed = Deg({10, 10, 10, 10, 10});
  EXPECT_EQ(BuildError(z, {bad_caps}),
            "trajectory segment 0 (move): max_speed: expected 1 or 6 values, got 5");
  bad_caps.max_speed = Deg({10, 10, -10, 10, 10, 10});
  EXPECT_EQ(BuildError(z, {bad_caps}),
            "trajectory segment 0 (move): joint_3 speed cap -10 deg/s must be positive");
  bad_caps.max_speed.resize(0);
  bad_caps.max_accel = Deg({100, 0, 100, 100, 100, 100});
  EXPECT_EQ(BuildError(z, {bad_caps}),
            "trajectory segment 0 (move): joint_2 acceleration cap 0 deg/s^2 must be positive");

  const Eigen::VectorXd c = Deg({0, 100, 0, 0, 0, 0});
  EXPECT_EQ(BuildError(c, {Sine(Deg({0, 20, 0, 0, 0, 0}), Deg({0, 45, 0, 0, 0, 0}), 2)}),
            "trajectory segment 0 (sine): joint_2 swings over [80, 120] deg, which leaves the "
            "limits [-110, 110] deg");
  EXPECT_EQ(
      BuildError(z, {HoldSegment{1}, Sine(Deg({20, 0, 0, 0, 0, 0}), Deg({300, 0, 0, 0, 0, 0}), 2)}),
      "trajectory segment 1 (sine): joint_1 peak speed 300 deg/s is above the joint's "
      "velocity limit 250 deg/s");
  EXPECT_EQ(BuildError(z, {Sine(Deg({20, 0, 0, 0, 0, 0}), Deg({0, 0, 0, 0, 0, 0}), 2)}),
            "trajectory segment 0 (sine): joint_1 has amplitude 20 deg but peak speed 0 deg/s");
  EXPECT_EQ(BuildError(z, {Sine(Deg({20, 0, 0, 0, 0}), Deg({90, 0, 0, 0, 0, 0}), 2)}),
            "trajectory segment 0 (sine): amplitude: expected 6 values, got 5");
  EXPECT_EQ(BuildError(z, {Sine(Deg({20, 0, 0, 0, 0, 0}), Deg({90, 0, 0, 0, 0, 0}), -1)}),
            "trajectory segment 0 (sine): duration -1 s must be positive");
  EXPECT_EQ(BuildError(z, {Sine(Deg({20, 0, 0, 0, 0, 0}), Deg({90, 0, 0, 0, 0, 0}), 2, 0)}),
            "trajectory segment 0 (sine): ramp 0 s must be positive");
  // A slow, large sine with a very short ramp overshoots its peak speed while ramping in.
  EXPECT_EQ(BuildError(z, {Sine(Deg({20, 0, 0, 0, 0, 0}), Deg({90, 0, 0, 0, 0, 0}), 1)}),
            "trajectory segment 0 (sine): duration 1 s is shorter than one period (1.39626 s) of "
            "joint_1's sine");
  EXPECT_EQ(BuildError(z, {Sine(Deg({100, 0, 0, 0, 0, 0}), Deg({240, 0, 0, 0, 0, 0}), 6, 0.05)}),
            "trajectory segment 0 (sine): joint_1 reaches 404.773 deg/s while the amplitude ramps "
            "(velocity limit 250 deg/s); use a longer ramp");
  EXPECT_EQ(BuildError(z, {Move(Deg({1, 0, 0, 0, 0, 0})), HoldSegment{0}}),
            "trajectory segment 1 (hold): duration 0 s must be positive");
}

TEST(TrajectoryValidation, ErrorCarriesSegmentAndField) {
  try {
    Trajectory(Robot(), Zero(), {HoldSegment{1}, Move(Zero(), 300)});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const auto* te = dynamic_cast<const TrajectoryError*>(&e);
    ASSERT_NE(te, nullptr);
    EXPECT_EQ(te->segment(), 1);
    EXPECT_EQ(te->field(), "max_speed");
    EXPECT_EQ(te->detail(),
              "joint_1 speed cap 300 deg/s is above the joint's velocity limit 250 deg/s");
  }
}

// ---- YAML ----------------------------------------------------------------------------------

}  // namespace
}  // namespace armsight::sim
