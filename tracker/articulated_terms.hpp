#pragma once
/// @file Pieces the articulated solver's fit (articulated_solver.cpp) and its probes
/// (articulated_probe.cpp) share, so that both compute each term the same way (the probes'
/// costs are the fit's, bit for bit): the robust loss, the prior and box of an input, the link
/// models posed at q, the nearest model point, the point-to-plane residual. Internal.

#include "tracker/articulated_config.hpp"
#include "tracker/articulated_solver.hpp"
#include "tracker/link_models.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace armsight::tracker::detail {

struct PoseF {
  Eigen::Matrix3f R;
  Eigen::Vector3f t;
};

/// A pair's weight for its model point's accuracy a (LinkModel::accuracy, per point: what
/// refinement measured): σ² / (σ² + a²), the residual's variance grown by the model's, so that
/// a surface never checked against the data (a = model_accuracy_m) pulls little beside the
/// checked and learned ones. 1 without per-point accuracies (a uniform accuracy alone changes
/// only the std, SolveResult::q_std_model).
inline double AccuracyWeight(const LinkModel& L, int i, double sigma) {
  if (L.accuracy.empty()) return 1;
  const double a = L.accuracy[static_cast<size_t>(i)];
  return sigma * sigma / (sigma * sigma + a * a);
}

/// 2ρ(r) (so that it is r² near 0) and the IRLS weight ρ'(r)/r.
inline void Loss(RobustLoss loss, double s, double r, double& rho2, double& w) {
  const double a = std::abs(r);
  if (loss == RobustLoss::kHuber) {
    if (a <= s) {
      rho2 = r * r;
      w = 1;
    } else {
      rho2 = 2 * s * a - s * s;
      w = s / a;
    }
  } else {
    if (a < s) {
      const double u = 1 - (r / s) * (r / s);
      rho2 = s * s / 3 * (1 - u * u * u);
      w = u * u;
    } else {
      rho2 = s * s / 3;
      w = 0;
    }
  }
}

/// The prior and prediction terms of one input, Σ_j P_j (q_j - q̂_j)² + R Σ_j (q_j - q̃_j)²
/// (P diagonal), and the box the fit stays in.
struct Terms {
  Eigen::VectorXd P, q_prior, lo, hi;
  double R = 0;
  const Eigen::VectorXd& q_prediction;
  Terms(const SolveInput& in, const ArticulatedConfig& config, const Eigen::VectorXd& lower,
        const Eigen::VectorXd& upper)
      : P(Eigen::VectorXd::Zero(lower.size())), q_prior(Eigen::VectorXd::Zero(lower.size())),
        lo(lower), hi(upper), R(config.prediction_weight), q_prediction(in.q_prediction) {
    const Eigen::Index dof = lower.size();
    if (in.prior && in.prior->q.size() == dof && in.prior->std.size() == dof) {
      for (Eigen::Index j = 0; j < dof; ++j) {
        const double sd = in.prior->std[j];
        if (std::isfinite(sd) && sd > 0 && std::isfinite(in.prior->q[j])) {
          P[j] = config.prior_weight_scale / (sd * sd);
          q_prior[j] = in.prior->q[j];
        }
      }
    }
    if (in.lower.size() == dof && in.upper.size() == dof) {
      lo = lo.cwiseMax(in.lower);
      hi = hi.cwiseMin(in.upper).cwiseMax(lo);
    }
  }
  double Cost(const Eigen::VectorXd& q) const {
    return (P.array() * (q - q_prior).array().square()).sum() +
           R * (q - q_prediction).squaredNorm();
  }
  Eigen::VectorXd Clamp(Eigen::VectorXd q) const {
    for (Eigen::Index j = 0; j < q.size(); ++j) q[j] = std::clamp(q[j], lo[j], hi[j]);
    return q;
  }
};

/// The link models posed at some q: each one's pose (float, as the residuals use it) and the
/// bounding sphere of its grown box, for culling.
struct PosedLinks {
  std::vector<PoseF> T;
  std::vector<Eigen::Vector3f> centre;
  std::vector<float> r2;
  void Set(const std::vector<LinkModel>& lm, const LinkPoses& poses) {
    T.resize(lm.size());
    centre.resize(lm.size());
    r2.resize(lm.size());
    for (size_t m = 0; m < lm.size(); ++m) {
      T[m].R = poses[lm[m].link].linear().cast<float>();
      T[m].t = poses[lm[m].link].translation().cast<float>();
      centre[m] = T[m].R * lm[m].bounds.center() + T[m].t;
      r2[m] = 0.25f * lm[m].bounds.sizes().squaredNorm();
    }
  }
};

/// The model point of link model m nearest the world point p (its squared distance in d2), or
/// -1: p is outside the link's sphere or reach.
inline int NearestOn(const LinkModels& models, const PosedLinks& P, size_t m,
                     const Eigen::Vector3f& p, float& d2) {
  if ((p - P.centre[m]).squaredNorm() > P.r2[m]) return -1;  // cheap cull
  const Eigen::Vector3f pl = P.T[m].R.transpose() * (p - P.T[m].t);
  const int i = models.Nearest(static_cast<int>(m), pl);
  if (i >= 0) d2 = (pl - models.models()[m].points[i]).squaredNorm();
  return i;
}

/// Whether the world point q lies nearer another link model than model m: the observed point at
/// a model point of m's pixel then belongs to that link, which hides the model point (a wrist
/// housing inside its fork, a few mm behind the fork's surface: within the occlusion margin, so
/// the depth alone cannot tell), and pairing the two would pull m onto the other link.
inline bool NearerAnotherLink(const LinkModels& models, const PosedLinks& P, size_t m,
                              const Eigen::Vector3f& q) {
  float own = std::numeric_limits<float>::infinity();
  NearestOn(models, P, m, q, own);
  for (size_t k = 0; k < models.models().size(); ++k) {
    float d2 = std::numeric_limits<float>::infinity();
    if (k != m && NearestOn(models, P, k, q, d2) >= 0 && d2 < own) return true;
  }
  return false;
}

/// The point where the plane of posed model point i (of link model L, posed T) crosses the ray
/// through p along the unit direction d (from the camera centre: Observation::rays), if it is
/// within `max_shift` of p along the ray; else (or where the plane is seen almost edge-on) the
/// model point itself.
inline Eigen::Vector3f OnRay(const LinkModel& L, const PoseF& T, int i, const Eigen::Vector3f& p,
                             const Eigen::Vector3f& d, float max_shift) {
  const Eigen::Vector3f n = T.R * L.normals[i];
  const Eigen::Vector3f mw = T.R * L.points[i] + T.t;
  const float cos_nd = n.dot(d);
  if (std::abs(cos_nd) < 0.2f) return mw;
  const float shift = n.dot(p - mw) / cos_nd;  // p - shift·d lies on the plane
  if (!(std::abs(shift) <= max_shift)) return mw;
  return p - shift * d;
}

/// The observation→model partner of p (seen along the unit ray d) on link model m, given i, p's
/// nearest model point: the model point nearest the point where i's plane crosses p's ray, when
/// that is within `max_shift` of p. Depth noise moves p along its ray, and p's nearest model point
/// moves with it; this partner does not (to first order), so the noise does not bias which surface
/// normal p is paired with (docs/performance.md, "Joint 4's bias"). Shifts larger than the noise
/// are the pose's error, where the nearest point pulls better: they keep i.
inline int RayPartner(const LinkModels& models, const PosedLinks& P, size_t m, int i,
                      const Eigen::Vector3f& p, const Eigen::Vector3f& d, float max_shift) {
  if (!(max_shift > 0)) return i;
  const PoseF& T = P.T[m];
  const Eigen::Vector3f x = OnRay(models.models()[m], T, i, p, d, max_shift);
  const int j = models.Nearest(static_cast<int>(m), T.R.transpose() * (x - T.t));
  return j >= 0 ? j : i;
}

/// The point-to-plane residual of model point `i` of link model L, posed T, with world point p.
inline float Residual(const LinkModel& L, const PoseF& T, int i, const Eigen::Vector3f& p,
                      Eigen::Vector3f& n) {
  n = T.R * L.normals[i];
  const Eigen::Vector3f mw = T.R * L.points[i] + T.t;
  return n.dot(p - mw);
}

}  // namespace armsight::tracker::detail
