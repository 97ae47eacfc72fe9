#include "tracker/articulated_solver.hpp"

#include "robots/kinematics.hpp"
#include "tracker/articulated_terms.hpp"
#include "tracker/point_to_plane.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdint>
#include <unordered_map>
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
  int observed;  // observation→model: the index of the observed point p; model→observation: -1
  int grad_point;  // the model point whose normal and plane the residual's gradient takes: `point`,
                   // or with ray_partner_gradient_only its ray partner
};

/// Normal equations of the data term: per link model A = Σ w g gᵀ, b = Σ w r g over its pairs.
struct LinkSums {
  std::vector<Mat6> A;
  std::vector<Vec6> b;
  double cost = 0;  // Σ w 2ρ
  double wr2 = 0;   // Σ w_irls w r², for the residual variance
  double r2 = 0;    // Σ r²
  double wsum = 0;
};

/// One Run's state: the posed links, the association's pairs and counts, and the scratch the
/// pool's chunks fill. Its steps are the algorithm's: Associate (pairs at the current poses),
/// Evaluate (the robust cost and the per-link normal equations), then in Run the joint-space
/// Gauss–Newton step with Levenberg–Marquardt damping (TakeStep) and the statistics.
class SolveRun {
 public:
  SolveRun(const LinkModels& models, const ArticulatedConfig& config, WorkerPool* pool,
           const Observation& obs, bool cost_only, int stride)
      : models_(models), lm_(models.models()), nm_(lm_.size()), config_(config), pool_(pool),
        obs_(obs), cost_only_(cost_only), stride_(stride), st_(static_cast<size_t>(stride)),
        max_shift_(static_cast<float>(config.ray_partner_max_shift_m)),
        inv_s2_(1.0 / (config.residual_sigma_m * config.residual_sigma_m)),
        inaccurate_(models.inaccurate()) {
    pairs_.reserve(obs.size() + 4096);
    // The work of one association, as one index range: u < n_o2m is observed point u·stride,
    // u = n_o2m + v the v-th visited sparse point of the moving models (model order, every
    // stride-th; m2o_begin[m] is model m's first v). Chunks of it run on the pool's threads, each
    // into its own part; the parts, joined in order, are the one-thread association exactly.
    n_o2m_ = (obs.size() + st_ - 1) / st_;
    m2o_begin_.assign(nm_ + 1, 0);
    for (size_t m = 0; m < nm_; ++m) {
      m2o_begin_[m + 1] =
          m2o_begin_[m] + (lm_[m].moving ? (lm_[m].sparse.size() + st_ - 1) / st_ : 0);
    }
    n_work_ = n_o2m_ + m2o_begin_[nm_];
  }

  void SetPoses(const LinkPoses& poses) { posed_.Set(lm_, poses); }
  void Associate();
  /// Robust data cost / σ² (and, when `sums` is given, its per-link normal equations) for the
  /// pairs.
  double Evaluate(LinkSums* sums);

  const std::vector<Pair>& pairs() const { return pairs_; }
  /// The models' inaccuracy as an information-like matrix M (dof x dof) at the current poses
  /// and pairs: Σ_patches s sᵀ, s = Σ_pairs in the patch w a G (G = J_lᵀ g the pair's joint-space
  /// gradient, a its model point's accuracy), plus the patch's misfit beyond the residual
  /// variance `var` (m²); empty when the models are exact.
  Eigen::MatrixXd ModelTerm(const std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>>& J, int dof,
                            double var) const;
  size_t n_o2m() const { return n_o2m_; }
  int o2m_inliers() const { return o2m_inliers_; }
  int m2o_matched() const { return m2o_matched_; }
  int m2o_missed() const { return m2o_missed_; }

 private:
  struct Part {
    std::vector<Pair> pairs;
    int o2m_inliers = 0, m2o_matched = 0, m2o_missed = 0;
  };
  /// On several threads, the pairs' terms first, in chunks, then summed in pair order.
  struct TermOf {
    Vec6 g;
    double r, cost, ww;
  };
  void AssociateRange(size_t u0, size_t u1, std::vector<Pair>& out, Part& total) const;
  Eigen::Vector3f Lever(const Pair& pr) const;
  void Term(const Pair& pr, double& r, double& cost, double& ww, Vec6* g) const;
  double Accuracy(const Pair& pr) const {
    const LinkModel& m = lm_[pr.model];
    return m.accuracy.empty() ? m.accuracy_m : m.accuracy[pr.point];
  }
  void SumByLink(LinkSums* sums, double& cost);

  const LinkModels& models_;
  const std::vector<LinkModel>& lm_;
  const size_t nm_;
  const ArticulatedConfig& config_;
  WorkerPool* pool_;
  const Observation& obs_;
  const bool cost_only_;
  const int stride_;
  const size_t st_;
  const float max_shift_;
  const double inv_s2_;
  const bool inaccurate_;
  size_t n_o2m_ = 0, n_work_ = 0;
  std::vector<size_t> m2o_begin_;
  PosedLinks posed_;
  std::vector<Pair> pairs_;
  int o2m_inliers_ = 0;
  int m2o_matched_ = 0, m2o_missed_ = 0;  // visible model points with / without data where they are
  std::vector<Part> parts_;
  std::vector<TermOf> terms_of_;
  std::vector<std::vector<size_t>> pairs_of_;  // per link model, its pairs' indices, in order
};

// Observation→model: each observed point to the nearest posed model point (any link), moved
// along its camera ray if so configured (detail::RayPartner); model→observation: each visible
// model point of a moving link to the observed point on its pixel.
// Every stride-th point, weighted by the stride, so that the data term keeps its weight
// against the prior and the prediction. Work items [u0, u1) (see the constructor).
void SolveRun::AssociateRange(size_t u0, size_t u1, std::vector<Pair>& out, Part& total) const {
  // The settings in locals: the loops below are the solver's hottest.
  const Observation& obs = obs_;
  const auto& lm = lm_;
  const size_t nm = nm_, st = st_, n_o2m = n_o2m_;
  const std::vector<PoseF>& T = posed_.T;
  const float max_d = static_cast<float>(config_.max_correspondence_m);
  const float max_shift = max_shift_;
  const bool gradient_only = config_.ray_partner_gradient_only;
  const bool cost_only = cost_only_;
  const float w_o2m =
      static_cast<float>(config_.observation_to_model_weight) * static_cast<float>(stride_);
  const float w_m2o =
      static_cast<float>(config_.model_to_observation_weight) * static_cast<float>(stride_);
  const float margin = static_cast<float>(config_.occlusion_margin_m);
  const bool own_link = config_.model_to_observation_own_link;
  Part counts;  // here, not in `total`: the parts of other threads' chunks share its cache line
  for (size_t u = u0; u < std::min(u1, n_o2m); ++u) {
    const size_t k = u * st;
    const Eigen::Vector3f& p = obs.points()[k];
    float best = max_d * max_d;
    int bm = -1, bi = -1;
    for (size_t m = 0; m < nm; ++m) {
      float d2 = 0;
      const int i = NearestOn(models_, posed_, m, p, d2);
      if (i >= 0 && d2 <= best) {
        best = d2;
        bm = static_cast<int>(m);
        bi = i;
      }
    }
    if (bm < 0) continue;
    ++counts.o2m_inliers;
    if (!lm[bm].moving || !(w_o2m > 0)) continue;
    // The ray partner: the pair's model point, or with gradient_only its gradient's (a cost
    // alone needs no gradient).
    const int ri = gradient_only && cost_only
                       ? bi
                       : detail::RayPartner(models_, posed_, static_cast<size_t>(bm), bi, p,
                                            obs.rays()[k], max_shift);
    // A camera sees only surface facing it: a partner facing away (the far side of a thin
    // part, reached through the noise) would bias the fit.
    auto faces = [&](int i) {
      return (T[bm].R * lm[bm].normals[i]).dot(obs.viewpoints()[k] - p) >= 0;
    };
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
  size_t m = static_cast<size_t>(std::upper_bound(m2o_begin_.begin(), m2o_begin_.end(), v0) -
                                 m2o_begin_.begin()) -
             1;
  Eigen::Vector3f partner;
  for (size_t v = v0; v < v1; ++v) {
    while (v >= m2o_begin_[m + 1]) ++m;
    const int i = lm[m].sparse[(v - m2o_begin_[m]) * st];
    const Eigen::Vector3f mw = T[m].R * lm[m].points[i] + T[m].t;
    const Eigen::Vector3f nw = T[m].R * lm[m].normals[i];
    const Observation::Match match = obs.ProjectiveMatch(mw, nw, margin, max_d, partner);
    // Hidden by the link its data belongs to: neither matched nor missed.
    if (match == Observation::Match::kMatched && own_link && (partner - mw).dot(nw) > 0 &&
        detail::NearerAnotherLink(models_, posed_, m, partner))
      continue;
    if (match == Observation::Match::kMatched) {
      if (w_m2o > 0) out.push_back({static_cast<int>(m), i, partner, w_m2o, -1, i});
      ++counts.m2o_matched;
    } else if (match == Observation::Match::kMissed) {
      ++counts.m2o_missed;
    }
  }
  done();
}

void SolveRun::Associate() {
  pairs_.clear();
  Part total;
  if (ChunkCount(pool_, n_work_) == 1) {
    AssociateRange(0, n_work_, pairs_, total);
  } else {
    parts_.resize(static_cast<size_t>(ChunkCount(pool_, n_work_)));
    ForChunks(pool_, n_work_, [&](size_t u0, size_t u1, int c) {
      // Filled as a local: the parts' vector headers share cache lines (false sharing).
      Part& part = parts_[static_cast<size_t>(c)];
      std::vector<Pair> local = std::move(part.pairs);
      local.clear();
      AssociateRange(u0, u1, local, part);
      part.pairs = std::move(local);
    });
    for (const Part& part : parts_) {
      pairs_.insert(pairs_.end(), part.pairs.begin(), part.pairs.end());
      total.o2m_inliers += part.o2m_inliers;
      total.m2o_matched += part.m2o_matched;
      total.m2o_missed += part.m2o_missed;
    }
  }
  o2m_inliers_ = total.o2m_inliers;
  m2o_matched_ = total.m2o_matched;
  m2o_missed_ = total.m2o_missed;
}

// Where a pair's residual gradient takes its lever arm. The exact gradient of n·(p - m) in the
// link twist is [-n ; n × (p - o)]: with p noisy along its ray (p = p₀ + e·d), its rotational
// part has a term e·(n × d) that correlates with the residual's e·(n·d), and the average
// gradient at the true pose gains σ²(n·d)(n × d): a bias that grows as σ² (joint 4 at home:
// 0.4° with the R200's noise). A lever point that noise does not move removes the term: the
// model point (an observation→model pair's nearest model point still follows p's noise across
// the surface, so there the term only shrinks), or with the ray partner the point where the
// partner's plane crosses p's ray. The residual and the cost are unchanged; only the step's
// direction is.
Eigen::Vector3f SolveRun::Lever(const Pair& pr) const {
  const PoseF& Tm = posed_.T[pr.model];
  if (pr.observed < 0 || !(max_shift_ > 0)) return Tm.R * lm_[pr.model].points[pr.point] + Tm.t;
  return detail::OnRay(lm_[pr.model], Tm, pr.grad_point, pr.p, obs_.rays()[pr.observed],
                       max_shift_);
}

// One pair's term: its residual r, w·2ρ, and with `g` its IRLS weight w·ρ'(r)/r (ww) and
// residual gradient.
void SolveRun::Term(const Pair& pr, double& r, double& cost, double& ww, Vec6* g) const {
  const PoseF& Tm = posed_.T[pr.model];
  Eigen::Vector3f n;
  r = Residual(lm_[pr.model], Tm, pr.point, pr.p, n);
  double rho2, w;
  Loss(config_.loss, config_.loss_scale_m, r, rho2, w);
  const double weight =
      pr.weight * detail::AccuracyWeight(lm_[pr.model], pr.point, config_.residual_sigma_m);
  cost = weight * rho2;
  if (!g) return;
  if (pr.grad_point != pr.point) n = Tm.R * lm_[pr.model].normals[pr.grad_point];
  *g = ResidualTwistGradient<float>(n, Lever(pr), Tm.t).cast<double>();
  ww = weight * w;
}

double SolveRun::Evaluate(LinkSums* sums) {
  double cost = 0;
  if (sums) {
    sums->A.assign(nm_, Mat6::Zero());
    sums->b.assign(nm_, Vec6::Zero());
    sums->wr2 = sums->r2 = sums->wsum = 0;
  }
  if (ChunkCount(pool_, pairs_.size()) == 1) {
    Vec6 g = Vec6::Zero();
    double r = 0, c = 0, ww = 0;
    for (const Pair& pr : pairs_) {
      Term(pr, r, c, ww, sums ? &g : nullptr);
      cost += c;
      if (!sums) continue;
      sums->A[pr.model].noalias() += ww * g * g.transpose();
      sums->b[pr.model].noalias() += ww * r * g;
      sums->wr2 += ww * r * r;
      sums->r2 += r * r;
      sums->wsum += ww;
    }
  } else {
    terms_of_.resize(pairs_.size());
    ForChunks(pool_, pairs_.size(), [&](size_t i0, size_t i1, int) {
      for (size_t i = i0; i < i1; ++i) {
        TermOf& t = terms_of_[i];
        Term(pairs_[i], t.r, t.cost, t.ww, sums ? &t.g : nullptr);
      }
    });
    if (!sums) {
      for (const TermOf& t : terms_of_) cost += t.cost;
    } else {
      SumByLink(sums, cost);
    }
  }
  if (sums) sums->cost = cost;
  return cost * inv_s2_;
}

// Each link's normal equations over its own pairs, in pair order, side by side; the scalar sums
// over all pairs, in order, as one more task.
void SolveRun::SumByLink(LinkSums* sums, double& cost) {
  pairs_of_.resize(nm_);
  for (auto& v : pairs_of_) v.clear();
  for (size_t i = 0; i < pairs_.size(); ++i)
    pairs_of_[static_cast<size_t>(pairs_[i].model)].push_back(i);
  pool_->Run(static_cast<int>(nm_) + 1, [&](int task) {
    const size_t m = static_cast<size_t>(task);
    if (m == nm_) {
      for (const TermOf& t : terms_of_) {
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
    for (const size_t i : pairs_of_[m]) {
      const TermOf& t = terms_of_[i];
      A.noalias() += t.ww * t.g * t.g.transpose();
      b.noalias() += t.ww * t.r * t.g;
    }
    sums->A[m] = A;
    sums->b[m] = b;
  });
}

Eigen::MatrixXd SolveRun::ModelTerm(const std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>>& J,
                                    int dof, double var) const {
  if (!inaccurate_) return {};
  // A patch: the model's cell of size model_error_length_m its pair's model point lies in.
  struct Patch {
    Eigen::VectorXd s_a, s_g;  // Σ w a G, Σ w G
    double wr2 = 0, w = 0;     // Σ w r², Σ w
  };
  const double inv_len = 1.0 / config_.model_error_length_m;
  std::unordered_map<std::int64_t, size_t> patch_of;
  std::vector<Patch> patches;
  Vec6 g = Vec6::Zero();
  double r = 0, c = 0, ww = 0;
  for (const Pair& pr : pairs_) {
    if (J[pr.model].cols() != dof) continue;
    Term(pr, r, c, ww, &g);
    const Eigen::Vector3i k =
        (lm_[pr.model].points[pr.point].cast<double>() * inv_len).array().floor().cast<int>();
    const std::int64_t key =
        ((static_cast<std::int64_t>(pr.model) * 4096 + (k.x() + 2048)) * 4096 + (k.y() + 2048)) *
            4096 +
        (k.z() + 2048);
    const auto [it, fresh] = patch_of.try_emplace(key, patches.size());
    if (fresh) patches.push_back({Eigen::VectorXd::Zero(dof), Eigen::VectorXd::Zero(dof)});
    Patch& P = patches[it->second];
    const Eigen::VectorXd G = J[pr.model].transpose() * g;
    P.s_a.noalias() += (ww * Accuracy(pr)) * G;
    P.s_g.noalias() += ww * G;
    P.wr2 += ww * r * r;
    P.w += ww;
  }
  // Each patch misplaced by its points' accuracy, and, where its data fits it worse than the
  // fit's residuals do overall (data the model has no surface for, pulling on the nearest),
  // by that excess too: e² = Σ w r² / Σ w − σ̂², an independent offset common to the patch.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(dof, dof);
  for (const Patch& P : patches) {
    M.noalias() += P.s_a * P.s_a.transpose();
    const double excess = P.w > 0 ? P.wr2 / P.w - var : 0;
    if (excess > 0) M.noalias() += excess * (P.s_g * P.s_g.transpose());
  }
  return M;
}

/// The covariance and fit statistics of `out.q` from the last association and its sums.
void Statistics(const SolveRun& run, const LinkSums& sums, const Eigen::MatrixXd& H_data,
                const Eigen::VectorXd& P, int dof,
                const std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>>& J, SolveResult& out) {
  // Statistics from the last association (at most one small step away from q).
  const std::vector<Pair>& pairs = run.pairs();
  const size_t n_o2m = run.n_o2m();
  out.inliers = static_cast<int>(pairs.size());
  out.inlier_fraction =
      n_o2m ? static_cast<double>(run.o2m_inliers()) / n_o2m : 0;  // of the observed points visited
  const int matched = run.m2o_matched(), missed = run.m2o_missed();
  out.model_match_fraction =
      matched + missed > 0 ? static_cast<double>(matched) / (matched + missed) : 0;
  out.residual_m = pairs.empty() ? 0 : std::sqrt(sums.r2 / pairs.size());
  // Covariance (H_data / σ̂² + P)⁻¹ with σ̂² = Σ w r² / (Σ w - dof) (weighted residual variance);
  // a direction the data does not constrain has a ~0 eigenvalue and so a huge std.
  const double var =
      sums.wsum > dof ? sums.wr2 / (sums.wsum - dof) : std::numeric_limits<double>::infinity();
  out.residual_variance_m2 = var;
  Eigen::MatrixXd info = Eigen::MatrixXd(P.asDiagonal());
  if (std::isfinite(var) && var > 0) info += H_data / var;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(info);
  const Eigen::VectorXd ev =
      eig.eigenvalues().cwiseMax(std::max(1e-14 * eig.eigenvalues().maxCoeff(), 1e-300));
  const Eigen::MatrixXd cov =
      eig.eigenvectors() * ev.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  out.q_std = cov.diagonal().cwiseMax(0).cwiseSqrt();
  out.q_std_conditional =
      info.diagonal().cwiseMax(1e-300).cwiseInverse().cwiseSqrt().cwiseMin(out.q_std);
  // The models' inaccuracy: a patch of model surface moved by e along its normals changes its
  // pairs' residuals by about e and the gradient by Σ w g e, so the fit moves by
  // -C Σ_patch (Σ w G) e / σ̂² (C = info⁻¹ = cov, G joint-space). Each pair's e is its point's
  // accuracy a times a unit normal variate common to its patch, independent between patches:
  // the covariance C M C / σ̂⁴ (SolveRun::ModelTerm).
  out.q_std_model = Eigen::VectorXd::Zero(dof);
  const Eigen::MatrixXd M = run.ModelTerm(J, dof, var);
  if (std::isfinite(var) && var > 0 && M.size() > 0)
    out.q_std_model = (cov * M * cov).diagonal().cwiseMax(0).cwiseSqrt() / var;
  if (!(info.diagonal().maxCoeff() > 0)) {
    out.q_std.setConstant(std::numeric_limits<double>::infinity());
    out.q_std_conditional.setConstant(std::numeric_limits<double>::infinity());
  }
}

/// One Gauss–Newton step from q with Levenberg–Marquardt damping `lambda` (both updated when the
/// step is taken); true when the fit has converged.
bool TakeStep(const RobotModel& robot, const ArticulatedConfig& config, SolveRun& run,
              const Terms& terms, const Eigen::MatrixXd& H_data, const Eigen::VectorXd& grad,
              double F, Eigen::VectorXd& q, double& lambda, SolveResult& out) {
  const int dof = robot.dof();
  const double inv_s2 = 1.0 / (config.residual_sigma_m * config.residual_sigma_m);
  const Eigen::VectorXd& P = terms.P;
  // Gauss–Newton with IRLS weights: r(q+δ) ≈ r + gᵀJ δ, so
  //   (H/σ² + P + R) δ = -(Jᵀb/σ² + P (q - q̂) + R (q - q̃)),   plus the LM damping below.
  Eigen::MatrixXd H = H_data * inv_s2;
  H.diagonal() += P + Eigen::VectorXd::Constant(dof, terms.R);
  Eigen::VectorXd rhs = -grad * inv_s2 - (P.array() * (q - terms.q_prior).array()).matrix() -
                        terms.R * (q - terms.q_prediction);
  // Joints the data (and prior) cannot fix on their own stay where they are.
  const double min_info = 1.0 / (config.unobservable_std_rad * config.unobservable_std_rad);
  out.held = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(dof, false);
  for (int j = 0; j < dof; ++j) {
    if (H_data(j, j) * inv_s2 + P[j] >= min_info) continue;
    out.held[j] = true;
    H.row(j).setZero();
    H.col(j).setZero();
    H(j, j) = 1;
    rhs[j] = 0;
  }
  // Each joint's std as the normal equations give it: the scale of a step worth taking.
  const double tol_std = config.step_tolerance_std;
  Eigen::VectorXd tolerance = Eigen::VectorXd::Constant(dof, config.step_tolerance_rad);
  if (tol_std > 0) {
    const Eigen::VectorXd sd = H.inverse().diagonal().cwiseMax(0).cwiseSqrt();
    for (int j = 0; j < dof; ++j) {
      if (std::isfinite(sd[j])) tolerance[j] = std::max(tolerance[j], tol_std * sd[j]);
    }
  }
  // Levenberg–Marquardt: a step is taken when it lowers F, else the damping grows and it is tried
  // again.
  bool accepted = false;
  Eigen::VectorXd step = Eigen::VectorXd::Zero(dof);
  for (int tr = 0; tr <= config.max_step_retries; ++tr) {
    Eigen::MatrixXd A = H;
    A.diagonal() += lambda * (H.diagonal().array() + 1.0).matrix();
    Eigen::VectorXd delta = A.ldlt().solve(rhs);
    const double largest = delta.cwiseAbs().maxCoeff();
    if (largest > config.max_step_rad) delta *= config.max_step_rad / largest;  // trust region
    const Eigen::VectorXd q_new = terms.Clamp(q + delta);
    run.SetPoses(ForwardKinematics(robot, q_new));
    const double F_new = run.Evaluate(nullptr) + terms.Cost(q_new);
    if (std::isfinite(F_new) && F_new <= F) {
      step = q_new - q;
      q = q_new;
      lambda = std::max(lambda / config.damping_factor, 1e-9);
      accepted = true;
      if (F - F_new <= config.cost_tolerance * F) out.converged = true;
      break;
    }
    lambda *= config.damping_factor;
  }
  if (!accepted || (step.cwiseAbs().array() < tolerance.array()).all()) out.converged = true;
  return out.converged;
}

}  // namespace

ArticulatedSolver::ArticulatedSolver(const RobotModel& robot, const LinkModels& models,
                                     const ArticulatedConfig& config, WorkerPool* pool)
    : robot_(robot), models_(models), config_(config), lower_(robot.LowerLimits()),
      upper_(robot.UpperLimits()), pool_(pool) {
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

SolveResult ArticulatedSolver::Solve(const Observation& obs, const SolveInput& in) const {
  return Run(obs, in, false, 1);
}

double ArticulatedSolver::Cost(const Observation& obs, const SolveInput& in, int stride) const {
  return Run(obs, in, true, std::max(1, stride)).cost;
}

SolveResult ArticulatedSolver::Run(const Observation& obs, const SolveInput& in, bool cost_only,
                                   int stride) const {
  const int dof = robot_.dof();
  const auto& lm = models_.models();
  const Terms terms(in, config_, lower_, upper_);
  SolveRun run(models_, config_, pool_, obs, cost_only, stride);

  SolveResult out;
  Eigen::VectorXd q = terms.Clamp(in.q_start);
  if (cost_only) {  // F at q_start: the same association and sums as a solve's first, no statistics
    run.SetPoses(ForwardKinematics(robot_, q));
    run.Associate();
    out.q = q;
    out.cost = run.Evaluate(nullptr) + terms.Cost(q);
    return out;
  }
  double lambda = config_.initial_damping;
  Eigen::MatrixXd H_data(dof, dof);
  LinkSums sums;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> jacobians;  // the last association's
  for (int it = 0; it < std::max(1, in.max_iterations); ++it) {
    const LinkPoses poses = ForwardKinematics(robot_, q);
    run.SetPoses(poses);
    run.Associate();
    const double F = run.Evaluate(&sums) + terms.Cost(q);
    // Joint-space normal equations: H = Σ_links J_lᵀ A_l J_l (J_l: FrameJacobian), g = Σ J_lᵀ b_l.
    H_data.setZero();
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(dof);
    jacobians.assign(lm.size(), Eigen::Matrix<double, 6, Eigen::Dynamic>());
    for (size_t m = 0; m < lm.size(); ++m) {
      if (!lm[m].moving) continue;
      jacobians[m] = FrameJacobian(robot_, poses, lm[m].link);
      const Eigen::Matrix<double, 6, Eigen::Dynamic>& J = jacobians[m];
      H_data.noalias() += J.transpose() * sums.A[m] * J;
      grad.noalias() += J.transpose() * sums.b[m];
    }
    if (in.max_iterations == 0) {  // evaluation only: the statistics at q_start
      out.cost = F;
      break;
    }
    out.iterations = it + 1;
    out.cost = F;
    if (TakeStep(robot_, config_, run, terms, H_data, grad, F, q, lambda, out)) break;
  }
  out.q = q;
  Statistics(run, sums, H_data, terms.P, dof, jacobians, out);
  return out;
}

}  // namespace armsight::tracker
