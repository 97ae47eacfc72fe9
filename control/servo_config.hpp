#pragma once
/// @file The settings of the visual-servoing controller: a scenario's `servo:` section
/// (docs/servo.md). Plain struct, SI units inside (rad, rad/s), degrees in YAML.
///
///   servo:
///     target_deg: [20, 25, -15, 0, 40, 0]     # a joint target, or:
///     target_tcp: {xyz: [0.4, 0.1, 0.5], rpy_deg: [0, 90, 0]}   # a TCP pose in the base frame
///     gain: 2                                 # 1/s: joint velocity per unit error
///     max_velocity_deg_s: 30                  # one value, or one per joint
///     max_acceleration_deg_s2: 120            # one value, or one per joint
///     dead_band_deg: 0.05
///     max_std_deg: 3.0                        # a needed joint less certain than this: stop
///     unobservable_frames: 3                  # ... for this many new estimates in a row
///     resume_frames: 3
///     latency_compensation: true
///     enabled: true                           # false: open loop (encoders only)

#include "config/field.hpp"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace armsight::control {

struct ServoConfig {
  /// Where to go: a joint configuration (rad, one per joint), or a pose of `tcp_link` in the
  /// robot's base frame (solved to a joint target on the tracker's model, servo_target.hpp).
  enum class TargetKind { kJoints, kTcp };
  TargetKind target_kind = TargetKind::kJoints;
  Eigen::VectorXd target_q;
  Eigen::Isometry3d T_base_tcp_target = Eigen::Isometry3d::Identity();
  std::string tcp_link;  ///< "" = the model's TCP (gripper_tcp, else tool0, else the last link)

  /// false: open loop, the robot is commanded to the target by its encoders alone (the baseline
  /// a servoed run is compared with).
  bool enabled = true;
  double gain =
      2.0;  ///< 1/s: commanded joint speed per unit of remaining error (Eq. in docs/servo.md)
  /// rad/s and rad/s² per joint; one value applies to every joint. Default: 30°/s, 120°/s².
  /// The velocity is never above a joint's URDF velocity limit (where the URDF gives one).
  Eigen::VectorXd max_velocity, max_acceleration;
  double dead_band =
      0.05 * config::kDegree;  ///< rad: a joint closer than this to its goal is not moved
  /// rad: a needed joint whose estimate std is above this (or +inf: unobservable) for
  /// unobservable_frames new estimates stops the robot.
  double max_std = 3.0 * config::kDegree;
  /// 0-based joints the controller needs to see. Empty: every joint whose target differs from
  /// the start by more than the dead band, once the cameras have seen it (within max_std); a
  /// joint they never saw (a bare flange's roll) is then driven by its encoder alone. Given:
  /// these joints, seen or not (the robot does not move until they are).
  std::vector<int> required_joints;
  /// New estimates in a row a needed joint must be above max_std before it stops the robot (a
  /// tracker's std spikes for a frame while it probes a joint; a lost track stops at once).
  int unobservable_frames = 3;
  /// Good estimates in a row after a stop (lost, unobservable) before the controller moves again.
  int resume_frames = 3;
  /// Carry the estimate from its frames' time to the command time by the encoders' motion since
  /// then (servo_controller.hpp); false: use it as it is, however old.
  bool latency_compensation = true;

  /// Throws config::ConfigError naming the field as `servo:` spells it.
  void ValidateOrThrow(int dof) const;
};

/// The scalar fields of `servo:` (gain, dead_band_deg, max_std_deg, resume_frames,
/// latency_compensation, enabled); the lists and targets are read by the scenario reader.
const std::vector<config::Field<ServoConfig>>& ServoFields();

}  // namespace armsight::control
