#pragma once
/// @file Joint-space trajectories: the ground-truth joint angles of the simulated robot at any
/// sim time. A trajectory is a start configuration and a list of segments (moves, sines, holds)
/// played one after another. Every segment starts and ends at rest, so position and velocity are
/// continuous across segment boundaries (acceleration is only piecewise continuous).

#include "robots/robot_model.hpp"

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace armsight::sim {

/// Default acceleration cap of a move, as a multiple of the joint's speed cap, 1/s: with 4 a
/// joint reaches its cruise speed in 0.25 s (90 deg/s -> 360 deg/s²).
constexpr double kDefaultAccelPerSpeed = 4.0;
/// Default length of the amplitude ramp at each end of a sine segment, s.
constexpr double kDefaultSineRamp = 0.5;

/// Joint-space point-to-point move with a synchronized trapezoidal velocity profile: all joints
/// start together, use the same accel/cruise/decel time fractions (scaled to their own distance)
/// and arrive together. The duration is the shortest one for which no joint exceeds its caps.
///
/// Caps: empty = the default; one value = the same cap for every joint; else one per joint.
/// A speed cap above a joint's URDF velocity limit is an error (it is not clamped: the harness
/// never runs a different motion than the one asked for). Limits are checked with a slack of
/// 1e-9 rad (positions) and 1e-9 relative (speeds), so "70 deg" or "250 deg/s" written at a limit
/// pass despite the URDF's 15 digits.
struct MoveSegment {
  Eigen::VectorXd target;     ///< rad, one per joint
  Eigen::VectorXd max_speed;  ///< rad/s; default: each joint's URDF velocity limit
  Eigen::VectorXd max_accel;  ///< rad/s²; default: kDefaultAccelPerSpeed × the joint's speed cap
};

/// Per-joint sinusoid about the position where the segment starts (the centre c):
///   q(t) = c + A · e(t) · sin(ω t),  ω = peak_speed / |A|,  t from the segment start.
/// Duration and phase: the phase is 0 at the segment start, and each joint oscillates for the
/// largest whole number of half periods (π / ω) that fits in the duration, its "window"; it then
/// rests at c for the rest of the segment (less than half a period). The window must hold at
/// least one full period. The envelope e(t) rises 0 -> 1 as a raised cosine over the first
/// `ramp` seconds of the window and falls back to 0 over its last `ramp` seconds (ramp clamped to
/// a quarter of the window). e and e' are 0 at the window ends, so each joint starts and ends at
/// c at rest, and the ramps sit at zero crossings of the sinusoid.
/// Between the ramps the peak speed is exactly |A| ω = peak_speed and the excursion exactly A.
/// While ramping the speed stays below peak_speed when ramp >= ~0.3 period (ω ramp >= 2); for
/// shorter ramps it overshoots (up to ~69 % for very short ones), and exceeding the joint's URDF
/// velocity limit there is an error. A negative amplitude starts the joint moving downwards;
/// joints with zero amplitude stay still.
struct SineSegment {
  Eigen::VectorXd amplitude;       ///< A, rad, one per joint
  Eigen::VectorXd peak_speed;      ///< rad/s, one per joint, >= 0 (> 0 where A != 0)
  double duration = 0;             ///< s, > 0
  double ramp = kDefaultSineRamp;  ///< s, > 0; clamped to a quarter of each joint's window
};

/// Stay still.
struct HoldSegment {
  double duration = 0;  ///< s, > 0
};

using Segment = std::variant<MoveSegment, SineSegment, HoldSegment>;

/// "move", "sine" or "hold".
const char* SegmentTypeName(const Segment& segment);

/// Thrown by the Trajectory constructor for invalid input. what() is
/// "trajectory segment N (TYPE): DETAIL" (N counts from 0) or "trajectory start: DETAIL".
class TrajectoryError : public std::invalid_argument {
 public:
  TrajectoryError(int segment, const std::string& type, const std::string& field,
                  const std::string& detail);
  /// Index of the offending segment, from 0; -1 for the start configuration.
  int segment() const { return segment_; }
  /// The offending member: "start", "target", "max_speed", "max_accel", "amplitude",
  /// "peak_speed", "duration" or "ramp".
  const std::string& field() const { return field_; }
  /// The message without the "trajectory ...: " prefix.
  const std::string& detail() const { return detail_; }

 private:
  int segment_ = -1;
  std::string field_;
  std::string detail_;
};

/// An immutable joint-space trajectory. Times are seconds from the trajectory start; before 0 it
/// is at the start at rest, after Duration() at the final position at rest.
class Trajectory {
 public:
  /// Validates and precomputes everything; throws TrajectoryError (a std::invalid_argument)
  /// naming the segment, the joint and the values in degrees.
  Trajectory(const RobotModel& robot, const Eigen::VectorXd& q0, std::vector<Segment> segments);

  int dof() const { return static_cast<int>(joint_names_.size()); }
  const std::vector<std::string>& JointNames() const { return joint_names_; }
  double Duration() const { return duration_; }

  Eigen::VectorXd Position(double t) const;      ///< rad
  Eigen::VectorXd Velocity(double t) const;      ///< rad/s
  Eigen::VectorXd Acceleration(double t) const;  ///< rad/s² (one-sided at profile switches)
  /// Largest |velocity| of each joint over the whole trajectory, rad/s, precomputed: exact for
  /// moves and for the steady part of sines, sampled (1000 samples a period) in the sine ramps.
  const Eigen::VectorXd& PeakSpeed() const { return peak_speed_; }

  const Eigen::VectorXd& Start() const { return q0_; }   ///< rad
  const Eigen::VectorXd& End() const { return q_end_; }  ///< rad
  /// The segments as given (caps not filled in).
  const std::vector<Segment>& Segments() const { return segments_; }
  int SegmentCount() const { return static_cast<int>(pieces_.size()); }
  double SegmentStart(int i) const { return pieces_[i].t0; }                      ///< s
  double SegmentEnd(int i) const { return pieces_[i].t0 + pieces_[i].duration; }  ///< s

 private:
  enum class Kind { kMove, kSine, kHold };
  /// A segment resolved to numbers, on the trajectory time line.
  struct Piece {
    Kind kind = Kind::kHold;
    double t0 = 0;            ///< s, start on the trajectory time line
    double duration = 0;      ///< s
    Eigen::VectorXd q_start;  ///< rad
    Eigen::VectorXd q_end;    ///< rad
    // Move: q = q_start + delta · s(t) with one normalised profile s: 0 -> 1 for all joints.
    Eigen::VectorXd delta;  ///< rad, q_end - q_start
    double accel_time = 0;  ///< s, length of the accel (and decel) phase
    double peak_rate = 0;   ///< 1/s, cruise ds/dt
    double accel_rate = 0;  ///< 1/s², |d²s/dt²| in the accel and decel phases
    // Sine.
    Eigen::VectorXd amplitude;  ///< rad
    Eigen::VectorXd omega;      ///< rad/s (0 where the amplitude is 0)
    Eigen::VectorXd window;     ///< s, per joint: whole half periods, <= duration
    Eigen::VectorXd ramp;       ///< s, per joint: effective (clamped) ramp
  };
  /// Index of the piece that covers 0 < t < Duration().
  size_t PieceAt(double t) const;
  /// Writes position, velocity and acceleration of piece p at local time tau into the outputs
  /// (any may be null).
  static void Evaluate(const Piece& p, double tau, Eigen::VectorXd* q, Eigen::VectorXd* v,
                       Eigen::VectorXd* a);

  std::vector<std::string> joint_names_;
  Eigen::VectorXd q0_;
  Eigen::VectorXd q_end_;
  std::vector<Segment> segments_;
  std::vector<Piece> pieces_;
  double duration_ = 0;
  Eigen::VectorXd peak_speed_;
};

}  // namespace armsight::sim
