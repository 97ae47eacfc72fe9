#pragma once
/// @file Speed-and-separation monitoring in the spirit of ISO/TS 15066 (clause 5.5.4): the
/// protective separation distance
///   S_p = v_h (T_r + T_s) + v_r T_r + v_r T_s / 2 + C + Z
/// (v_h the person's speed, v_r the robot's towards them, T_r the reaction time, T_s the
/// stopping time, the robot braking evenly over T_s; C the intrusion distance; Z the measurement
/// uncertainty: the configured Z_d + Z_r plus the tracker's own uncertainty at the closest
/// point). The robot runs at full speed while the separation d >= S_p + slow_margin, is slowed
/// linearly to S_p, and stopped (protective stop) at d < S_p; after a stop it resumes only when
/// d > S_p + resume_margin has held for resume_clear_s. An obstacle acts only after it is seen in
/// confirm_frames frame sets in a row (single-frame noise never stops the robot).

#include "control/safety_config.hpp"

#include <limits>

namespace armsight::control {

enum class SafetyState { kClear, kSlow, kStop };
const char* SafetyStateName(SafetyState state);  ///< "clear", "slow", "stop"

struct SafetyInput {
  double time = 0;                                              ///< s
  double distance_m = std::numeric_limits<double>::infinity();  ///< Separation::distance_m
  double robot_speed_m_s = 0;         ///< v_r, Separation::robot_speed_m_s
  double tracking_uncertainty_m = 0;  ///< added to Z
  /// Extra reaction time, s (the loop's measured latency: the estimate's age when it is used).
  double extra_reaction_time_s = 0;
};

struct SafetyDecision {
  SafetyState state = SafetyState::kClear;
  double speed_scale = 1;            ///< 0..1 for the controller
  double protective_distance_m = 0;  ///< S_p at this cycle
  double distance_m =
      std::numeric_limits<double>::infinity();  ///< d as acted on (after confirm_frames)
  double closing_speed_m_s = 0;                 ///< -dd/dt, smoothed (>= 0)
  double time_to_contact_s = std::numeric_limits<double>::infinity();  ///< d / closing speed
};

class SeparationMonitor {
 public:
  explicit SeparationMonitor(SeparationConfig config);  ///< throws config::ConfigError
  void Reset();
  /// One cycle. Throws std::invalid_argument when `in.time` goes back (the same time again is
  /// fine) or is not finite, for a NaN distance, and for a negative or non-finite speed,
  /// uncertainty or extra reaction time. The closing speed is that of the acted distance,
  /// smoothed exponentially (0.1 s time constant; the first difference after a gap or an
  /// unconfirmed obstacle starts the filter), and 0 while either of the last two is +inf.
  SafetyDecision Update(const SafetyInput& in);
  /// S_p for these speeds and uncertainty (the formula above).
  double ProtectiveDistance(double robot_speed_m_s, double uncertainty_m,
                            double extra_reaction_time_s = 0) const;
  const SeparationConfig& config() const { return config_; }

 private:
  SeparationConfig config_;
  int seen_in_a_row_ = 0;
  bool stopped_ = false;
  double clear_since_ = std::numeric_limits<double>::quiet_NaN();  ///< s: since when d > S_p +
                                                                   ///< resume margin; NaN: not
  double last_time_ = 0, last_distance_ = std::numeric_limits<double>::infinity();
  double closing_ = 0;
  bool closing_started_ =
      false;  ///< closing_ holds a difference (the next one is smoothed into it)
  bool started_ = false;
};

}  // namespace armsight::control
