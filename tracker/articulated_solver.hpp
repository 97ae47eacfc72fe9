#pragma once
/// @file One articulated fit: joint-space Levenberg–Marquardt (ICP-style, re-associating every
/// iteration) of the robust point-to-plane cost in both directions, plus the prior and a weak
/// pull to the motion prediction:
///
///   F(q) = Σ_i w_i ρ(r_i(q)) / σ² + Σ_j P_j (q_j - q̂_j)² + R Σ_j (q_j - q̃_j)²
///
/// r_i: point_to_plane.hpp; ρ: Huber or Tukey (IRLS weights); σ: residual_sigma_m; P_j: the
/// prior's 1/std²; q̃: the prediction. Box constraints (joint limits) by projection.

#include "robots/robot_model.hpp"
#include "tracker/articulated_config.hpp"
#include "tracker/link_models.hpp"
#include "tracker/observation.hpp"
#include "tracker/tracker.hpp"
#include "tracker/worker_pool.hpp"

#include <Eigen/Core>

#include <vector>

namespace armsight::tracker {

struct SolveInput {
  Eigen::VectorXd q_start;       ///< rad
  Eigen::VectorXd q_prediction;  ///< rad, target of the weak prediction term
  const Prior* prior = nullptr;  ///< joints with a non-finite or non-positive std are ignored
  int max_iterations = 1;        ///< 0: no step, only the statistics at q_start
  /// rad, a box inside the joint limits the fit must stay in (e.g. what the joint speed limits
  /// allow since the last frame); empty: the joint limits.
  Eigen::VectorXd lower, upper;
};

struct SolveResult {
  Eigen::VectorXd q;      ///< rad
  Eigen::VectorXd q_std;  ///< rad, from the information matrix scaled by the residual variance
  /// rad, each joint's std with every other joint held (1 / sqrt(information_jj)): at most
  /// q_std; the ratio q_std / q_std_conditional is how much the coupling with the other joints
  /// widens a one-joint profile.
  Eigen::VectorXd q_std_conditional;
  /// rad, what the link models' own inaccuracy (LinkModel::accuracy) adds to q_std, in
  /// quadrature: each patch of surface (config model_error_length_m) misplaced along its normal
  /// by its points' accuracy, independently of the others, propagated through the fit. Unlike the noise, it does
  /// not average out over frames (it is a bias of the pose), so the filter does not fuse it.
  Eigen::VectorXd q_std_model;
  /// Per joint: the data (and prior) could not fix it, so the fit held it where it started
  /// (config unobservable_std_rad; empty when no step was taken). Its q is no measurement.
  Eigen::Array<bool, Eigen::Dynamic, 1> held;
  int iterations = 0;
  bool converged = false;
  double cost = 0;        ///< F at the last association
  double residual_m = 0;  ///< RMS of the paired residuals, m
  /// σ̂², m²: the weighted residual variance the std is scaled by (Σ w r² / (Σ w - dof));
  /// infinite with too few pairs. cost · σ²/σ̂² is the fit's χ² (σ: residual_sigma_m).
  double residual_variance_m2 = 0;
  int inliers = 0;             ///< pairs in both directions
  double inlier_fraction = 0;  ///< observed points with a model point within reach
  /// Of the model points some camera can judge (facing it, in view, not hidden by something
  /// nearer), the fraction with observed surface within reach: low when the model is posed
  /// where the robot is not; unaffected by extra points (an occluder, a person).
  double model_match_fraction = 0;
};

/// One q's association and pair costs, kept so that the cost at q with one joint moved
/// (ArticulatedSolver::CostAlong) recomputes only the link models that joint moves.
struct ProbeBase {
  Eigen::VectorXd q;  ///< rad, clamped to the input's box
  int stride = 1;     ///< every stride-th observed and model→observation point, weighted by it
  double cost = 0;    ///< F at q (= ArticulatedSolver::Cost)
  /// [joint][k / stride], for the joints asked for (empty for the others): of the link models
  /// the joint does not move, the one whose nearest point the association would pair observed
  /// point k with (-1: none within reach), that point, its squared distance, and the pair's
  /// w·2ρ (0: the association makes no pair).
  std::vector<std::vector<int>> still_model, still_point;
  std::vector<std::vector<float>> still_d2;
  std::vector<std::vector<double>> still_cost;
  std::vector<std::vector<double>> m2o;  ///< per link model: its model→observation pairs' w·2ρ
};

/// Every how many observed points a pass that wants about `target` of `points` uses (1: all;
/// target 0: all).
int PointStride(size_t points, int target);

class ArticulatedSolver {
 public:
  /// Keeps references: `robot`, `models` and `config` must outlive the solver, as must `pool`
  /// when given: the association, the residuals and the probes then run on its threads, with
  /// the same results, bit for bit, as on one (the per-point parts are computed in chunks and
  /// combined in point order).
  ArticulatedSolver(const RobotModel& robot, const LinkModels& models,
                    const ArticulatedConfig& config, WorkerPool* pool = nullptr);
  SolveResult Solve(const Observation& observation, const SolveInput& input) const;
  /// F at input.q_start (clamped to the box), associated there: the `cost` of a Solve with
  /// max_iterations = 0, without its normal equations and statistics (a probe's price). With
  /// stride s > 1, of every s-th observed and model→observation point, each weighted by s.
  double Cost(const Observation& observation, const SolveInput& input, int stride = 1) const;
  /// Cost at input.q_start (stride as there), with what CostAlong needs to probe from there
  /// along the joints `joints` flags (empty: all).
  ProbeBase Probe(const Observation& observation, const SolveInput& input, int stride = 1,
                  const std::vector<bool>& joints = {}) const;
  /// Cost at base.q with joint `joint` at `value`: the same number as Cost there, but only the
  /// link models the joint moves are associated again (the input must be the base's).
  double CostAlong(const Observation& observation, const SolveInput& input, const ProbeBase& base,
                   int joint, double value) const;

 private:
  /// On every stride-th observed and model→observation point, each pair weighted by the stride.
  SolveResult Run(const Observation& observation, const SolveInput& input, bool cost_only,
                  int stride) const;

  const RobotModel& robot_;
  const LinkModels& models_;
  const ArticulatedConfig& config_;
  Eigen::VectorXd lower_, upper_;
  std::vector<std::vector<bool>> moves_;  ///< [joint][link model]: the joint moves that model
  WorkerPool* pool_ = nullptr;
};

}  // namespace armsight::tracker
