// ArticulatedSolver::Probe and CostAlong (articulated_solver.hpp): the cost with one joint moved,
// reusing the association of the link models that joint does not move; the same number as Cost.
#include "tracker/articulated_solver.hpp"

#include "robots/kinematics.hpp"
#include "tracker/articulated_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace armsight::tracker {

namespace {

constexpr double kNoPair =
    std::numeric_limits<double>::quiet_NaN();  // a visited point without a pair

using detail::Loss;
using detail::NearestOn;
using detail::PosedLinks;
using detail::Residual;
using detail::Terms;

/// The observation→model pair cost of observed point k whose nearest model point is i of link
/// model m (posed): w·2ρ with its partner as Run finds it (detail::RayPartner), or 0 when Run
/// makes no pair of them (a fixed link, or the partner faces away from the camera).
double O2MCost(const LinkModels& models, const ArticulatedConfig& config, const Observation& obs,
               const PosedLinks& posed, size_t k, int m, int i, int stride) {
  const LinkModel& L = models.models()[m];
  const float w_o2m =
      static_cast<float>(config.observation_to_model_weight) * static_cast<float>(stride);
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
  return w_o2m * detail::AccuracyWeight(L, i, config.residual_sigma_m) * rho2;
}

/// `cost` plus the model→observation pair costs (every stride-th, weighted by it), added in
/// Run's order: of the link models `moved` flags (all when it is null) computed and appended to
/// `record` (when given), of the others taken from `kept`. The pairs are found in chunks on
/// `pool` (when given) and added here, in order.
double M2OCost(const LinkModels& models, const ArticulatedConfig& config, const Observation& obs,
               const PosedLinks& posed, const std::vector<bool>* moved,
               const std::vector<std::vector<double>>* kept,
               std::vector<std::vector<double>>* record, double cost, int stride,
               WorkerPool* pool) {
  const auto& lm = models.models();
  const size_t nm = lm.size(), st = static_cast<size_t>(stride);
  const float margin = static_cast<float>(config.occlusion_margin_m);
  const float max_d = static_cast<float>(config.max_correspondence_m);
  const float w_m2o =
      static_cast<float>(config.model_to_observation_weight) * static_cast<float>(stride);
  // With model_to_observation_own_link a link's pairs depend on where the other links are
  // (detail::NearerAnotherLink): every moving link's are computed again.
  const bool own_link = config.model_to_observation_own_link;
  auto computed = [&](size_t m) { return lm[m].moving && (!moved || own_link || (*moved)[m]); };
  // The visited sparse points of the computed models as one index range: model m's are
  // [begin[m], begin[m + 1]).
  std::vector<size_t> begin(nm + 1, 0);
  for (size_t m = 0; m < nm; ++m)
    begin[m + 1] = begin[m] + (computed(m) ? (lm[m].sparse.size() + st - 1) / st : 0);
  std::vector<double> pair_cost(begin[nm]);
  std::vector<char> paired(begin[nm], 0);
  ForChunks(pool, begin[nm], [&](size_t v0, size_t v1, int) {
    size_t m =
        static_cast<size_t>(std::upper_bound(begin.begin(), begin.end(), v0) - begin.begin()) - 1;
    double rho2 = 0, w = 0;
    Eigen::Vector3f partner, n;
    for (size_t v = v0; v < v1; ++v) {
      while (v >= begin[m + 1]) ++m;
      const int i = lm[m].sparse[(v - begin[m]) * st];
      const Eigen::Vector3f mw = posed.T[m].R * lm[m].points[i] + posed.T[m].t;
      const Eigen::Vector3f nw = posed.T[m].R * lm[m].normals[i];
      if (obs.ProjectiveMatch(mw, nw, margin, max_d, partner) != Observation::Match::kMatched ||
          !(w_m2o > 0))
        continue;
      if (own_link && (partner - mw).dot(nw) > 0 &&
          detail::NearerAnotherLink(models, posed, m, partner))
        continue;  // as Run's association (SolveRun::AssociateRange)
      Loss(config.loss, config.loss_scale_m, Residual(lm[m], posed.T[m], i, partner, n), rho2, w);
      pair_cost[v] = w_m2o * detail::AccuracyWeight(lm[m], i, config.residual_sigma_m) * rho2;
      paired[v] = 1;
    }
  });
  for (size_t m = 0; m < nm; ++m) {
    if (!lm[m].moving) continue;
    if (!computed(m)) {
      for (double c : (*kept)[m]) cost += c;
      continue;
    }
    for (size_t v = begin[m]; v < begin[m + 1]; ++v) {
      if (!paired[v]) continue;
      cost += pair_cost[v];
      if (record) (*record)[m].push_back(pair_cost[v]);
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
  const size_t nm = lm.size(),
               np = (obs.size() + st - 1) / st;  // np: the points visited, k = kk·stride
  const float max_d2 =
      static_cast<float>(config_.max_correspondence_m * config_.max_correspondence_m);
  PosedLinks posed;
  posed.Set(lm, ForwardKinematics(robot_, base.q));
  std::vector<int> nearest(np * nm);
  std::vector<float> d2(np * nm, 0.0f);
  std::vector<double> point_cost(np);  // per visited point, its pair's cost (NaN: no pair)
  ForChunks(pool_, np, [&](size_t kk0, size_t kk1, int) {
    for (size_t kk = kk0; kk < kk1; ++kk) {
      float best = max_d2;
      int bm = -1, bi = -1;
      for (size_t m = 0; m < nm; ++m) {
        const int i = nearest[kk * nm + m] =
            NearestOn(models_, posed, m, obs.points()[kk * st], d2[kk * nm + m]);
        if (i >= 0 && d2[kk * nm + m] <= best) {
          best = d2[kk * nm + m];
          bm = static_cast<int>(m);
          bi = i;
        }
      }
      point_cost[kk] =
          bm >= 0 ? O2MCost(models_, config_, obs, posed, kk * st, bm, bi, base.stride) : kNoPair;
    }
  });
  double cost = 0;
  for (double c : point_cost) {
    if (!std::isnan(c)) cost += c;
  }
  base.m2o.assign(nm, {});
  cost =
      M2OCost(models_, config_, obs, posed, nullptr, nullptr, &base.m2o, cost, base.stride, pool_);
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
    ForChunks(pool_, np, [&](size_t kk0, size_t kk1, int) {
      for (size_t kk = kk0; kk < kk1; ++kk) {
        float best = max_d2;
        int bm = -1, bi = -1;
        for (size_t m = 0; m < nm; ++m) {  // the association's order: ties go to the later model
          const int i = nearest[kk * nm + m];
          if (!moves_[j][m] && i >= 0 && d2[kk * nm + m] <= best) {
            best = d2[kk * nm + m];
            bm = static_cast<int>(m);
            bi = i;
          }
        }
        if (bm < 0) continue;
        base.still_model[j][kk] = bm;
        base.still_point[j][kk] = bi;
        base.still_d2[j][kk] = best;
        base.still_cost[j][kk] =
            O2MCost(models_, config_, obs, posed, kk * st, bm, bi, base.stride);
      }
    });
  }
  return base;
}

double ArticulatedSolver::CostAlong(const Observation& obs, const SolveInput& in,
                                    const ProbeBase& base, int joint, double value) const {
  const Terms terms(in, config_, lower_, upper_);
  Eigen::VectorXd q = base.q;
  q[joint] = value;
  q = terms.Clamp(q);
  const auto& lm = models_.models();
  PosedLinks posed;
  posed.Set(lm, ForwardKinematics(robot_, q));
  const size_t j = static_cast<size_t>(joint);
  if (base.still_model.size() <= j || base.still_model[j].empty() != (obs.size() == 0)) {
    throw std::invalid_argument(
        "ArticulatedSolver::CostAlong: the probe base was not made for joint " +
        std::to_string(joint + 1));
  }
  const std::vector<bool>& moved = moves_[j];
  const size_t st = static_cast<size_t>(base.stride);
  const size_t np = (obs.size() + st - 1) / st;
  std::vector<double> point_cost(np);  // per visited point, its pair's cost (NaN: no pair)
  ForChunks(pool_, np, [&](size_t kk0, size_t kk1, int) {
    for (size_t kk = kk0; kk < kk1; ++kk) {
      const size_t k = kk * st;
      // The nearest of the still models (their pose, so their partner and pair cost, as at
      // base.q), against the moved ones; as in the association, a tie goes to the later model.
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
      point_cost[kk] = bm < 0  ? kNoPair
                       : again ? O2MCost(models_, config_, obs, posed, k, bm, bi, base.stride)
                               : base.still_cost[j][kk];
    }
  });
  double cost = 0;
  for (double c : point_cost) {
    if (!std::isnan(c)) cost += c;
  }
  cost =
      M2OCost(models_, config_, obs, posed, &moved, &base.m2o, nullptr, cost, base.stride, pool_);
  const double inv_s2 = 1.0 / (config_.residual_sigma_m * config_.residual_sigma_m);
  return cost * inv_s2 + terms.Cost(q);
}

}  // namespace armsight::tracker
