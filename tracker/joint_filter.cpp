#include "tracker/joint_filter.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::tracker {

void JointFilter::Reset(const Eigen::VectorXd& q, const Eigen::VectorXd& q_std, double t) {
  sigma_ = {accel_std_};
  if (still_std_ > 0 && still_std_ <= accel_std_) sigma_.push_back(still_std_);
  State s;
  s.q = q;
  s.v = Eigen::VectorXd::Zero(q.size());
  s.Pqq = q_std.cwiseAbs2();
  s.Pqv = Eigen::VectorXd::Zero(q.size());
  s.Pvv = Eigen::VectorXd::Constant(q.size(), v0_std_ * v0_std_);
  models_.assign(sigma_.size(), s);
  mu_.assign(sigma_.size(),
             Eigen::VectorXd::Constant(q.size(), 1.0 / static_cast<double>(sigma_.size())));
  t_ = std::isfinite(t) ? t : 0;
  Combine();
}

void JointFilter::RestartJoint(int j, double q, double q_std) {
  if (j < 0 || j >= out_.q.size()) return;
  for (size_t m = 0; m < models_.size(); ++m) {
    State& s = models_[m];
    s.q[j] = q;
    s.v[j] = 0;
    s.Pqq[j] = q_std * q_std;
    s.Pqv[j] = 0;
    s.Pvv[j] = v0_std_ * v0_std_;
    mu_[m][j] = 1.0 / static_cast<double>(models_.size());
  }
  Combine();
}

void JointFilter::Combine() {
  // The mixture's mean and covariance: Σ μ x and Σ μ (P + (x - x̄)(x - x̄)ᵀ).
  if (models_.empty()) return;
  out_ = models_[0];
  if (models_.size() == 1) return;
  const Eigen::Index n = out_.q.size();
  for (Eigen::Index j = 0; j < n; ++j) {
    double q = 0, v = 0;
    for (size_t m = 0; m < models_.size(); ++m) {
      q += mu_[m][j] * models_[m].q[j];
      v += mu_[m][j] * models_[m].v[j];
    }
    double pqq = 0, pqv = 0, pvv = 0;
    for (size_t m = 0; m < models_.size(); ++m) {
      const State& s = models_[m];
      const double dq = s.q[j] - q, dv = s.v[j] - v;
      pqq += mu_[m][j] * (s.Pqq[j] + dq * dq);
      pqv += mu_[m][j] * (s.Pqv[j] + dq * dv);
      pvv += mu_[m][j] * (s.Pvv[j] + dv * dv);
    }
    out_.q[j] = q;
    out_.v[j] = v;
    out_.Pqq[j] = pqq;
    out_.Pqv[j] = pqv;
    out_.Pvv[j] = pvv;
  }
}

double JointFilter::acceleration_std() const {
  if (models_.size() <= 1 || out_.q.size() == 0) return accel_std_;
  double a2 = 0;
  for (size_t m = 0; m < models_.size(); ++m) a2 += mu_[m].mean() * sigma_[m] * sigma_[m];
  return std::sqrt(a2);
}

Eigen::VectorXd JointFilter::still_probability() const {
  if (models_.size() <= 1) return Eigen::VectorXd::Zero(out_.q.size());
  return mu_[1];
}

Eigen::VectorXd JointFilter::PredictedQ(double t) const {
  const double dt = std::isfinite(t) ? std::max(0.0, t - t_) : 0;
  return out_.q + out_.v * dt;  // = Σ μ (q + v dt)
}

Eigen::VectorXd JointFilter::PredictedStd(double t) const {
  const double dt = std::isfinite(t) ? std::max(0.0, t - t_) : 0;
  // Per model P' = F P Fᵀ + Q, F = [1 dt; 0 1], Q = σa² [dt⁴/4 dt³/2; dt³/2 dt²]; mixed.
  const Eigen::ArrayXd q_pred = (out_.q + out_.v * dt).array();
  Eigen::ArrayXd var = Eigen::ArrayXd::Zero(out_.q.size());
  for (size_t m = 0; m < models_.size(); ++m) {
    const State& s = models_[m];
    const double a2 = sigma_[m] * sigma_[m];
    const Eigen::ArrayXd pm =
        s.Pqq.array() + 2 * dt * s.Pqv.array() + dt * dt * s.Pvv.array() + a2 * std::pow(dt, 4) / 4;
    const Eigen::ArrayXd d = (s.q + s.v * dt).array() - q_pred;
    var += mu_[m].array() * (pm + d * d);  // one model: d = 0
  }
  return var.sqrt();
}

// Long (over ~80 lines) on purpose: the two-model IMM update in its textbook order (mixing,
// per-model Kalman update, model probabilities, combination); the steps share the models' states.
void JointFilter::Update(const Eigen::VectorXd& z, const Eigen::VectorXd& z_std, double t) {
  if (models_.empty()) return;  // not Reset yet
  const double dt = std::isfinite(t) ? std::max(0.0, t - t_) : 0;
  const size_t nm = models_.size();
  // Each model stays itself with probability p per step (a symmetric Markov chain).
  const double p_stay = nm > 1 && switch_s_ > 0 ? std::exp(-dt / switch_s_) : 1.0;
  std::vector<State> mixed = models_;
  for (Eigen::Index j = 0; j < out_.q.size(); ++j) {
    const double r = z_std[j] * z_std[j];
    const bool informed = std::isfinite(r) && std::isfinite(z[j]);
    // IMM mixing: c_k = Σ_i π_ik μ_i, μ_i|k = π_ik μ_i / c_k; each model k starts from the mixture
    // of the models' estimates weighted by μ_i|k.
    double c[2] = {1, 0};
    if (nm == 2) {
      const double mu0 = mu_[0][j], mu1 = mu_[1][j];
      c[0] = p_stay * mu0 + (1 - p_stay) * mu1;
      c[1] = (1 - p_stay) * mu0 + p_stay * mu1;
      for (size_t k = 0; k < 2; ++k) {
        if (!(c[k] > 0)) continue;
        const double w0 = (k == 0 ? p_stay : 1 - p_stay) * mu0 / c[k], w1 = 1 - w0;
        const State &s0 = models_[0], &s1 = models_[1];
        const double q = w0 * s0.q[j] + w1 * s1.q[j], v = w0 * s0.v[j] + w1 * s1.v[j];
        const double dq0 = s0.q[j] - q, dv0 = s0.v[j] - v, dq1 = s1.q[j] - q, dv1 = s1.v[j] - v;
        State& o = mixed[k];
        o.q[j] = q;
        o.v[j] = v;
        o.Pqq[j] = w0 * (s0.Pqq[j] + dq0 * dq0) + w1 * (s1.Pqq[j] + dq1 * dq1);
        o.Pqv[j] = w0 * (s0.Pqv[j] + dq0 * dv0) + w1 * (s1.Pqv[j] + dq1 * dv1);
        o.Pvv[j] = w0 * (s0.Pvv[j] + dv0 * dv0) + w1 * (s1.Pvv[j] + dv1 * dv1);
      }
    }
    double likelihood[2] = {1, 1};
    enum { kNone, kOverflow, kManoeuvre } restart = kNone;
    for (size_t k = 0; k < nm; ++k) {
      State& o = mixed[k];
      const double a2 = sigma_[k] * sigma_[k];
      // Predict: constant velocity, F = [1 dt; 0 1]; without information and with a decay time
      // tau, the velocity decays: F = [1 b; 0 e] with e = exp(-dt/tau), b = tau (1 - e).
      double e = 1, b = dt;
      if (!informed && tau_ > 0 && std::isfinite(tau_)) {
        e = std::exp(-dt / tau_);
        b = tau_ * (1 - e);
      }
      double q = o.q[j] + o.v[j] * b, v = o.v[j] * e;
      double pqq = o.Pqq[j] + 2 * b * o.Pqv[j] + b * b * o.Pvv[j] + a2 * std::pow(dt, 4) / 4;
      double pqv = e * (o.Pqv[j] + b * o.Pvv[j]) + a2 * std::pow(dt, 3) / 2;
      double pvv = e * e * o.Pvv[j] + a2 * dt * dt;
      // Update with H = [1 0]: gain K = P Hᵀ / (pqq + r).
      if (informed) {
        const double s = pqq + r, innovation = z[j] - q;
        if (!(std::isfinite(pqq) && std::isfinite(pqv) && std::isfinite(pvv))) {
          restart = kOverflow;  // a step so long that the prediction's covariance overflows
          break;
        }
        // The gate is the moving model's (the widest): failing it is a manoeuvre.
        if (k == 0 && dt > 0 && innovation * innovation > gate_ * gate_ * s) {
          restart = kManoeuvre;
          break;
        }
        const double kq = pqq / s, kv = pqv / s;
        likelihood[k] = std::exp(-0.5 * innovation * innovation / s) / std::sqrt(s);
        q += kq * innovation;
        v += kv * innovation;
        // P - K H P, written so that a long prediction (pqq >> r, kq -> 1) keeps the
        // measurement's variance instead of cancelling to 0: (1 - kq) = r / s.
        pvv = std::max(0.0, pvv - kv * pqv);
        pqv = pqv * (r / s);
        pqq = pqq * (r / s);
      }
      o.q[j] = q;
      o.v[j] = v;
      o.Pqq[j] = pqq;
      o.Pqv[j] = pqv;
      o.Pvv[j] = pvv;
    }
    if (restart != kNone) {
      // Restart from z. After a manoeuvre (a finite step), velocity by finite difference from
      // the last estimate (var (r + Pqq) / dt²), within the joint's speed limit; after an
      // overflow the prediction knows nothing: at rest, as Reset does. The moving model leads.
      double v = 0, pvv = v0_std_ * v0_std_, pqv = 0;
      if (restart == kManoeuvre) {
        v = (z[j] - out_.q[j]) / dt;
        if (j < vmax_.size() && vmax_[j] > 0) v = std::clamp(v, -vmax_[j], vmax_[j]);
        pvv = (r + out_.Pqq[j]) / (dt * dt);
        pqv = r / dt;
      }
      for (size_t k = 0; k < nm; ++k) {
        State& o = mixed[k];
        o.q[j] = z[j];
        o.v[j] = v;
        o.Pqq[j] = r;
        o.Pqv[j] = pqv;
        o.Pvv[j] = pvv;
      }
      if (nm == 2) {
        mu_[0][j] = 1;
        mu_[1][j] = 0;
      }
      continue;
    }
    if (nm == 2) {
      // μ_k ∝ c_k Λ_k (Λ: the innovation's Gaussian likelihood); without information, the prior c.
      double w0 = c[0] * likelihood[0], w1 = c[1] * likelihood[1];
      if (!(w0 + w1 > 0) || !std::isfinite(w0 + w1)) {
        w0 = c[0];
        w1 = c[1];
      }
      mu_[0][j] = w0 / (w0 + w1);
      mu_[1][j] = w1 / (w0 + w1);
    }
  }
  models_ = std::move(mixed);
  t_ = std::isfinite(t) ? std::max(t, t_) : t_;
  Combine();
}

}  // namespace armsight::tracker
