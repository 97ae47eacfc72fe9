#pragma once
/// @file Visual servoing: the tracker's joint estimate drives the robot's joint references until
/// the robot is where the cameras say the target is, so that encoder offsets and link sag its
/// own controller does not know are removed (docs/servo.md).
///
/// Per control cycle, at command time t with encoder feedback e(t) and the tracker's estimate
/// q_v of frames taken at t_v (older than t by the tracker's latency):
///   c       = q_v - e(t_v)                 the encoders' error as the cameras see it
///   q̂(t)    = e(t) + c                      the estimate carried to t by the encoders' motion
///                                           since t_v (latency compensation; off: q̂ = q_v)
///   r*      = q_target - c                  the encoder reference that puts the joints on target
///   v       = clamp(gain (r* - r), ±v_max s), then |v - v_prev| <= a_max dt   (per joint)
///   r      += v dt
/// with e(t_v) interpolated from the feedback history the controller keeps (5 s; older t_v: the
/// oldest sample), r the reference it streams (within the joint limits, r* too), s the speed
/// scale (safety), and v = 0 on a joint within the dead band of r*. The desired speed is also
/// held to the braking distance (it can stop at a_max within |r* - r|: no overshoot, see
/// BrakingSpeed in servo_controller.cpp); the reference's qd is v. A joint whose estimate is
/// not usable (std above max_std, or not finite) keeps its last correction c. Open
/// loop (enabled: false) is c = 0. A lost track, or a needed joint whose std exceeds max_std
/// for unobservable_frames new estimates after the cameras had seen it (servo_config.hpp),
/// stops the robot at a_max (a controlled stop, ISO 10218 category 2) with r* frozen; it moves
/// again after resume_frames good estimates (new ones: a repeated estimate_time does not count).
/// Speed scale 0 is a protective stop the same way, but it moves again as soon as the scale is
/// above 0; while both apply, the state is kProtectiveStop.

#include "control/robot_interface.hpp"
#include "control/servo_config.hpp"
#include "robots/robot_model.hpp"

#include <deque>
#include <string>
#include <vector>

namespace armsight::control {

/// What the controller does this cycle.
enum class ServoState {
  kMoving,                ///< towards the target
  kSettled,               ///< every joint within the dead band of its goal
  kSlowed,                ///< moving, speed scaled down by the safety monitor (0 < s < 1)
  kStoppingLost,          ///< stopping (or stopped): the track is lost
  kStoppingUnobservable,  ///< stopping (or stopped): a needed joint is not observable
  kProtectiveStop,        ///< stopping (or stopped): speed scale 0 (separation monitor)
};
const char* ServoStateName(ServoState state);  ///< "moving", "settled", ... as in servo.csv

/// One cycle's input.
struct ServoInput {
  double time = 0;             ///< s, the command time
  JointFeedback feedback;      ///< the robot's encoders now (RobotInterface::Read)
  bool has_estimate = false;   ///< false: no estimate yet (or the tracker has none): hold
  Eigen::VectorXd q_estimate;  ///< rad, the tracker's estimate, as it finished
  Eigen::VectorXd q_std;       ///< rad per joint (+inf: unobservable)
  double estimate_time = 0;    ///< s, the time of the frames it was made from
  bool lost = false;           ///< the tracker's lost flag
  double speed_scale = 1;      ///< 0..1 from the safety monitor; 0: protective stop
};

struct ServoCommand {
  JointReference reference;  ///< what was sent (encoder space)
  ServoState state = ServoState::kMoving;
  Eigen::VectorXd q_compensated;  ///< q̂(t): the estimate carried to the command time
  Eigen::VectorXd goal;           ///< r*: the encoder reference that puts the joints on target
  Eigen::VectorXd error;          ///< q_target - q̂(t), rad per joint
  double speed_scale = 1;         ///< applied
};

class ServoController {
 public:
  /// `model` (the tracker's model; it must outlive the controller) gives the joint count, the
  /// joint limits the reference stays within and, for a TCP target, the kinematics. Throws
  /// config::ConfigError for a bad config (ServoConfig::ValidateOrThrow, or a `tcp_link` the
  /// model does not have). Limits: max_velocity defaults to 30°/s and is never above a joint's
  /// URDF velocity limit (where it gives one); max_acceleration defaults to 120°/s².
  ServoController(const RobotModel& model, ServoConfig config);

  /// Starts from the robot at rest at `start` (its encoders); the reference is `start` (clamped
  /// into the joint limits). A TCP target is solved here, from the start configuration: throws
  /// std::invalid_argument (naming the position and orientation error left) when it cannot be
  /// reached (servo_target.hpp), or for a wrong-size or non-finite `start`. Closed loop, the
  /// controller then holds (state kStoppingUnobservable) until resume_frames good estimates
  /// have come in, as after any stop; open loop it moves at once.
  void Reset(const JointFeedback& start);
  /// One control cycle; `in.time` must not go back. Returns the reference to Send(). Throws
  /// std::invalid_argument for time going back, a wrong-size vector, non-finite feedback or
  /// speed scale; std::logic_error before Reset().
  ServoCommand Update(const ServoInput& in);

  /// The joint target (rad): the config's, or the TCP target solved.
  const Eigen::VectorXd& target() const { return target_; }
  const ServoConfig& config() const { return config_; }

 private:
  Eigen::VectorXd EncoderAt(double t) const;  ///< e(t), interpolated in the feedback history

  /// The limited velocity of one joint towards `goal` from `reference` (dead band, braking
  /// distance, speed and acceleration limits), `stop`: towards zero at a_max.
  double JointVelocity(int j, double goal, double reference, double v_prev, double v_limit,
                       double dt, bool stop) const;

  const RobotModel& model_;
  ServoConfig config_;
  int tcp_link_ = -1;  ///< the TCP target's link (kTcp only)
  Eigen::VectorXd target_, lower_, upper_, vmax_, amax_;
  Eigen::VectorXd reference_, velocity_, correction_;
  Eigen::VectorXd goal_;      ///< r*, frozen during a stop
  std::vector<bool> needed_;  ///< the joints whose estimate must be good to move (Reset)
  double last_time_ = 0;
  bool started_ = false;
  bool stopped_ = false;   ///< a vision stop (lost, unobservable, no estimate yet) in progress
  int good_in_a_row_ = 0;  ///< new good estimates since the stop's cause went away
  ServoState stop_reason_ = ServoState::kMoving;
  bool had_estimate_ = false;
  std::vector<int> bad_in_a_row_;  ///< per joint: new estimates in a row above max_std
  std::vector<bool> seen_;         ///< per joint: some estimate had it within max_std
  double last_estimate_time_ = 0;
  std::deque<JointFeedback> history_;  ///< feedback of the last seconds, oldest first
};

}  // namespace armsight::control
