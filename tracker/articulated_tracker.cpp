#include "tracker/articulated_tracker.hpp"

#include "robots/kinematics.hpp"
#include "tracker/articulated_solver.hpp"
#include "tracker/observation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

namespace armsight::tracker {

ArticulatedTracker::ArticulatedTracker(const RobotModel& robot, const ArticulatedConfig& config)
    : ArticulatedTracker(robot, nullptr, config) {}

ArticulatedTracker::ArticulatedTracker(const RobotModel& robot,
                                       std::shared_ptr<const LinkModels> models,
                                       const ArticulatedConfig& config)
    : robot_(robot), config_(config),
      filter_(config.process_acceleration_std, config.initial_velocity_std,
              config.manoeuvre_gate_sigma) {
  config_.ValidateOrThrow();
  // More threads than cores would only wait for each other (they spin between hand-overs).
  const int threads = std::min(config_.threads,
                               static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  if (threads > 1) pool_ = std::make_unique<WorkerPool>(threads);
  if (config_.Refines()) {
    // Refined models are this tracker's alone: never the shared ones.
    own_models_ = std::make_shared<LinkModels>(robot_, config_, pool_.get());
    refiner_ = std::make_unique<ModelRefiner>(robot_, *own_models_, config_);
    models_ = own_models_;
  } else {
    models_ = models ? std::move(models)
                     : std::make_shared<const LinkModels>(robot_, config_, pool_.get());
  }
  fine_config_ = config_;
  if (config_.fine_loss_scale_m > 0) {
    fine_config_.loss_scale_m = config_.fine_loss_scale_m;
    coarse_solver_ = std::make_unique<ArticulatedSolver>(robot_, *models_, config_, pool_.get());
  }
  solver_ = std::make_unique<ArticulatedSolver>(robot_, *models_, fine_config_, pool_.get());
  max_velocity_ = Eigen::VectorXd::Zero(robot_.dof());
  for (int j = 0; j < robot_.dof(); ++j)
    max_velocity_[j] = robot_.joints[robot_.q_joints[j]].max_velocity;
  filter_.set_max_velocity(max_velocity_);
  filter_.set_unobserved_velocity_decay(config_.unobserved_velocity_decay_s);
  filter_.set_still_model(config_.still_acceleration_std, config_.model_switch_time_s);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(robot_.dof());
  const Eigen::VectorXd lo = robot_.LowerLimits(), hi = robot_.UpperLimits();
  for (int j = 0; j < robot_.dof(); ++j) q0[j] = std::clamp(0.0, lo[j], hi[j]);
  Reset(q0);
}

ArticulatedTracker::~ArticulatedTracker() = default;

void ArticulatedTracker::Reset(const Eigen::VectorXd& q0) {
  CheckJointVector(robot_, q0);
  last_good_ = working_ = q0;
  started_ = lost_ = unseen_ = false;
  seen_well_ = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(robot_.dof(), false);
  well_q_ = q0;
  well_t_ = Eigen::VectorXd::Constant(robot_.dof(), std::numeric_limits<double>::quiet_NaN());
  remembered_std_ = Eigen::VectorXd::Zero(robot_.dof());
  remembered_std_t_ = std::numeric_limits<double>::quiet_NaN();
  updates_ = 0;
}

bool ArticulatedTracker::Passes(const SolveResult& s) const {
  // Both fractions high: a good fit. Extra points (an occluder, a person) lower only the inlier
  // fraction: then the model must match where it is seen almost perfectly.
  if (s.residual_m > config_.MaxResidual()) return false;
  if (s.inlier_fraction >= config_.min_inlier_fraction)
    return s.model_match_fraction >= config_.min_model_match_fraction;
  return s.inlier_fraction >= config_.min_occluded_inlier_fraction &&
         s.model_match_fraction >= config_.min_occluded_model_match_fraction;
}

std::vector<Eigen::VectorXd> ArticulatedTracker::Hypotheses(const Prior* prior) const {
  std::vector<Eigen::VectorXd> starts;
  if (prior && prior->q.size() == robot_.dof() && prior->q.allFinite()) starts.push_back(prior->q);
  starts.push_back(last_good_);
  if (!working_.isApprox(last_good_)) starts.push_back(working_);
  if (config_.try_wrist_flips && robot_.dof() >= 6) {
    // The spherical wrist's twin solution: (q4 ± π, -q5, q6 ± π) puts the flange in the same pose.
    const Eigen::VectorXd lo = robot_.LowerLimits(), hi = robot_.UpperLimits();
    const size_t n = starts.size();
    for (size_t k = 0; k < n; ++k) {
      Eigen::VectorXd f = starts[k];
      f[3] += f[3] > 0 ? -M_PI : M_PI;
      f[4] = -f[4];
      f[5] += f[5] > 0 ? -M_PI : M_PI;
      if ((f.array() >= lo.array()).all() && (f.array() <= hi.array()).all()) starts.push_back(f);
    }
  }
  return starts;
}

double ArticulatedTracker::Score(const SolveResult& s) const {
  // Truncated least squares over every observed point: inliers at the RMS residual, the rest at
  // the correspondence distance (m²). Unlike the inlier fraction alone, it sees a wrong wrist.
  const double d = config_.max_correspondence_m;
  return s.inlier_fraction * s.residual_m * s.residual_m + (1 - s.inlier_fraction) * d * d;
}

// Long (over ~80 lines) on purpose: the confirmation's probes joint by joint, sharing one probe
// base.
ArticulatedTracker::Confirmation ArticulatedTracker::Confirm(const Observation& obs,
                                                             const SolveInput& in,
                                                             SolveResult& best,
                                                             int& iterations) const {
  // The fit must be the data's minimum at the scale that matters, not a point where the solver
  // stopped (a fast joint, the flat valley of a small wrist): for each joint the data moves
  // (std above confirm_min_std) the cost is probed at q ± k·confirm_step, k = 1, 2, 3, along
  // that joint alone. From the lowest probe (k ≤ 2) below the fit's cost the fit continues; when
  // that reaches a better fit more than half a step away in some joint, the first fit was
  // wrong by that much and the new one rests on a jump the motion did not predict: those joints
  // are reported unconfirmed (std at least the step), never as a confident value.
  //
  // The same probes measure how much the data really prefers the fit (the cost's profile): the
  // information-matrix std assumes the quadratic model of the last association, which a nearly
  // symmetric or mostly hidden link (a wrist seen past the robot's body) satisfies only in
  // name: its facets give gradients, but re-associated the cost hardly rises, and what it does
  // is jitter (a few points changing partners). At offset d the evidence against q ± d is the
  // smaller χ² rise of the two sides, Δχ²(d) = (min(F(q+d), F(q-d)) - F(q)) σ²/σ̂² (F is scaled
  // by 1/σ², the std by σ̂²): for a true quadratic minimum both sides agree, and jitter of
  // either sign shows as a low side. A Gaussian of std s rises by d²/s², so the profile
  // supports s(d) = d / sqrt(Δχ²(d)), with Δχ² floored at 1 (a rise below one unit is no
  // evidence): s ≤ 3·confirm_step when flat. The largest s(k step) is kept, and
  // widened as the information matrix widens a joint's std from held (1/sqrt(I_jj)) to free
  // (sqrt((I⁻¹)_jj)) neighbours: a probe along one joint holds the others.
  Confirmation c;
  c.unconfirmed = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(robot_.dof(), false);
  c.profile_std = Eigen::VectorXd::Zero(robot_.dof());
  if (!(config_.confirm_step_rad > 0)) return c;
  // Joints the data cannot fix at all are held by the solver and report their huge std already.
  Eigen::Array<bool, Eigen::Dynamic, 1> probed = c.unconfirmed;
  std::vector<bool> probe_joints(static_cast<size_t>(robot_.dof()), false);
  for (int j = 0; j < robot_.dof(); ++j) {
    probed[j] =
        best.q_std[j] > config_.confirm_min_std_rad && best.q_std[j] < config_.unobservable_std_rad;
    probe_joints[static_cast<size_t>(j)] = probed[j];
  }
  if (!probed.any()) return c;
  SolveInput probe = in;  // its q_start is where Probe and Cost evaluate
  probe.q_start = best.q;
  // F0, and what probes along one joint reuse; on every stride-th point (probe_observed_points)
  const int stride = PointStride(obs.size(), config_.probe_observed_points);
  const ProbeBase base = solver_->Probe(obs, probe, stride, probe_joints);
  const double F0 = base.cost;
  const double sigma = config_.residual_sigma_m;
  const double to_chi2 = std::isfinite(best.residual_variance_m2) && best.residual_variance_m2 > 0
                             ? sigma * sigma / best.residual_variance_m2
                             : 0;
  double F_best = F0;
  Eigen::VectorXd q_lower;
  for (int j = 0; j < robot_.dof(); ++j) {
    if (!probed[j]) continue;
    double F_at[3][2];  // [scale 1, 2, 3][side -, +]
    for (int k = 1; k <= 3; ++k) {
      for (int side = 0; side < 2; ++side) {
        const double x = best.q[j] + (side ? k : -k) * config_.confirm_step_rad;
        const double F = solver_->CostAlong(obs, probe, base, j, x);
        F_at[k - 1][side] = F;
        if (k <= 2 && F < F_best) {  // the farthest probes only measure the profile
          F_best = F;
          q_lower = best.q;
          q_lower[j] = x;
        }
      }
    }
    if (to_chi2 > 0) {
      for (int k = 1; k <= 3; ++k) {
        const double rise = (std::min(F_at[k - 1][0], F_at[k - 1][1]) - F0) * to_chi2;
        c.profile_std[j] = std::max(c.profile_std[j],
                                    k * config_.confirm_step_rad / std::sqrt(std::max(rise, 1.0)));
      }
      // The probe held the other joints: widen by the coupling the information matrix shows.
      const double widen = best.q_std[j] / best.q_std_conditional[j];
      if (std::isfinite(widen) && widen > 1) c.profile_std[j] *= widen;
    } else {
      c.profile_std[j] =
          3 * config_.confirm_step_rad;  // no residual variance: no evidence (as flat)
    }
  }
  if (q_lower.size() == 0) return c;
  SolveInput again = in;
  again.q_start = q_lower;
  SolveResult s = solver_->Solve(obs, again);
  iterations += s.iterations;
  // The continued fit's cost at its own final q (Solve's `cost` is at its last association).
  probe.q_start = s.q;
  if (!Passes(s) || !(solver_->Cost(obs, probe, stride) < F0)) return c;
  c.unconfirmed = probed && (s.q - best.q).array().abs() > 0.5 * config_.confirm_step_rad;
  best = std::move(s);
  return c;
}

Eigen::Array<bool, Eigen::Dynamic, 1> ArticulatedTracker::Search(const Observation& obs,
                                                                 const SolveInput& in,
                                                                 SolveResult& best, int& iterations,
                                                                 double t) {
  // A joint whose fit is no longer pinned by the data (std above search_min_std), though it
  // was once, may have left the basin of its true value (a wrist that turned while hidden
  // behind its own housing: joint 5 of the IRB 120 seen only through the round housing, then
  // the flange in view again some 30 deg away). Its cost along the joint is then flat where the
  // estimate is and low only near the truth: a scan over the joint's range finds it.
  Eigen::Array<bool, Eigen::Dynamic, 1> found =
      Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(robot_.dof(), false);
  if (!(config_.search_step_rad > 0)) return found;
  const double sigma = config_.residual_sigma_m;
  if (!(std::isfinite(best.residual_variance_m2) && best.residual_variance_m2 > 0)) return found;
  const double to_chi2 = sigma * sigma / best.residual_variance_m2;
  const Eigen::VectorXd lo = robot_.LowerLimits(), hi = robot_.UpperLimits();
  SolveInput probe = in;  // its q_start is where Probe and Cost evaluate
  for (int j = 0; j < robot_.dof(); ++j) {
    if (!seen_well_[j] || !(best.q_std[j] > config_.search_min_std_rad)) continue;
    if ((updates_ + j) % config_.search_every != 0) continue;
    probe.q_start = best.q;
    std::vector<bool> joint(static_cast<size_t>(robot_.dof()), false);
    joint[static_cast<size_t>(j)] = true;
    const ProbeBase base =
        solver_->Probe(obs, probe, 1, joint);  // every point: a rare, decisive scan
    const double F0 = base.cost;
    double a = std::isfinite(lo[j]) ? lo[j] : best.q[j] - M_PI,
           b = std::isfinite(hi[j]) ? hi[j] : best.q[j] + M_PI;
    // Only as far as the joint's speed limit allows since it was last seen well (a step more).
    if (max_velocity_[j] > 0 && std::isfinite(t - well_t_[j])) {
      const double reach =
          max_velocity_[j] * std::max(0.0, t - well_t_[j]) + config_.search_step_rad;
      a = std::max(a, well_q_[j] - reach);
      b = std::min(b, well_q_[j] + reach);
    }
    std::vector<std::pair<double, double>> scan;  // (x, F)
    for (double x = a; x <= b + 1e-9; x += config_.search_step_rad) {
      if (std::abs(x - best.q[j]) < 0.5 * config_.search_step_rad) continue;
      scan.emplace_back(x, solver_->CostAlong(obs, probe, base, j, x));
    }
    if (scan.empty()) continue;
    const auto lowest = std::min_element(
        scan.begin(), scan.end(), [](const auto& u, const auto& v) { return u.second < v.second; });
    // The scan's minimum must stand out: clearly below the fit, and clearly below every scan
    // point outside its own basin (more than 1.5 steps away) and the fit's (an ambiguous
    // profile, e.g. a hidden flange whose points another link explains as well, is left alone).
    double F_other = F0;
    for (const auto& [x, F] : scan) {
      if (std::abs(x - lowest->first) > 1.5 * config_.search_step_rad)
        F_other = std::min(F_other, F);
    }
    if ((F_other - lowest->second) * to_chi2 < config_.search_min_chi2_drop) continue;
    Eigen::VectorXd q_min = best.q;
    q_min[j] = lowest->first;
    SolveInput again = in;
    again.q_start = q_min;
    SolveResult s = solver_->Solve(obs, again);
    iterations += s.iterations;
    probe.q_start =
        s.q;  // the new fit's cost at its own q (Solve's cost is at its last association)
    // Accepted only as a clear measurement: not held, pinned by the data, and clearly better.
    // Pinned counts the model's error too: with a model centimetres off, a wrist mostly hidden
    // fits a wrong pose 135 deg away better (occlusion_tcp_negative_y with the procedural model
    // of the CAD robot), with a data std below 3 deg but a model std far above it.
    const double std_j = s.q_std_model.size() == robot_.dof()
                             ? std::hypot(s.q_std[j], s.q_std_model[j])
                             : s.q_std[j];
    const bool pinned =
        s.held.size() == robot_.dof() && !s.held[j] && std_j < config_.search_min_std_rad;
    if (pinned && Passes(s) &&
        (F0 - solver_->Cost(obs, probe)) * to_chi2 >= config_.search_min_chi2_drop) {
      best = std::move(s);
      found[j] = true;
    }
  }
  return found;
}

std::vector<int> ArticulatedTracker::LinkGroups(const Observation& obs,
                                                const Eigen::VectorXd& q) const {
  // Each point to the smallest (by volume) link box, posed at q, that holds it; none: the last
  // group (the table's edge, an occluder, a link far from where it is predicted).
  const auto& lm = models_->models();
  const LinkPoses poses = ForwardKinematics(robot_, q);
  std::vector<int> order(lm.size());
  for (size_t m = 0; m < lm.size(); ++m) order[m] = static_cast<int>(m);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return lm[a].bounds.volume() < lm[b].bounds.volume(); });
  std::vector<Eigen::Matrix3f> R(lm.size());
  std::vector<Eigen::Vector3f> tr(lm.size());
  for (size_t m = 0; m < lm.size(); ++m) {
    R[m] = poses[lm[m].link].linear().cast<float>().transpose();
    tr[m] = poses[lm[m].link].translation().cast<float>();
  }
  std::vector<int> group(obs.size(), static_cast<int>(lm.size()));
  for (size_t k = 0; k < obs.size(); ++k) {
    const Eigen::Vector3f& p = obs.points()[k];
    for (int m : order) {
      if (lm[m].bounds.contains(R[m] * (p - tr[m]))) {
        group[k] = m;
        break;
      }
    }
  }
  return group;
}

SolveResult ArticulatedTracker::Fit(const Observation& obs, SolveInput& in, const Prior* prior,
                                    int& iterations) const {
  const ArticulatedSolver& fit = coarse_solver_ ? *coarse_solver_ : *solver_;
  SolveResult best = fit.Solve(obs, in);
  iterations = best.iterations;
  if (lost_ || !Passes(best)) {
    // Recovery (this frame failed, or the track is lost): restart from the prior, the last
    // good estimate, where the search got to, and their wrist flips; keep the fit that passes
    // with the lowest truncated cost over all observed points (Score).
    for (const Eigen::VectorXd& start : Hypotheses(prior)) {
      in.q_start = in.q_prediction = start;
      in.max_iterations = config_.recovery_iterations;
      SolveResult s = fit.Solve(obs, in);
      iterations += s.iterations;
      const bool pass_s = Passes(s);
      const bool better = pass_s != Passes(best) ? pass_s : Score(s) < Score(best);
      if (better) best = std::move(s);
    }
  }
  if (coarse_solver_) {
    // The fit continued with the narrow loss (fine_loss_scale_m), from where the wide one got.
    SolveInput again = in;
    again.q_start = best.q;
    again.max_iterations = config_.max_iterations;
    SolveResult s = solver_->Solve(obs, again);
    iterations += s.iterations;
    if (Passes(s) || !Passes(best)) best = std::move(s);
  }
  return best;
}

void ArticulatedTracker::Accept(const SolveResult& best, const Confirmation& confirmation,
                                const Eigen::Array<bool, Eigen::Dynamic, 1>& found, bool fresh,
                                double t, TrackResult& result) {
  const Eigen::Array<bool, Eigen::Dynamic, 1>& unconfirmed = confirmation.unconfirmed;
  // The fit's std as fused (corrected for correlated noise). A joint the fit held is no
  // measurement: the filter predicts it.
  const Eigen::VectorXd z_std = best.q_std * config_.measurement_std_scale;
  Eigen::VectorXd z_filter = z_std;
  for (int j = 0; j < robot_.dof() && best.held.size() == robot_.dof(); ++j) {
    if (best.held[j]) z_filter[j] = std::numeric_limits<double>::infinity();
  }
  if (!fresh) {
    filter_.Update(best.q, z_filter, t);
  } else if (!started_ && !lost_) {
    filter_.Reset(last_good_, Eigen::VectorXd::Constant(robot_.dof(), config_.reset_std_rad),
                  t);  // q0
    filter_.Update(best.q, z_filter, t);
  } else {
    filter_.Reset(best.q, z_std.cwiseMin(1.0), t);  // after a gap or a loss: this fit alone
  }
  for (int j = 0; j < robot_.dof(); ++j) {
    if (found[j]) filter_.RestartJoint(j, best.q[j], z_std[j]);
  }
  started_ = true;
  lost_ = false;
  for (int j = 0; j < robot_.dof(); ++j) {
    if (!(best.q_std[j] < 0.5 * config_.search_min_std_rad)) continue;
    seen_well_[j] = true;
    well_q_[j] = best.q[j];
    well_t_[j] = t;
  }
  last_good_ = working_ = filter_.q().cwiseMax(robot_.LowerLimits()).cwiseMin(robot_.UpperLimits());
  result.q = last_good_;
  // The estimate reported is the filter's, which may sit away from the fit (smoothing, a lag
  // behind a fast joint): its distance from the data's minimum adds in quadrature. A held
  // joint reports the filter's own (growing) std, at least the fit's.
  // The fit's std as fused, never below what the cost's profile supports (Confirm),
  // corrected alike: the profile sums the same correlated points.
  const Eigen::VectorXd filter_std = filter_.q_std();
  result.q_std = z_std.cwiseMax(confirmation.profile_std * config_.measurement_std_scale);
  result.q_std =
      (result.q_std.cwiseProduct(result.q_std) + (last_good_ - best.q).cwiseAbs2()).cwiseSqrt();
  // The std remembered (disagreement_memory_s): a frame's std is at least the recent frames',
  // each decayed by exp(-age / τ). A joint whose fits alternate between a well-pinned basin and
  // a flat one (a wrist seen past the robot's own body) does not report the pinned frame's std
  // for a fit that may sit in the wrong basin. Only up to unobservable_std: a joint the data
  // could not fix for a frame (its std huge) does not stay so.
  if (config_.disagreement_memory_s > 0) {
    const double decay = std::isfinite(remembered_std_t_)
                             ? std::exp(-(t - remembered_std_t_) / config_.disagreement_memory_s)
                             : 0.0;
    result.q_std = result.q_std.cwiseMax(remembered_std_ * decay);
    remembered_std_ = result.q_std.cwiseMin(config_.unobservable_std_rad);
    remembered_std_t_ = t;
  }
  // The models' inaccuracy, a bias of the pose the filter cannot average away, in quadrature.
  if (best.q_std_model.size() == robot_.dof() && (best.q_std_model.array() > 0).any())
    result.q_std = (result.q_std.cwiseAbs2() + best.q_std_model.cwiseAbs2()).cwiseSqrt();
  for (int j = 0; j < robot_.dof(); ++j) {
    if (unconfirmed[j]) result.q_std[j] = std::max(result.q_std[j], config_.confirm_step_rad);
    if (!std::isfinite(z_filter[j])) result.q_std[j] = std::max(result.q_std[j], filter_std[j]);
  }
  result.unconfirmed = unconfirmed.any();
  result.q_velocity = filter_.velocity();
  result.q_velocity_std = filter_.velocity_std();
  result.acceleration_std = filter_.acceleration_std();
}

TrackResult ArticulatedTracker::Update(const FrameSet& frames, const Prior* prior) {
  const auto t0 = std::chrono::steady_clock::now();
  ++updates_;
  TrackResult result;
  result.q = last_good_;
  result.q_std = Eigen::VectorXd::Constant(robot_.dof(), std::numeric_limits<double>::infinity());
  result.lost = lost_;
  auto finish = [&]() {
    result.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  if (prior && (prior->q.size() != robot_.dof() || prior->std.size() != robot_.dof()))
    prior = nullptr;
  // No catch-all here: frames the back-projection cannot use (bad intrinsics, wrong sizes, NaN)
  // give no points and so `no_observation`; an exception is a bug or out of memory, not data.
  {
    Observation obs(frames, config_, pool_.get());
    const double t = std::isfinite(frames.time) ? frames.time : 0;
    const bool fresh = !started_ || lost_ || unseen_ ||
                       !(std::abs(t - filter_.time()) <= config_.max_extrapolation_s);
    Eigen::VectorXd q_pred = fresh ? last_good_ : filter_.PredictedQ(t);
    q_pred = q_pred.cwiseMax(robot_.LowerLimits()).cwiseMin(robot_.UpperLimits());
    if (config_.link_balanced_thinning) {
      // The points no link box holds keep their share: the checks count them (Passes).
      obs.ThinBalanced(static_cast<size_t>(config_.max_observed_points), LinkGroups(obs, q_pred),
                       static_cast<int>(models_->models().size()));
    }
    result.points = static_cast<int>(obs.size());
    if (obs.size() < static_cast<size_t>(config_.min_observed_points)) {
      // Nothing to fit: the estimate is held. Unseen for longer than the filter may
      // extrapolate, the track counts as lost (the robot may be anywhere by now).
      result.no_observation = true;
      const double t = std::isfinite(frames.time) ? frames.time : unseen_since_;
      if (!unseen_) unseen_since_ = t;
      unseen_ = true;
      if (t - unseen_since_ > config_.max_extrapolation_s) lost_ = true;
      result.lost = lost_;
      return finish();
    }
    // The filter's constant-velocity prediction (q_pred, above); none after a Reset, a loss or
    // frames without observation (then the fit gets recovery_iterations).
    unseen_ = false;
    SolveInput in;
    in.q_start = lost_ ? working_ : q_pred;
    in.q_prediction = in.q_start;
    in.prior = prior;
    in.max_iterations = fresh ? config_.recovery_iterations : config_.max_iterations;
    if (refiner_ && config_.refine.learn_at_reset && !started_ && !lost_) {
      // The first frame after Reset shows the robot at q0: learned from there, before the fit,
      // when the data agrees with q0.
      SolveInput at_q0 = in;
      at_q0.max_iterations = 0;
      if (Passes(solver_->Solve(obs, at_q0))) {
        refiner_->Learn(obs, last_good_, Eigen::VectorXd::Zero(robot_.dof()),
                        config_.refine.min_frames, true, pool_.get());
      }
    }
    int iterations = 0;
    SolveResult best = Fit(obs, in, prior, iterations);
    const Eigen::Array<bool, Eigen::Dynamic, 1> found = Search(obs, in, best, iterations, t);
    const Confirmation confirmation = Confirm(obs, in, best, iterations);
    result.iterations = iterations;
    result.residual_m = best.residual_m;
    result.inliers = best.inliers;
    result.converged = best.converged;
    working_ = best.q;
    if (Passes(best)) {
      Accept(best, confirmation, found, fresh, t, result);
      if (refiner_ && !result.unconfirmed)
        refiner_->Learn(obs, result.q, result.q_std, 1, false, pool_.get());
    } else {
      lost_ = true;
    }
    result.lost = lost_;
  }
  return finish();
}

}  // namespace armsight::tracker
