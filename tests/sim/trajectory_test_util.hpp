#pragma once
// Helpers shared by the trajectory tests.
#include "sim/world/trajectory.hpp"

#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

namespace armsight::sim::trajectory_test {

constexpr double kDeg = M_PI / 180.0;

inline const RobotModel& Robot() {
  static const RobotModel robot =
      LoadRobot(::armsight::test::BundledRobot(), {/*load_geometry=*/false});
  return robot;
}

/// Degrees -> radians vector.
inline Eigen::VectorXd Deg(std::initializer_list<double> deg) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(deg.size()));
  int i = 0;
  for (double d : deg) v[i++] = d * kDeg;
  return v;
}

inline Eigen::VectorXd Zero() { return Eigen::VectorXd::Zero(6); }

inline void ExpectExact(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (Eigen::Index i = 0; i < actual.size(); ++i)
    EXPECT_EQ(actual[i], expected[i]) << "joint " << i;
}

inline MoveSegment Move(const Eigen::VectorXd& target, double speed_deg_s = 0,
                        double accel_deg_s2 = 0) {
  MoveSegment m;
  m.target = target;
  if (speed_deg_s > 0) m.max_speed = Eigen::VectorXd::Constant(1, speed_deg_s * kDeg);
  if (accel_deg_s2 > 0) m.max_accel = Eigen::VectorXd::Constant(1, accel_deg_s2 * kDeg);
  return m;
}

inline SineSegment Sine(const Eigen::VectorXd& amplitude, const Eigen::VectorXd& peak_speed,
                        double duration, double ramp = kDefaultSineRamp) {
  SineSegment s;
  s.amplitude = amplitude;
  s.peak_speed = peak_speed;
  s.duration = duration;
  s.ramp = ramp;
  return s;
}

/// The message of the TrajectoryError thrown by building this trajectory ("" when none).
inline std::string BuildError(const Eigen::VectorXd& q0, const std::vector<Segment>& segments) {
  try {
    Trajectory(Robot(), q0, segments);
  } catch (const TrajectoryError& e) { return e.what(); }
  return "";
}

/// A trajectory with every segment type and several boundaries.
inline Trajectory Mixed() {
  return Trajectory(Robot(), Deg({10, -20, 30, 0, 40, -50}),
                    {Move(Deg({30, 20, -10, 0, 45, 0}), 90, 360),
                     Sine(Deg({20, 10, 0, 30, 0, 90}), Deg({90, 45, 0, 120, 0, 300}), 4),
                     HoldSegment{0.7}, Move(Deg({-60, 50, -80, 100, -90, 200})),
                     Sine(Deg({0, 0, 15, 0, 25, 0}), Deg({0, 0, 120, 0, 200, 0}), 1.3, 0.5),
                     Move(Deg({0, 0, 0, 0, 0, 0}), 120)});
}

// ---- moves ---------------------------------------------------------------------------------

}  // namespace armsight::sim::trajectory_test
