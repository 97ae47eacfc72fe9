#include "tracker/articulated_solver.hpp"

#include "robots/kinematics.hpp"
#include "tracker/articulated_terms.hpp"
#include "tracker/point_to_plane.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace armsight::tracker {

namespace {

using detail::Loss;
using detail::NearestOn;
using detail::PosedLinks;
using detail::PoseF;
using detail::Residual;
using detail::Terms;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// A residual's pairing: model point `point` of link model `model` with the world point `p`.
struct Pair {
  int model;
  int point;
  Eigen::Vector3f p;
  float weight;  // direction weight
  int observed;   // observation→model: the index of the observed point p; model→observation: -1
  int grad_point;  // the model point whose normal and plane the residual's gradient takes: `point`,
                   // or with ray_partner_gradient_only its ray partner
};

/// Normal equations of the data term: per link model A = Σ w g gᵀ, b = Σ w r g over its pairs.
struct LinkSums {
  std::vector<Mat6> A;
  std::vector<Vec6> b;
  double cost = 0;   // Σ w 2ρ
  double wr2 = 0;    // Σ w_irls w r², for the residual variance
  double r2 = 0;     // Σ r²
  double wsum = 0;
};

}  // namespace

ArticulatedSolver::ArticulatedSolver(const RobotModel& robot, const LinkModels& models,
                                     const ArticulatedConfig& config, WorkerPool* pool)
    : robot_(robot), models_(models), config_(config), lower_(robot.LowerLimits()), upper_(robot.UpperLimits()),
      pool_(pool) {
  // Which link models each joint moves: their pose changes when that joint alone does.
  const auto& lm = models_.models();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(robot_.dof());
  for (int j = 0; j < robot_.dof(); ++j) {
    if (std::isfinite(lower_[j]) && std::isfinite(upper_[j])) q0[j] = 0.5 * (lower_[j] + upper_[j]);
  }
  const LinkPoses at0 = ForwardKinematics(robot_, q0);
  moves_.assign(static_cast<size_t>(robot_.dof()), std::vector<bool>(lm.size(), false));
  for (int j = 0; j < robot_.dof(); ++j) {
    Eigen::VectorXd q1 = q0;
    q1[j] += 0.1;
    const LinkPoses at1 = ForwardKinematics(robot_, q1);
    for (size_t m = 0; m < lm.size(); ++m) {
      moves_[j][m] = !at0[lm[m].link].isApprox(at1[lm[m].link], 1e-12);
    }
  }
}

int PointStride(size_t points, int target) {
  if (target <= 0) return 1;
  return std::max<int>(1, static_cast<int>(points / static_cast<size_t>(target)));
}

SolveResult ArticulatedSolver::Solve(const Observation& obs, const SolveInput& in) const { return Run(obs, in, false, 1); }

double ArticulatedSolver::Cost(const Observation& obs, const SolveInput& in, int stride) const {
  return Run(obs, in, true, std::max(1, stride)).cost;
}

SolveResult ArticulatedSolver::Run(const Observation& obs, const SolveInput& in, bool cost_only, int stride) const {
  const int dof = robot_.dof();
  const auto& lm = models_.models();
  const size_t nm = lm.size();
  const float max_d = static_cast<float>(config_.max_correspondence_m);
  const float max_shift = static_cast<float>(config_.ray_partner_max_shift_m);
  const bool gradient_only = config_.ray_partner_gradient_only;
  const double inv_s2 = 1.0 / (config_.residual_sigma_m * config_.residual_sigma_m);

  const Terms terms(in, config_, lower_, upper_);
  const Eigen::VectorXd& P = terms.P;
  const Eigen::VectorXd& q_prior = terms.q_prior;
  const double R = terms.R;

  std::vector<Pair> pairs;
  pairs.reserve(obs.size() + 4096);
  int o2m_inliers = 0;
  int m2o_matched = 0, m2o_missed = 0;  // visible model points with / without data where they are
  PosedLinks posed;
  const std::vector<PoseF>& T = posed.T;
  auto set_poses = [&](const LinkPoses& poses) { posed.Set(lm, poses); };
  // Observation→model: each observed point to the nearest posed model point (any link), moved
  // along its camera ray if so configured (detail::RayPartner); model→observation: each visible
  // model point of a moving link to the observed point on its pixel.
  // Every stride-th point, weighted by the stride, so that the data term keeps its weight
  // against the prior and the prediction.
  // The work of one association, as one index range: u < n_o2m is observed point u·stride,
  // u = n_o2m + v the v-th visited sparse point of the moving models (model order, every
  // stride-th; m2o_begin[m] is model m's first v). Chunks of it run on the pool's threads, each
  // into its own part; the parts, joined in order, are the one-thread association exactly.
  const size_t st = static_cast<size_t>(stride);
  const size_t n_o2m = (obs.size() + st - 1) / st;
  std::vector<size_t> m2o_begin(nm + 1, 0);
  for (size_t m = 0; m < nm; ++m) {
    m2o_begin[m + 1] = m2o_begin[m] + (lm[m].moving ? (lm[m].sparse.size() + st - 1) / st : 0);
  }
  const size_t n_work = n_o2m + m2o_begin[nm];
  struct Part {
    std::vector<Pair> pairs;
    int o2m_inliers = 0, m2o_matched = 0, m2o_missed = 0;
  };
  const float w_o2m = static_cast<float>(config_.observation_to_model_weight) * static_cast<float>(stride);
  const float w_m2o = static_cast<float>(config_.model_to_observation_weight) * static_cast<float>(stride);
  const float margin = static_cast<float>(config_.occlusion_margin_m);
  auto associate_range = [&](size_t u0, size_t u1, std::vector<Pair>& out, Part& total) {
    Part counts;  // here, not in `total`: the parts of other threads' chunks share its cache line
    for (size_t u = u0; u < std::min(u1, n_o2m); ++u) {
      const size_t k = u * st;
      const Eigen::Vector3f& p = obs.points()[k];
      float best = max_d * max_d;
      int bm = -1, bi = -1;
      for (size_t m = 0; m < nm; ++m) {
        float d2 = 0;
        const int i = NearestOn(models_, posed, m, p, d2);
        if (i >= 0 && d2 <= best) { best = d2; bm = static_cast<int>(m); bi = i; }
      }
      if (bm < 0) continue;
      ++counts.o2m_inliers;
      if (!lm[bm].moving || !(w_o2m > 0)) continue;
      // The ray partner: the pair's model point, or with gradient_only its gradient's (a cost
      // alone needs no gradient).
      const int ri = gradient_only && cost_only
                         ? bi
                         : detail::RayPartner(models_, posed, static_cast<size_t>(bm), bi, p, obs.rays()[k], max_shift);
      // A camera sees only surface facing it: a partner facing away (the far side of a thin
      // part, reached through the noise) would bias the fit.
      auto faces = [&](int i) { return (T[bm].R * lm[bm].normals[i]).dot(obs.viewpoints()[k] - p) >= 0; };
      int gi = ri;
      if (gradient_only) {
        if (!faces(ri)) gi = bi;
      } else {
        bi = gi = ri;
      }
      if (!faces(bi)) continue;
      out.push_back({bm, bi, p, w_o2m, static_cast<int>(k), gi});
    }
    auto done = [&] {
      total.o2m_inliers = counts.o2m_inliers;
      total.m2o_matched = counts.m2o_matched;
      total.m2o_missed = counts.m2o_missed;
    };
    if (u1 <= n_o2m) return done();
    const size_t v0 = std::max(u0, n_o2m) - n_o2m, v1 = u1 - n_o2m;
    size_t m = static_cast<size_t>(std::upper_bound(m2o_begin.begin(), m2o_begin.end(), v0) - m2o_begin.begin()) - 1;
    Eigen::Vector3f partner;
    for (size_t v = v0; v < v1; ++v) {
      while (v >= m2o_begin[m + 1]) ++m;
      const int i = lm[m].sparse[(v - m2o_begin[m]) * st];
      const Eigen::Vector3f mw = T[m].R * lm[m].points[i] + T[m].t;
      const Eigen::Vector3f nw = T[m].R * lm[m].normals[i];
      const Observation::Match match = obs.ProjectiveMatch(mw, nw, margin, max_d, partner);
      if (match == Observation::Match::kMatched) {
        if (w_m2o > 0) out.push_back({static_cast<int>(m), i, partner, w_m2o, -1, i});
        ++counts.m2o_matched;
      } else if (match == Observation::Match::kMissed) {
        ++counts.m2o_missed;
      }
    }
    done();
  };
  std::vector<Part> parts;
  auto associate = [&]() {
    pairs.clear();
    Part total;
    if (ChunkCount(pool_, n_work) == 1) {
      associate_range(0, n_work, pairs, total);
    } else {
      parts.resize(static_cast<size_t>(ChunkCount(pool_, n_work)));
      ForChunks(pool_, n_work, [&](size_t u0, size_t u1, int c) {
        // Filled as a local: the parts' vector headers share cache lines (false sharing).
        Part& part = parts[static_cast<size_t>(c)];
        std::vector<Pair> local = std::move(part.pairs);
        local.clear();
        associate_range(u0, u1, local, part);
        part.pairs = std::move(local);
      });
      for (const Part& part : parts) {
        pairs.insert(pairs.end(), part.pairs.begin(), part.pairs.end());
        total.o2m_inliers += part.o2m_inliers;
        total.m2o_matched += part.m2o_matched;
        total.m2o_missed += part.m2o_missed;
      }
    }
    o2m_inliers = total.o2m_inliers;
    m2o_matched = total.m2o_matched;
    m2o_missed = total.m2o_missed;
  };
  // Where a pair's residual gradient takes its lever arm. The exact gradient of n·(p - m) in the
  // link twist is [-n ; n × (p - o)]: with p noisy along its ray (p = p₀ + e·d), its rotational
  // part has a term e·(n × d) that correlates with the residual's e·(n·d), and the average
  // gradient at the true pose gains σ²(n·d)(n × d): a bias that grows as σ² (joint 4 at home:
  // 0.4° with the R200's noise). A lever point that noise does not move removes the term: the
  // model point (an observation→model pair's nearest model point still follows p's noise across
  // the surface, so there the term only shrinks), or with the ray partner the point where the
  // partner's plane crosses p's ray. The residual and the cost are unchanged; only the step's
  // direction is.
  auto lever = [&](const Pair& pr) -> Eigen::Vector3f {
    const PoseF& Tm = T[pr.model];
    if (pr.observed < 0 || !(max_shift > 0)) return Tm.R * lm[pr.model].points[pr.point] + Tm.t;
    return detail::OnRay(lm[pr.model], Tm, pr.grad_point, pr.p, obs.rays()[pr.observed], max_shift);
  };
  // One pair's term: its residual r, w·2ρ, and with `g` its IRLS weight w·ρ'(r)/r (ww) and
  // residual gradient.
  auto term = [&](const Pair& pr, double& r, double& cost, double& ww, Vec6* g) {
    const PoseF& Tm = T[pr.model];
    Eigen::Vector3f n;
    r = Residual(lm[pr.model], Tm, pr.point, pr.p, n);
    double rho2, w;
    Loss(config_.loss, config_.loss_scale_m, r, rho2, w);
    cost = pr.weight * rho2;
    if (!g) return;
    if (pr.grad_point != pr.point) n = Tm.R * lm[pr.model].normals[pr.grad_point];
    *g = ResidualTwistGradient<float>(n, lever(pr), Tm.t).cast<double>();
    ww = pr.weight * w;
  };
  // On several threads, the pairs' terms first, in chunks (TermOf), then summed in pair order.
  struct TermOf {
    Vec6 g;
    double r, cost, ww;
  };
  std::vector<TermOf> terms_of;
  std::vector<std::vector<size_t>> pairs_of;  // per link model, its pairs' indices, in order
  // Robust data cost (and, when `sums` is given, its per-link normal equations) for the pairs.
  auto evaluate = [&](LinkSums* sums) {
    double cost = 0;
    if (sums) {
      sums->A.assign(nm, Mat6::Zero());
      sums->b.assign(nm, Vec6::Zero());
      sums->wr2 = sums->r2 = sums->wsum = 0;
    }
    auto add = [&](const Pair& pr, double r, double c, double ww, const Vec6& g) {
      cost += c;
      if (!sums) return;
      sums->A[pr.model].noalias() += ww * g * g.transpose();
      sums->b[pr.model].noalias() += ww * r * g;
      sums->wr2 += ww * r * r;
      sums->r2 += r * r;
      sums->wsum += ww;
    };
    if (ChunkCount(pool_, pairs.size()) == 1) {
      Vec6 g = Vec6::Zero();
      double r = 0, c = 0, ww = 0;
      for (const Pair& pr : pairs) {
        term(pr, r, c, ww, sums ? &g : nullptr);
        add(pr, r, c, ww, g);
      }
    } else {
      terms_of.resize(pairs.size());
      ForChunks(pool_, pairs.size(), [&](size_t i0, size_t i1, int) {
        for (size_t i = i0; i < i1; ++i) {
          TermOf& t = terms_of[i];
          term(pairs[i], t.r, t.cost, t.ww, sums ? &t.g : nullptr);
        }
      });
      if (!sums) {
        for (const TermOf& t : terms_of) cost += t.cost;
      } else {
        pairs_of.resize(nm);
        for (auto& v : pairs_of) v.clear();
        for (size_t i = 0; i < pairs.size(); ++i) pairs_of[static_cast<size_t>(pairs[i].model)].push_back(i);
        // Each link's normal equations over its own pairs, in pair order, side by side; the
        // scalar sums over all pairs, in order, as one more task.
        pool_->Run(static_cast<int>(nm) + 1, [&](int task) {
          const size_t m = static_cast<size_t>(task);
          if (m == nm) {
            for (const TermOf& t : terms_of) {
              cost += t.cost;
              sums->wr2 += t.ww * t.r * t.r;
              sums->r2 += t.r * t.r;
              sums->wsum += t.ww;
            }
            return;
          }
          // Summed here and stored once: the links' sums share cache lines at their ends.
          Mat6 A = Mat6::Zero();
          Vec6 b = Vec6::Zero();
          for (const size_t i : pairs_of[m]) {
            const TermOf& t = terms_of[i];
            A.noalias() += t.ww * t.g * t.g.transpose();
            b.noalias() += t.ww * t.r * t.g;
          }
          sums->A[m] = A;
          sums->b[m] = b;
        });
      }
    }
    if (sums) sums->cost = cost;
    return cost * inv_s2;
  };

  SolveResult out;
  Eigen::VectorXd q = terms.Clamp(in.q_start);
  if (cost_only) {  // F at q_start: the same association and sums as a solve's first, no statistics
    set_poses(ForwardKinematics(robot_, q));
    associate();
    out.q = q;
    out.cost = evaluate(nullptr) + terms.Cost(q);
    return out;
  }
  double lambda = config_.initial_damping;
  Eigen::MatrixXd H_data(dof, dof);
  LinkSums sums;
  for (int it = 0; it < std::max(1, in.max_iterations); ++it) {
    const LinkPoses poses = ForwardKinematics(robot_, q);
    set_poses(poses);
    associate();
    const double F = evaluate(&sums) + terms.Cost(q);
    // Joint-space normal equations: H = Σ_links J_lᵀ A_l J_l (J_l: FrameJacobian), g = Σ J_lᵀ b_l.
    H_data.setZero();
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(dof);
    for (size_t m = 0; m < nm; ++m) {
      if (!lm[m].moving) continue;
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J = FrameJacobian(robot_, poses, lm[m].link);
      H_data.noalias() += J.transpose() * sums.A[m] * J;
      grad.noalias() += J.transpose() * sums.b[m];
    }
    if (in.max_iterations == 0) {  // evaluation only: the statistics at q_start
      out.cost = F;
      break;
    }
    // Gauss–Newton with IRLS weights: r(q+δ) ≈ r + gᵀJ δ, so
    //   (H/σ² + P + R) δ = -(Jᵀb/σ² + P (q - q̂) + R (q - q̃)),   plus the LM damping below.
    Eigen::MatrixXd H = H_data * inv_s2;
    H.diagonal() += P + Eigen::VectorXd::Constant(dof, R);
    Eigen::VectorXd rhs = -grad * inv_s2 - (P.array() * (q - q_prior).array()).matrix() - R * (q - in.q_prediction);
    // Joints the data (and prior) cannot fix on their own stay where they are.
    const double min_info = 1.0 / (config_.unobservable_std_rad * config_.unobservable_std_rad);
    out.held = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(dof, false);
    for (int j = 0; j < dof; ++j) {
      if (H_data(j, j) * inv_s2 + P[j] >= min_info) continue;
      out.held[j] = true;
      H.row(j).setZero();
      H.col(j).setZero();
      H(j, j) = 1;
      rhs[j] = 0;
    }
    out.iterations = it + 1;
    // Each joint's std as the normal equations give it: the scale of a step worth taking.
    const double tol_std = config_.step_tolerance_std;
    Eigen::VectorXd tolerance = Eigen::VectorXd::Constant(dof, config_.step_tolerance_rad);
    if (tol_std > 0) {
      const Eigen::VectorXd sd = H.inverse().diagonal().cwiseMax(0).cwiseSqrt();
      for (int j = 0; j < dof; ++j) {
        if (std::isfinite(sd[j])) tolerance[j] = std::max(tolerance[j], tol_std * sd[j]);
      }
    }
    bool accepted = false;
    Eigen::VectorXd step = Eigen::VectorXd::Zero(dof);
    for (int tr = 0; tr <= config_.max_step_retries; ++tr) {
      Eigen::MatrixXd A = H;
      A.diagonal() += lambda * (H.diagonal().array() + 1.0).matrix();
      Eigen::VectorXd delta = A.ldlt().solve(rhs);
      const double largest = delta.cwiseAbs().maxCoeff();
      if (largest > config_.max_step_rad) delta *= config_.max_step_rad / largest;  // trust region
      const Eigen::VectorXd q_new = terms.Clamp(q + delta);
      set_poses(ForwardKinematics(robot_, q_new));
      const double F_new = evaluate(nullptr) + terms.Cost(q_new);
      if (std::isfinite(F_new) && F_new <= F) {
        step = q_new - q;
        q = q_new;
        lambda = std::max(lambda / config_.damping_factor, 1e-9);
        accepted = true;
        if (F - F_new <= config_.cost_tolerance * F) out.converged = true;
        break;
      }
      lambda *= config_.damping_factor;
    }
    out.cost = F;
    if (!accepted || (step.cwiseAbs().array() < tolerance.array()).all()) out.converged = true;
    if (out.converged) break;
  }

  // Statistics from the last association (at most one small step away from q).
  out.q = q;
  out.inliers = static_cast<int>(pairs.size());
  out.inlier_fraction = n_o2m ? static_cast<double>(o2m_inliers) / n_o2m : 0;  // of the observed points visited
  out.model_match_fraction = m2o_matched + m2o_missed > 0 ? static_cast<double>(m2o_matched) / (m2o_matched + m2o_missed) : 0;
  out.residual_m = pairs.empty() ? 0 : std::sqrt(sums.r2 / pairs.size());
  // Covariance (H_data / σ̂² + P)⁻¹ with σ̂² = Σ w r² / (Σ w - dof) (weighted residual variance);
  // a direction the data does not constrain has a ~0 eigenvalue and so a huge std.
  const double var = sums.wsum > dof ? sums.wr2 / (sums.wsum - dof) : std::numeric_limits<double>::infinity();
  out.residual_variance_m2 = var;
  Eigen::MatrixXd info = Eigen::MatrixXd(P.asDiagonal());
  if (std::isfinite(var) && var > 0) info += H_data / var;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(info);
  const Eigen::VectorXd ev = eig.eigenvalues().cwiseMax(std::max(1e-14 * eig.eigenvalues().maxCoeff(), 1e-300));
  const Eigen::MatrixXd cov = eig.eigenvectors() * ev.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  out.q_std = cov.diagonal().cwiseMax(0).cwiseSqrt();
  out.q_std_conditional = info.diagonal().cwiseMax(1e-300).cwiseInverse().cwiseSqrt().cwiseMin(out.q_std);
  if (!(info.diagonal().maxCoeff() > 0)) {
    out.q_std.setConstant(std::numeric_limits<double>::infinity());
    out.q_std_conditional.setConstant(std::numeric_limits<double>::infinity());
  }
  return out;
}

}  // namespace armsight::tracker
