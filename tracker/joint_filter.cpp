#include "tracker/joint_filter.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::tracker {

void JointFilter::Reset(const Eigen::VectorXd& q, const Eigen::VectorXd& q_std, double t) {
  q_ = q;
  v_ = Eigen::VectorXd::Zero(q.size());
  Pqq_ = q_std.cwiseAbs2();
  Pqv_ = Eigen::VectorXd::Zero(q.size());
  Pvv_ = Eigen::VectorXd::Constant(q.size(), v0_std_ * v0_std_);
  t_ = std::isfinite(t) ? t : 0;
}

void JointFilter::RestartJoint(int j, double q, double q_std) {
  if (j < 0 || j >= q_.size()) return;
  q_[j] = q;
  v_[j] = 0;
  Pqq_[j] = q_std * q_std;
  Pqv_[j] = 0;
  Pvv_[j] = v0_std_ * v0_std_;
}

Eigen::VectorXd JointFilter::PredictedQ(double t) const {
  const double dt = std::isfinite(t) ? std::max(0.0, t - t_) : 0;
  return q_ + v_ * dt;
}

Eigen::VectorXd JointFilter::PredictedStd(double t) const {
  const double dt = std::isfinite(t) ? std::max(0.0, t - t_) : 0;
  // P' = F P Fᵀ + Q, F = [1 dt; 0 1], Q = σa² [dt⁴/4 dt³/2; dt³/2 dt²].
  const double a2 = accel_std_ * accel_std_;
  return (Pqq_.array() + 2 * dt * Pqv_.array() + dt * dt * Pvv_.array() + a2 * std::pow(dt, 4) / 4).sqrt();
}

void JointFilter::Update(const Eigen::VectorXd& z, const Eigen::VectorXd& z_std, double t) {
  const double dt = std::isfinite(t) ? std::max(0.0, t - t_) : 0;
  const double a2 = accel_std_ * accel_std_;
  for (int j = 0; j < q_.size(); ++j) {
    const double r = z_std[j] * z_std[j];
    const bool informed = std::isfinite(r) && std::isfinite(z[j]);
    // Predict: constant velocity, F = [1 dt; 0 1]; without information and with a decay time
    // tau, the velocity decays: F = [1 b; 0 e] with e = exp(-dt/tau), b = tau (1 - e).
    double e = 1, b = dt;
    if (!informed && tau_ > 0 && std::isfinite(tau_)) {
      e = std::exp(-dt / tau_);
      b = tau_ * (1 - e);
    }
    double q = q_[j] + v_[j] * b, v = v_[j] * e;
    double pqq = Pqq_[j] + 2 * b * Pqv_[j] + b * b * Pvv_[j] + a2 * std::pow(dt, 4) / 4;
    double pqv = e * (Pqv_[j] + b * Pvv_[j]) + a2 * std::pow(dt, 3) / 2;
    double pvv = e * e * Pvv_[j] + a2 * dt * dt;
    // Update with H = [1 0]: gain K = P Hᵀ / (pqq + r).
    if (informed) {
      if (!(std::isfinite(pqq) && std::isfinite(pqv) && std::isfinite(pvv))) {
        // A step so long that the prediction's covariance overflows: the prediction knows
        // nothing; restart at the measurement (at rest, as Reset does).
        q = z[j];
        v = 0;
        pqq = r;
        pqv = 0;
        pvv = v0_std_ * v0_std_;
      } else if (const double s = pqq + r, innovation = z[j] - q; dt > 0 && innovation * innovation > gate_ * gate_ * s) {
        // Manoeuvre: restart from z, velocity by finite difference (var (r + Pqq) / dt²),
        // within the joint's speed limit.
        v = (z[j] - q_[j]) / dt;
        if (j < vmax_.size() && vmax_[j] > 0) v = std::clamp(v, -vmax_[j], vmax_[j]);
        pvv = (r + Pqq_[j]) / (dt * dt);
        pqv = r / dt;
        q = z[j];
        pqq = r;
      } else {
        const double kq = pqq / s, kv = pqv / s;
        q += kq * innovation;
        v += kv * innovation;
        // P - K H P, written so that a long prediction (pqq >> r, kq -> 1) keeps the
        // measurement's variance instead of cancelling to 0: (1 - kq) = r / s.
        pvv = std::max(0.0, pvv - kv * pqv);
        pqv = pqv * (r / s);
        pqq = pqq * (r / s);
      }
    }
    q_[j] = q;
    v_[j] = v;
    Pqq_[j] = pqq;
    Pqv_[j] = pqv;
    Pvv_[j] = pvv;
  }
  t_ = std::isfinite(t) ? std::max(t, t_) : t_;
}

}  // namespace armsight::tracker
