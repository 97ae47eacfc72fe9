#include "sim/world/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace armsight::sim {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
/// Slack on position limits, rad: "70 deg" in a file is 1.2217304763960306 rad, the URDF says
/// 1.22173047639603. Values this close to a limit are accepted as they are.
constexpr double kLimitSlack = 1e-9;
/// Relative slack on velocity limits, for the same reason.
constexpr double kSpeedSlack = 1e-9;

/// Whether `speed` (rad/s) is above the joint's URDF velocity limit (0 = none).
bool AboveVelocityLimit(const Joint& j, double speed) {
  return j.max_velocity > 0 && speed > j.max_velocity * (1 + kSpeedSlack);
}

/// A value in degrees for messages: 6 significant digits, no trailing zeros ("95", "-110").
std::string Deg(double rad) {
  std::ostringstream s;
  s << rad * kRadToDeg;
  return s.str();
}

std::string Num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// Fills the prefix of every message of one segment (or the start, segment = -1).
struct Reporter {
  int segment = -1;
  std::string type;
  [[noreturn]] void Fail(const std::string& field, const std::string& detail) const {
    throw TrajectoryError(segment, type, field, detail);
  }
  /// "FIELD: expected N values, got M" ("expected ..." alone for the start).
  void CheckSize(const std::string& field, const Eigen::VectorXd& v, int dof) const {
    if (v.size() != dof) {
      Fail(field, (segment < 0 ? "" : field + ": ") + "expected " + std::to_string(dof) +
                      " values, got " + std::to_string(v.size()));
    }
  }
};

/// A cap vector (empty, one value, or one per joint) expanded to one value per joint; empty
/// stays empty.
Eigen::VectorXd ExpandCap(const Reporter& r, const std::string& field, const Eigen::VectorXd& cap,
                          int dof) {
  if (cap.size() == 0 || cap.size() == dof) return cap;
  if (cap.size() == 1) return Eigen::VectorXd::Constant(dof, cap[0]);
  r.Fail(field, field + ": expected 1 or " + std::to_string(dof) + " values, got " +
                    std::to_string(cap.size()));
}

void CheckInLimits(const Reporter& r, const std::string& field, const std::string& what,
                   const RobotModel& robot, const Eigen::VectorXd& q) {
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints[robot.q_joints[i]];
    if (!(q[i] >= j.lower - kLimitSlack && q[i] <= j.upper + kLimitSlack)) {
      r.Fail(field, robot.JointName(i) + " " + what + " " + Deg(q[i]) +
                        " deg is outside the limits [" + Deg(j.lower) + ", " + Deg(j.upper) +
                        "] deg");
    }
  }
}

void CheckDuration(const Reporter& r, const std::string& field, double seconds) {
  if (!(seconds > 0) || !std::isfinite(seconds)) {
    r.Fail(field, field + " " + Num(seconds) + " s must be positive");
  }
}

/// Raised-cosine envelope of a sine segment and its first two derivatives at local time tau.
void Envelope(double tau, double duration, double ramp, double* e, double* de, double* dde) {
  const double k = M_PI / ramp;
  double sign = 1;
  double u = tau;  // time since the envelope left 0 (ramp in) or until it reaches 0 (ramp out)
  if (tau > duration - ramp) {
    u = duration - tau;
    sign = -1;
  }
  if (u >= ramp) {
    *e = 1;
    *de = *dde = 0;
    return;
  }
  const double x = k * u;
  *e = 0.5 * (1 - std::cos(x));
  *de = sign * 0.5 * k * std::sin(x);
  *dde = 0.5 * k * k * std::cos(x);
}

}  // namespace

const char* SegmentTypeName(const Segment& segment) {
  switch (segment.index()) {
    case 0:
      return "move";
    case 1:
      return "sine";
    default:
      return "hold";
  }
}

TrajectoryError::TrajectoryError(int segment, const std::string& type, const std::string& field,
                                 const std::string& detail)
    : std::invalid_argument(
          (segment < 0 ? std::string("trajectory start: ")
                       : "trajectory segment " + std::to_string(segment) + " (" + type + "): ") +
          detail),
      segment_(segment), field_(field), detail_(detail) {}

// Long (over ~80 lines) on purpose: one block per segment type (move, sine, hold), each planning
// its piece with the math and the limit checks beside it; the blocks share the running pose and
// time. Split per type it would need the private Piece in the header.
Trajectory::Trajectory(const RobotModel& robot, const Eigen::VectorXd& q0,
                       std::vector<Segment> segments)
    : q0_(q0), segments_(std::move(segments)) {
  const int n = robot.dof();
  for (int i = 0; i < n; ++i) joint_names_.push_back(robot.JointName(i));
  const Reporter start{-1, ""};
  start.CheckSize("start", q0_, n);
  CheckInLimits(start, "start", "at", robot, q0_);
  peak_speed_ = Eigen::VectorXd::Zero(n);

  Eigen::VectorXd q = q0_;
  double t = 0;
  for (size_t k = 0; k < segments_.size(); ++k) {
    const Reporter r{static_cast<int>(k), SegmentTypeName(segments_[k])};
    Piece p;
    p.t0 = t;
    p.q_start = q;
    p.q_end = q;
    if (const auto* move = std::get_if<MoveSegment>(&segments_[k])) {
      p.kind = Kind::kMove;
      r.CheckSize("target", move->target, n);
      CheckInLimits(r, "target", "target", robot, move->target);
      Eigen::VectorXd vcap = ExpandCap(r, "max_speed", move->max_speed, n);
      Eigen::VectorXd acap = ExpandCap(r, "max_accel", move->max_accel, n);
      if (vcap.size() == 0) vcap.resize(n);
      if (acap.size() == 0) acap.resize(n);
      // Synchronized profile. For joint i with distance d_i the common normalised profile s(t)
      // (accel time ta, total T) has peak speed d_i / (T - ta) and acceleration
      // d_i / ((T - ta) ta). With A = max d_i / vcap_i and B = max d_i / acap_i the caps hold
      // iff T - ta >= A and (T - ta) ta >= B; the shortest T is the trapezoid T = A + B / A,
      // ta = B / A when B <= A² (cruise reached), else the triangle T = 2 sqrt(B), ta = T / 2.
      // This is the minimum-time trapezoid of the slowest joint when one joint is the
      // bottleneck for both speed and acceleration, and the fastest common shape otherwise.
      double A = 0, B = 0;
      for (int i = 0; i < n; ++i) {
        const Joint& j = robot.joints[robot.q_joints[i]];
        const std::string& name = robot.JointName(i);
        if (move->max_speed.size() == 0) {
          if (!(j.max_velocity > 0)) {
            r.Fail("max_speed", name + " has no velocity limit in the URDF; give a speed cap");
          }
          vcap[i] = j.max_velocity;
        } else if (!(vcap[i] > 0) || !std::isfinite(vcap[i])) {
          r.Fail("max_speed", name + " speed cap " + Deg(vcap[i]) + " deg/s must be positive");
        } else if (AboveVelocityLimit(j, vcap[i])) {
          r.Fail("max_speed", name + " speed cap " + Deg(vcap[i]) +
                                  " deg/s is above the joint's velocity limit " +
                                  Deg(j.max_velocity) + " deg/s");
        } else if (j.max_velocity > 0) {
          vcap[i] = std::min(vcap[i], j.max_velocity);  // within the slack: the limit itself
        }
        if (move->max_accel.size() == 0) {
          acap[i] = kDefaultAccelPerSpeed * vcap[i];
        } else if (!(acap[i] > 0) || !std::isfinite(acap[i])) {
          r.Fail("max_accel",
                 name + " acceleration cap " + Deg(acap[i]) + " deg/s^2 must be positive");
        }
        const double d = std::abs(move->target[i] - q[i]);
        A = std::max(A, d / vcap[i]);
        B = std::max(B, d / acap[i]);
      }
      p.delta = move->target - q;
      p.q_end = move->target;
      if (A > 0) {
        if (B <= A * A) {
          p.duration = A + B / A;
          p.accel_time = B / A;
        } else {
          p.duration = 2 * std::sqrt(B);
          p.accel_time = p.duration / 2;
        }
        p.peak_rate = 1 / (p.duration - p.accel_time);
        p.accel_rate = p.peak_rate / p.accel_time;
        peak_speed_ = peak_speed_.cwiseMax(p.delta.cwiseAbs() * p.peak_rate);
      }
    } else if (const auto* sine = std::get_if<SineSegment>(&segments_[k])) {
      p.kind = Kind::kSine;
      r.CheckSize("amplitude", sine->amplitude, n);
      r.CheckSize("peak_speed", sine->peak_speed, n);
      CheckDuration(r, "duration", sine->duration);
      CheckDuration(r, "ramp", sine->ramp);
      p.duration = sine->duration;
      p.amplitude = sine->amplitude;
      p.omega = Eigen::VectorXd::Zero(n);
      p.window = Eigen::VectorXd::Zero(n);
      p.ramp = Eigen::VectorXd::Ones(n);
      for (int i = 0; i < n; ++i) {
        const Joint& j = robot.joints[robot.q_joints[i]];
        const std::string& name = robot.JointName(i);
        const double amp = sine->amplitude[i], v = sine->peak_speed[i];
        if (!std::isfinite(amp)) r.Fail("amplitude", name + " amplitude must be finite");
        if (!(v >= 0) || !std::isfinite(v)) {
          r.Fail("peak_speed", name + " peak speed " + Deg(v) + " deg/s must not be negative");
        }
        if (amp == 0) continue;
        if (v == 0) {
          r.Fail("peak_speed", name + " has amplitude " + Deg(amp) + " deg but peak speed 0 deg/s");
        }
        if (AboveVelocityLimit(j, v)) {
          r.Fail("peak_speed", name + " peak speed " + Deg(v) +
                                   " deg/s is above the joint's velocity limit " +
                                   Deg(j.max_velocity) + " deg/s");
        }
        const double lo = q[i] - std::abs(amp), hi = q[i] + std::abs(amp);
        if (!(lo >= j.lower - kLimitSlack && hi <= j.upper + kLimitSlack)) {
          r.Fail("amplitude", name + " swings over [" + Deg(lo) + ", " + Deg(hi) +
                                  "] deg, which leaves the limits [" + Deg(j.lower) + ", " +
                                  Deg(j.upper) + "] deg");
        }
        const double w = v / std::abs(amp);
        const double half_period = M_PI / w;
        // Whole half periods only, so that the sinusoid crosses zero where each ramp is at 0.
        const double halves = std::floor(sine->duration / half_period * (1 + 1e-12));
        if (halves < 2) {
          r.Fail("duration", "duration " + Num(sine->duration) + " s is shorter than one period (" +
                                 Num(2 * half_period) + " s) of " + name + "'s sine");
        }
        p.omega[i] = w;
        p.window[i] = std::min(halves * half_period, sine->duration);
        p.ramp[i] = std::min(sine->ramp, p.window[i] / 4);
        // Between the ramps the speed peaks at exactly |A| w = v (the window [ramp, window -
        // ramp] holds t = half_period since there are >= 2 halves). The ramp-out mirrors the
        // ramp-in (sin(w (window - t)) = ±sin(w t)), so sample the ramp-in only: at least 1000
        // samples a period and 2000 a ramp, within ~1e-5 of the true peak.
        const double ramp = p.ramp[i];
        const int count =
            static_cast<int>(std::clamp(std::ceil(1000 * ramp / (2 * half_period)), 2000.0, 1e6));
        double ramp_peak = 0;
        for (int s = 0; s <= count; ++s) {
          const double tau = ramp * s / count;
          double e, de, dde;
          Envelope(tau, p.window[i], ramp, &e, &de, &dde);
          ramp_peak = std::max(
              ramp_peak, std::abs(amp * (de * std::sin(w * tau) + e * w * std::cos(w * tau))));
        }
        if (AboveVelocityLimit(j, ramp_peak)) {
          r.Fail("ramp", name + " reaches " + Deg(ramp_peak) +
                             " deg/s while the amplitude ramps (velocity limit " +
                             Deg(j.max_velocity) + " deg/s); use a longer ramp");
        }
        peak_speed_[i] = std::max({peak_speed_[i], v, ramp_peak});
      }
    } else {
      const auto& hold = std::get<HoldSegment>(segments_[k]);
      CheckDuration(r, "duration", hold.duration);
      p.duration = hold.duration;
    }
    t += p.duration;
    q = p.q_end;
    pieces_.push_back(std::move(p));
  }
  duration_ = t;
  q_end_ = q;
}

size_t Trajectory::PieceAt(double t) const {
  // The last piece starting at or before t (zero-length moves are skipped this way).
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                   [](double time, const Piece& p) { return time < p.t0; });
  return it == pieces_.begin() ? 0 : static_cast<size_t>(it - pieces_.begin()) - 1;
}

void Trajectory::Evaluate(const Piece& p, double tau, Eigen::VectorXd* q, Eigen::VectorXd* v,
                          Eigen::VectorXd* a) {
  const Eigen::Index n = p.q_start.size();
  if (p.kind == Kind::kHold) {
    if (q) *q = p.q_start;
    if (v) v->setZero(n);
    if (a) a->setZero(n);
  } else if (p.kind == Kind::kMove) {
    const double ta = p.accel_time, T = p.duration;
    if (tau < ta) {  // accelerating: s = accel_rate tau² / 2
      if (q) *q = p.q_start + p.delta * (0.5 * p.accel_rate * tau * tau);
      if (v) *v = p.delta * (p.accel_rate * tau);
      if (a) *a = p.delta * p.accel_rate;
    } else if (tau < T - ta) {  // cruising (empty for a triangle)
      if (q) *q = p.q_start + p.delta * (0.5 * p.peak_rate * ta + p.peak_rate * (tau - ta));
      if (v) *v = p.delta * p.peak_rate;
      if (a) a->setZero(n);
    } else {  // decelerating, written from the end so that q(T) is the target exactly
      const double u = T - tau;
      if (q) *q = p.q_end - p.delta * (0.5 * p.accel_rate * u * u);
      if (v) *v = p.delta * (p.accel_rate * u);
      if (a) *a = -p.delta * p.accel_rate;
    }
  } else {
    if (q) *q = p.q_start;
    if (v) v->setZero(n);
    if (a) a->setZero(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (p.omega[i] == 0 || tau >= p.window[i]) continue;  // still, or done: at the centre
      double e, de, dde;
      Envelope(tau, p.window[i], p.ramp[i], &e, &de, &dde);
      const double A = p.amplitude[i], w = p.omega[i];
      const double s = std::sin(w * tau), c = std::cos(w * tau);
      if (q) (*q)[i] += A * e * s;
      if (v) (*v)[i] = A * (de * s + e * w * c);
      if (a) (*a)[i] = A * (dde * s + 2 * de * w * c - e * w * w * s);
    }
  }
}

Eigen::VectorXd Trajectory::Position(double t) const {
  if (t <= 0) return q0_;
  if (t >= duration_) return q_end_;
  const Piece& p = pieces_[PieceAt(t)];
  Eigen::VectorXd q;
  Evaluate(p, t - p.t0, &q, nullptr, nullptr);
  return q;
}

Eigen::VectorXd Trajectory::Velocity(double t) const {
  if (t <= 0 || t >= duration_) return Eigen::VectorXd::Zero(dof());
  const Piece& p = pieces_[PieceAt(t)];
  Eigen::VectorXd v;
  Evaluate(p, t - p.t0, nullptr, &v, nullptr);
  return v;
}

Eigen::VectorXd Trajectory::Acceleration(double t) const {
  if (t < 0 || t > duration_ || pieces_.empty()) return Eigen::VectorXd::Zero(dof());
  // At t = Duration() the end value of the last piece that has a length (a move still
  // decelerates there).
  size_t k = PieceAt(t);
  while (k > 0 && pieces_[k].duration == 0) --k;
  const Piece& p = pieces_[k];
  Eigen::VectorXd a;
  Evaluate(p, t - p.t0, nullptr, nullptr, &a);
  return a;
}

}  // namespace armsight::sim
