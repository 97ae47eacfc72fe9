#include "control/separation_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace armsight::control {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// s: time constant of the closing speed's exponential smoothing.
constexpr double kClosingTimeConstant = 0.1;
constexpr double kNever = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void Bad(const std::string& what, double got) {
  std::ostringstream s;
  s << "SeparationMonitor::Update: " << what << ", got " << got;
  throw std::invalid_argument(s.str());
}

}  // namespace

const char* SafetyStateName(SafetyState state) {
  switch (state) {
    case SafetyState::kClear:
      return "clear";
    case SafetyState::kSlow:
      return "slow";
    case SafetyState::kStop:
      return "stop";
  }
  return "?";
}

SeparationMonitor::SeparationMonitor(SeparationConfig config) : config_(std::move(config)) {
  config_.ValidateOrThrow();
}

void SeparationMonitor::Reset() {
  seen_in_a_row_ = 0;
  stopped_ = false;
  clear_since_ = kNever;
  last_time_ = 0;
  last_distance_ = kInf;
  closing_ = 0;
  closing_started_ = false;
  started_ = false;
}

double SeparationMonitor::ProtectiveDistance(double robot_speed_m_s, double uncertainty_m,
                                             double extra_reaction_time_s) const {
  // ISO/TS 15066 Eq. (1) with the robot braking evenly over T_s (its stopping distance
  // v_r T_s / 2): S_p = v_h (T_r + T_s) + v_r T_r + v_r T_s / 2 + C + Z.
  const SeparationConfig& c = config_;
  const double T_r = c.reaction_time_s + extra_reaction_time_s, T_s = c.stopping_time_s;
  return c.human_speed_m_s * (T_r + T_s) + robot_speed_m_s * T_r + robot_speed_m_s * T_s / 2 +
         c.intrusion_distance_m + c.uncertainty_m + uncertainty_m;
}

SafetyDecision SeparationMonitor::Update(const SafetyInput& in) {
  if (!std::isfinite(in.time)) Bad("expected a finite time", in.time);
  if (started_ && in.time < last_time_) {
    std::ostringstream s;
    s << "SeparationMonitor::Update: time went back from " << last_time_ << " s to " << in.time
      << " s";
    throw std::invalid_argument(s.str());
  }
  if (std::isnan(in.distance_m)) Bad("expected a distance (+inf: no obstacle)", in.distance_m);
  if (!(in.robot_speed_m_s >= 0) || !std::isfinite(in.robot_speed_m_s))
    Bad("expected a robot speed >= 0", in.robot_speed_m_s);
  if (!(in.tracking_uncertainty_m >= 0) || !std::isfinite(in.tracking_uncertainty_m)) {
    Bad("expected a tracking uncertainty >= 0", in.tracking_uncertainty_m);
  }
  if (!(in.extra_reaction_time_s >= 0) || !std::isfinite(in.extra_reaction_time_s)) {
    Bad("expected an extra reaction time >= 0", in.extra_reaction_time_s);
  }

  SafetyDecision out;
  // An obstacle acts once it has been seen in confirm_frames updates in a row.
  seen_in_a_row_ = std::isfinite(in.distance_m) ? seen_in_a_row_ + 1 : 0;
  const double d = seen_in_a_row_ >= config_.confirm_frames ? in.distance_m : kInf;
  out.distance_m = d;

  // Closing speed -dd/dt, smoothed exponentially (time constant kClosingTimeConstant); the first
  // difference after a gap starts the filter.
  const double dt = started_ ? in.time - last_time_ : 0;
  if (!std::isfinite(d) || !std::isfinite(last_distance_)) {
    closing_ = 0;
    closing_started_ = false;
  } else if (dt > 0) {
    const double raw = -(d - last_distance_) / dt;
    closing_ = closing_started_
                   ? closing_ + (1 - std::exp(-dt / kClosingTimeConstant)) * (raw - closing_)
                   : raw;
    closing_started_ = true;
  }
  last_distance_ = d;
  last_time_ = in.time;
  started_ = true;
  out.closing_speed_m_s = std::max(0.0, closing_);
  out.time_to_contact_s =
      out.closing_speed_m_s > 1e-6 && std::isfinite(d) ? d / out.closing_speed_m_s : kInf;

  const double S_p =
      ProtectiveDistance(in.robot_speed_m_s, in.tracking_uncertainty_m, in.extra_reaction_time_s);
  out.protective_distance_m = S_p;
  if (!stopped_ && d < S_p) {
    stopped_ = true;  // protective stop, latched
    clear_since_ = kNever;
  } else if (stopped_) {
    if (d > S_p + config_.resume_margin_m) {
      if (std::isnan(clear_since_)) clear_since_ = in.time;
      if (in.time - clear_since_ >= config_.resume_clear_s) {
        stopped_ = false;
        clear_since_ = kNever;
      }
    } else {
      clear_since_ = kNever;
    }
  }
  if (stopped_) {
    out.state = SafetyState::kStop;
    out.speed_scale = 0;
  } else if (d >= S_p + config_.slow_margin_m) {
    out.state = SafetyState::kClear;
    out.speed_scale = 1;
  } else {
    out.state = SafetyState::kSlow;  // S_p <= d < S_p + slow_margin (so slow_margin > 0 here)
    out.speed_scale = std::clamp((d - S_p) / config_.slow_margin_m, 0.0, 1.0);
  }
  return out;
}

}  // namespace armsight::control
