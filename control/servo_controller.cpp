#include "control/servo_controller.hpp"

#include "config/config_error.hpp"
#include "config/range.hpp"
#include "control/servo_target.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace armsight::control {

namespace {

constexpr double kHistorySeconds = 5.0;  // feedback kept for e(t_v): more than any tracker latency
constexpr double kDefaultMaxVelocity = 30 * config::kDegree;       // rad/s
constexpr double kDefaultMaxAcceleration = 120 * config::kDegree;  // rad/s²

std::string Num(double v) { return config::FormatNumber(v); }

/// One value per joint from a config list: empty = `fallback`, one value = every joint.
Eigen::VectorXd PerJoint(const Eigen::VectorXd& v, int dof, double fallback) {
  if (v.size() == 0) return Eigen::VectorXd::Constant(dof, fallback);
  if (v.size() == 1) return Eigen::VectorXd::Constant(dof, v[0]);
  return v;
}

/// "WHERE: NAME: expected N values, got M", then "... expected finite values, got nan for joint_2".
void CheckVector(const RobotModel& model, const std::string& where, const std::string& name,
                 const Eigen::VectorXd& v) {
  if (v.size() != model.dof())
    throw std::invalid_argument(where + ": " + name + ": expected " + std::to_string(model.dof()) +
                                " values, got " + std::to_string(v.size()));
  for (int j = 0; j < model.dof(); ++j)
    if (!std::isfinite(v[j]))
      throw std::invalid_argument(where + ": " + name + ": expected finite values, got " +
                                  Num(v[j]) + " for " + model.JointName(j));
}

void CheckFeedback(const RobotModel& model, const std::string& where, const std::string& name,
                   const JointFeedback& f) {
  if (!std::isfinite(f.time))
    throw std::invalid_argument(where + ": " + name + ".time: expected a finite time, got " +
                                Num(f.time));
  CheckVector(model, where, name + ".q", f.q);
  if (f.qd.size() != 0) CheckVector(model, where, name + ".qd", f.qd);
}

/// The largest speed (rad/s) from which braking at `a` stops within `d`
/// (control/servo_controller.cpp).
double BrakingSpeed(double d, double a, double dt) {
  // In units of u = a dt (speed) and u dt (distance): from speed v = m + f (m whole, 0 <= f < 1),
  // slowing by u per cycle, with r += v dt after each change, covers
  //   S(v) = v + (v - 1) + ... + f = (m + 1) (m / 2 + f)
  // before it stands. The largest v with S(v) <= D: m the largest whole number with
  // m (m + 1) / 2 <= D, then f = D / (m + 1) - m / 2. S(v) >= v, so it never steps past the
  // goal in one cycle either; and if v_prev was within this bound, v_prev - u is within it at
  // the next cycle, so braking at a_max always lands at or short of the goal (S(v) -> v²/2a as
  // dt -> 0, the continuous braking distance).
  const double u = a * dt;
  const double D = d / (u * dt);
  double m = std::floor((std::sqrt(1 + 8 * D) - 1) / 2);
  if ((m + 1) * (m + 2) / 2 <= D) m += 1;  // rounding at a whole number
  if (m > 0 && m * (m + 1) / 2 > D) m -= 1;
  const double f = std::clamp(D / (m + 1) - m / 2, 0.0, 1.0);
  return (m + f) * u;
}

}  // namespace

const char* ServoStateName(ServoState state) {
  switch (state) {
    case ServoState::kMoving:
      return "moving";
    case ServoState::kSettled:
      return "settled";
    case ServoState::kSlowed:
      return "slowed";
    case ServoState::kStoppingLost:
      return "stopping_lost";
    case ServoState::kStoppingUnobservable:
      return "stopping_unobservable";
    case ServoState::kProtectiveStop:
      return "protective_stop";
  }
  return "unknown";
}

ServoController::ServoController(const RobotModel& model, ServoConfig config)
    : model_(model), config_(std::move(config)) {
  const int n = model_.dof();
  config_.ValidateOrThrow(n);
  lower_ = model_.LowerLimits();
  upper_ = model_.UpperLimits();
  vmax_ = PerJoint(config_.max_velocity, n, kDefaultMaxVelocity);
  amax_ = PerJoint(config_.max_acceleration, n, kDefaultMaxAcceleration);
  for (int j = 0; j < n; ++j) {  // never faster than the URDF allows (0: not given)
    const double urdf = model_.joints[model_.q_joints[j]].max_velocity;
    if (urdf > 0) vmax_[j] = std::min(vmax_[j], urdf);
  }
  if (config_.target_kind == ServoConfig::TargetKind::kJoints) {
    target_ = config_.target_q;
  } else if (config_.tcp_link.empty()) {
    tcp_link_ = model_.FindLink("gripper_tcp");
    if (tcp_link_ < 0) tcp_link_ = model_.FindLink("tool0");
    if (tcp_link_ < 0) tcp_link_ = static_cast<int>(model_.links.size()) - 1;
  } else {
    tcp_link_ = model_.FindLink(config_.tcp_link);
    if (tcp_link_ < 0)
      throw config::ConfigError("servo.tcp_link", "a link of " + model_.name, config_.tcp_link);
  }
}

void ServoController::Reset(const JointFeedback& start) {
  const int n = model_.dof();
  CheckFeedback(model_, "ServoController::Reset", "start", start);
  reference_ = start.q.cwiseMax(lower_).cwiseMin(upper_);
  velocity_ = Eigen::VectorXd::Zero(n);
  correction_ = Eigen::VectorXd::Zero(n);
  history_.clear();
  history_.push_back(start);
  last_time_ = start.time;

  if (config_.target_kind == ServoConfig::TargetKind::kTcp) {
    const IkResult ik = SolveTcpTarget(model_, tcp_link_, config_.T_base_tcp_target, reference_);
    if (!ik.converged) {
      std::ostringstream s;
      s << "servo.target_tcp: cannot be reached from the start configuration: the closest pose of "
        << model_.links[tcp_link_].name << " found is " << ik.position_error_m * 1e3 << " mm and "
        << ik.orientation_error_rad / config::kDegree
        << " deg off (expected within 0.1 mm and 0.01 deg, " << ik.iterations << " iterations)";
      throw std::invalid_argument(s.str());
    }
    target_ = ik.q;
  }

  needed_.assign(n, false);
  if (!config_.required_joints.empty()) {
    for (int j : config_.required_joints) needed_[j] = true;
  } else {
    for (int j = 0; j < n; ++j) needed_[j] = std::fabs(target_[j] - start.q[j]) > config_.dead_band;
  }

  goal_ = reference_;
  // Closed loop it waits for the cameras, as after any stop: resume_frames good estimates.
  stopped_ = config_.enabled;
  stop_reason_ = config_.enabled ? ServoState::kStoppingUnobservable : ServoState::kMoving;
  good_in_a_row_ = 0;
  had_estimate_ = false;
  bad_in_a_row_.assign(static_cast<size_t>(model_.dof()), 0);
  seen_.assign(static_cast<size_t>(model_.dof()), false);
  last_estimate_time_ = 0;
  started_ = true;
}

Eigen::VectorXd ServoController::EncoderAt(double t) const {
  if (t <= history_.front().time) return history_.front().q;
  if (t >= history_.back().time) return history_.back().q;
  // The first sample after t, then linear interpolation between it and the one before.
  const auto after =
      std::upper_bound(history_.begin(), history_.end(), t,
                       [](double time, const JointFeedback& f) { return time < f.time; });
  const JointFeedback& b = *after;
  const JointFeedback& a = *(after - 1);
  const double w = (t - a.time) / (b.time - a.time);
  return (1 - w) * a.q + w * b.q;
}

double ServoController::JointVelocity(int j, double goal, double reference, double v_prev,
                                      double v_limit, double dt, bool stop) const {
  if (dt <= 0) return v_prev;  // no time: no change of speed, no motion
  const double err = goal - reference;
  const double d = std::fabs(err);
  const double a = amax_[j];
  double desired = 0;
  if (!stop && d > config_.dead_band) {
    const double speed = std::min({config_.gain * d, v_limit, BrakingSpeed(d, a, dt)});
    desired = std::copysign(speed, err);
  }
  // |v - v_prev| <= a_max dt. Stopping from below a_max dt lands on exactly 0.
  const double dv = a * dt;
  return v_prev + std::clamp(desired - v_prev, -dv, dv);
}

// Long (over ~80 lines) on purpose: the controller's state machine (docs/servo.md): one case per
// state, each a few lines.
ServoCommand ServoController::Update(const ServoInput& in) {
  static const std::string where = "ServoController::Update";
  if (!started_) throw std::logic_error(where + ": called before Reset()");
  const int n = model_.dof();
  if (!std::isfinite(in.time) || in.time < last_time_)
    throw std::invalid_argument(where + ": time: expected >= " + Num(last_time_) +
                                " s (the last cycle's), got " + Num(in.time) + " s");
  CheckFeedback(model_, where, "feedback", in.feedback);
  if (in.feedback.time < history_.back().time)
    throw std::invalid_argument(where +
                                ": feedback.time: expected >= " + Num(history_.back().time) +
                                " s (the last feedback's), got " + Num(in.feedback.time) + " s");
  if (!std::isfinite(in.speed_scale))
    throw std::invalid_argument(where + ": speed_scale: expected a number in [0, 1], got " +
                                Num(in.speed_scale));
  if (in.has_estimate) {
    if (in.q_estimate.size() != n)
      throw std::invalid_argument(where + ": q_estimate: expected " + std::to_string(n) +
                                  " values, got " + std::to_string(in.q_estimate.size()));
    if (in.q_std.size() != n)
      throw std::invalid_argument(where + ": q_std: expected " + std::to_string(n) +
                                  " values, got " + std::to_string(in.q_std.size()));
    if (!std::isfinite(in.estimate_time))
      throw std::invalid_argument(where + ": estimate_time: expected a finite time, got " +
                                  Num(in.estimate_time));
  }
  const double dt = in.time - last_time_;
  last_time_ = in.time;

  // The feedback history, ~5 s of it (the oldest sample kept is at or before the window's start).
  if (in.feedback.time == history_.back().time) {
    history_.back() = in.feedback;
  } else {
    history_.push_back(in.feedback);
  }
  while (history_.size() > 1 && history_[1].time <= history_.back().time - kHistorySeconds)
    history_.pop_front();

  // c = q_v - e(t_v) per joint the estimate sees well enough; a joint it does not keeps its last c.
  const auto joint_ok = [&](int j) {
    return std::isfinite(in.q_estimate[j]) && std::isfinite(in.q_std[j]) &&
           in.q_std[j] <= config_.max_std;
  };
  bool needed_ok = true;
  bool new_estimate = false;
  if (in.has_estimate) {
    new_estimate = !had_estimate_ || in.estimate_time != last_estimate_time_;
    had_estimate_ = true;
    last_estimate_time_ = in.estimate_time;
    const Eigen::VectorXd e_v =
        config_.latency_compensation ? EncoderAt(in.estimate_time) : in.feedback.q;
    for (int j = 0; j < n; ++j) {
      const bool ok = joint_ok(j);
      int& bad = bad_in_a_row_[static_cast<size_t>(j)];
      if (ok) {
        bad = 0;
        seen_[static_cast<size_t>(j)] = true;
      } else if (new_estimate) {
        ++bad;
      }
      // A needed joint that the cameras have seen and then lose stops the robot; one they never
      // saw (a bare flange's roll) is driven by its encoder alone (c stays 0) unless
      // required_joints names it.
      const bool relied_on = seen_[static_cast<size_t>(j)] || !config_.required_joints.empty();
      if (bad >= config_.unobservable_frames && needed_[j] && relied_on) needed_ok = false;
      if (ok && !in.lost) correction_[j] = in.q_estimate[j] - e_v[j];
    }
  }

  // Vision stops (closed loop only): the cause now, else count new good estimates to resume.
  if (config_.enabled) {
    ServoState cause = ServoState::kMoving;
    if (!in.has_estimate || !needed_ok) cause = ServoState::kStoppingUnobservable;
    if (in.lost) cause = ServoState::kStoppingLost;
    if (cause != ServoState::kMoving) {
      stopped_ = true;
      stop_reason_ = cause;
      good_in_a_row_ = 0;
    } else if (stopped_ && new_estimate && ++good_in_a_row_ >= config_.resume_frames) {
      stopped_ = false;
      good_in_a_row_ = 0;
    }
  }
  const double s = std::clamp(in.speed_scale, 0.0, 1.0);
  const bool protective = s <= 0;
  const bool halt = stopped_ || protective;

  // r* = q_target - c (c = 0 open loop), within the joint limits; frozen while stopped.
  if (!halt) {
    goal_ = config_.enabled ? Eigen::VectorXd(target_ - correction_) : target_;
    goal_ = goal_.cwiseMax(lower_).cwiseMin(upper_);
  }

  bool settled = true;
  for (int j = 0; j < n; ++j) {
    double v = JointVelocity(j, goal_[j], reference_[j], velocity_[j], vmax_[j] * s, dt, halt);
    double r = reference_[j] + v * dt;
    if (r < lower_[j] || r > upper_[j]) {  // only after a goal jumped past a limit: stop there
      r = std::clamp(r, lower_[j], upper_[j]);
      v = 0;
    }
    reference_[j] = r;
    velocity_[j] = v;
    if (!(std::fabs(goal_[j] - r) <= config_.dead_band && v == 0)) settled = false;
  }

  ServoCommand cmd;
  cmd.reference.time = in.time;
  cmd.reference.q = reference_;
  cmd.reference.qd = velocity_;
  cmd.state = protective ? ServoState::kProtectiveStop
              : stopped_ ? stop_reason_
              : settled  ? ServoState::kSettled
              : s < 1    ? ServoState::kSlowed
                         : ServoState::kMoving;
  // q̂(t) = e(t) + c: with compensation c = q_v - e(t_v); without, c = q_v - e(t), so q̂ = q_v.
  cmd.q_compensated = in.feedback.q + correction_;
  cmd.goal = goal_;
  cmd.error = target_ - cmd.q_compensated;
  cmd.speed_scale = s;
  return cmd;
}

}  // namespace armsight::control
