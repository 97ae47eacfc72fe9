// ArticulatedSolver::Probe and CostAlong (articulated_solver.hpp): the cost with one joint moved,
// reusing the association of the link models that joint does not move; the same number as Cost.
#include "tracker/articulated_solver.hpp"

#include "robots/kinematics.hpp"
#include "tracker/articulated_terms.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace armsight::tracker {

namespace {

using detail::Loss;
using detail::NearestOn;
using detail::PosedLinks;
using detail::Residual;
using detail::Terms;

/// The observation→model pair cost of observed point k whose nearest model point is i of link
/// model m (posed): w·2ρ with its partner as Run finds it (detail::RayPartner), or 0 when Run
/// makes no pair of them (a fixed link, or the partner faces away from the camera).
double O2MCost(const LinkModels& models, const ArticulatedConfig& config, const Observation& obs, const PosedLinks& posed,
               size_t k, int m, int i, int stride) {
  const LinkModel& L = models.models()[m];
  const float w_o2m = static_cast<float>(config.observation_to_model_weight) * static_cast<float>(stride);
  if (!L.moving || !(w_o2m > 0)) return 0;
  const Eigen::Vector3f& p = obs.points()[k];
  if (!config.ray_partner_gradient_only) {
    i = detail::RayPartner(models, posed, static_cast<size_t>(m), i, p, obs.rays()[k],
                           static_cast<float>(config.ray_partner_max_shift_m));
  }
  if ((posed.T[m].R * L.normals[i]).dot(obs.viewpoints()[k] - p) < 0) return 0;
  double rho2 = 0, w = 0;
  Eigen::Vector3f n;
  Loss(config.loss, config.loss_scale_m, Residual(L, posed.T[m], i, p, n), rho2, w);
  return w_o2m * rho2;
}

/// `cost` plus the model→observation pair costs (every stride-th, weighted by it), added in
/// Run's order: of the link models `moved` flags (all when it is null) computed and appended to
/// `record` (when given), of the others taken from `kept`.
double M2OCost(const LinkModels& models, const ArticulatedConfig& config, const Observation& obs, const PosedLinks& posed,
               const std::vector<bool>* moved, const std::vector<std::vector<double>>* kept,
               std::vector<std::vector<double>>* record, double cost, int stride) {
  const auto& lm = models.models();
  const float margin = static_cast<float>(config.occlusion_margin_m);
  const float max_d = static_cast<float>(config.max_correspondence_m);
  const float w_m2o = static_cast<float>(config.model_to_observation_weight) * static_cast<float>(stride);
  double rho2 = 0, w = 0;
  Eigen::Vector3f partner, n;
  for (size_t m = 0; m < lm.size(); ++m) {
    if (!lm[m].moving) continue;
    if (moved && !(*moved)[m]) {
      for (double c : (*kept)[m]) cost += c;
      continue;
    }
    for (size_t s = 0; s < lm[m].sparse.size(); s += static_cast<size_t>(stride)) {
      const int i = lm[m].sparse[s];
      const Eigen::Vector3f mw = posed.T[m].R * lm[m].points[i] + posed.T[m].t;
      const Eigen::Vector3f nw = posed.T[m].R * lm[m].normals[i];
      if (obs.ProjectiveMatch(mw, nw, margin, max_d, partner) != Observation::Match::kMatched || !(w_m2o > 0)) continue;
      Loss(config.loss, config.loss_scale_m, Residual(lm[m], posed.T[m], i, partner, n), rho2, w);
      const double c = w_m2o * rho2;
      cost += c;
      if (record) (*record)[m].push_back(c);
    }
  }
  return cost;
}

}  // namespace

ProbeBase ArticulatedSolver::Probe(const Observation& obs, const SolveInput& in, int stride,
                                   const std::vector<bool>& joints) const {
  // Run's association and cost at q, term for term and in the same order (so the same number),
  // and per joint the part of the association the links it does not move fix.
  const Terms terms(in, config_, lower_, upper_);
  ProbeBase base;
  base.q = terms.Clamp(in.q_start);
  base.stride = std::max(1, stride);
  const size_t st = static_cast<size_t>(base.stride);
  const auto& lm = models_.models();
  const size_t nm = lm.size(), np = (obs.size() + st - 1) / st;  // np: the points visited, k = kk·stride
  const float max_d2 = static_cast<float>(config_.max_correspondence_m * config_.max_correspondence_m);
  PosedLinks posed;
  posed.Set(lm, ForwardKinematics(robot_, base.q));
  std::vector<int> nearest(np * nm);
  std::vector<float> d2(np * nm, 0.0f);
  double cost = 0;
  for (size_t kk = 0; kk < np; ++kk) {
    float best = max_d2;
    int bm = -1, bi = -1;
    for (size_t m = 0; m < nm; ++m) {
      const int i = nearest[kk * nm + m] = NearestOn(models_, posed, m, obs.points()[kk * st], d2[kk * nm + m]);
      if (i >= 0 && d2[kk * nm + m] <= best) { best = d2[kk * nm + m]; bm = static_cast<int>(m); bi = i; }
    }
    if (bm >= 0) cost += O2MCost(models_, config_, obs, posed, kk * st, bm, bi, base.stride);
  }
  base.m2o.assign(nm, {});
  cost = M2OCost(models_, config_, obs, posed, nullptr, nullptr, &base.m2o, cost, base.stride);
  const double inv_s2 = 1.0 / (config_.residual_sigma_m * config_.residual_sigma_m);
  base.cost = cost * inv_s2 + terms.Cost(base.q);

  const size_t dof = moves_.size();
  base.still_model.assign(dof, {});
  base.still_point.assign(dof, {});
  base.still_d2.assign(dof, {});
  base.still_cost.assign(dof, {});
  for (size_t j = 0; j < dof; ++j) {
    if (!joints.empty() && !(j < joints.size() && joints[j])) continue;
    base.still_model[j].assign(np, -1);
    base.still_point[j].assign(np, -1);
    base.still_d2[j].assign(np, max_d2);
    base.still_cost[j].assign(np, 0.0);
    for (size_t kk = 0; kk < np; ++kk) {
      float best = max_d2;
      int bm = -1, bi = -1;
      for (size_t m = 0; m < nm; ++m) {  // the association's order: ties go to the later model
        const int i = nearest[kk * nm + m];
        if (!moves_[j][m] && i >= 0 && d2[kk * nm + m] <= best) { best = d2[kk * nm + m]; bm = static_cast<int>(m); bi = i; }
      }
      if (bm < 0) continue;
      base.still_model[j][kk] = bm;
      base.still_point[j][kk] = bi;
      base.still_d2[j][kk] = best;
      base.still_cost[j][kk] = O2MCost(models_, config_, obs, posed, kk * st, bm, bi, base.stride);
    }
  }
  return base;
}

double ArticulatedSolver::CostAlong(const Observation& obs, const SolveInput& in, const ProbeBase& base, int joint,
                                    double value) const {
  const Terms terms(in, config_, lower_, upper_);
  Eigen::VectorXd q = base.q;
  q[joint] = value;
  q = terms.Clamp(q);
  const auto& lm = models_.models();
  PosedLinks posed;
  posed.Set(lm, ForwardKinematics(robot_, q));
  const size_t j = static_cast<size_t>(joint);
  if (base.still_model.size() <= j || base.still_model[j].empty() != (obs.size() == 0)) {
    throw std::invalid_argument("ArticulatedSolver::CostAlong: the probe base was not made for joint " + std::to_string(joint + 1));
  }
  const std::vector<bool>& moved = moves_[j];
  const size_t st = static_cast<size_t>(base.stride);
  double cost = 0;
  for (size_t kk = 0, k = 0; k < obs.size(); ++kk, k += st) {
    // The nearest of the still models (their pose, so their partner and pair cost, as at base.q),
    // against the moved ones; as in the association, a tie goes to the later model.
    float best = base.still_d2[j][kk];
    int bm = base.still_model[j][kk], bi = base.still_point[j][kk];
    bool again = false;
    for (size_t m = 0; m < lm.size(); ++m) {
      if (!moved[m]) continue;
      float d2 = 0;
      const int i = NearestOn(models_, posed, m, obs.points()[k], d2);
      if (i < 0) continue;
      if (d2 < best || (d2 == best && (bm < 0 || static_cast<int>(m) > bm))) {
        best = d2;
        bm = static_cast<int>(m);
        bi = i;
        again = true;
      }
    }
    if (bm < 0) continue;
    cost += again ? O2MCost(models_, config_, obs, posed, k, bm, bi, base.stride) : base.still_cost[j][kk];
  }
  cost = M2OCost(models_, config_, obs, posed, &moved, &base.m2o, nullptr, cost, base.stride);
  const double inv_s2 = 1.0 / (config_.residual_sigma_m * config_.residual_sigma_m);
  return cost * inv_s2 + terms.Cost(q);
}

}  // namespace armsight::tracker
