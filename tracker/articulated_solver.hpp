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

#include <Eigen/Core>

namespace armsight::tracker {

struct SolveInput {
  Eigen::VectorXd q_start;       ///< rad
  Eigen::VectorXd q_prediction;  ///< rad, target of the weak prediction term
  const Prior* prior = nullptr;  ///< joints with a non-finite or non-positive std are ignored
  int max_iterations = 1;  ///< 0: no step, only the statistics at q_start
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
  /// Per joint: the data (and prior) could not fix it, so the fit held it where it started
  /// (config unobservable_std_rad; empty when no step was taken). Its q is no measurement.
  Eigen::Array<bool, Eigen::Dynamic, 1> held;
  int iterations = 0;
  bool converged = false;
  double cost = 0;              ///< F at the last association
  double residual_m = 0;        ///< RMS of the paired residuals, m
  /// σ̂², m²: the weighted residual variance the std is scaled by (Σ w r² / (Σ w - dof));
  /// infinite with too few pairs. cost · σ²/σ̂² is the fit's χ² (σ: residual_sigma_m).
  double residual_variance_m2 = 0;
  int inliers = 0;              ///< pairs in both directions
  double inlier_fraction = 0;   ///< observed points with a model point within reach
  /// Of the model points some camera can judge (facing it, in view, not hidden by something
  /// nearer), the fraction with observed surface within reach: low when the model is posed
  /// where the robot is not; unaffected by extra points (an occluder, a person).
  double model_match_fraction = 0;
};

class ArticulatedSolver {
 public:
  /// Keeps references: `robot`, `models` and `config` must outlive the solver.
  ArticulatedSolver(const RobotModel& robot, const LinkModels& models, const ArticulatedConfig& config);
  SolveResult Solve(const Observation& observation, const SolveInput& input) const;

 private:
  const RobotModel& robot_;
  const LinkModels& models_;
  const ArticulatedConfig& config_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace armsight::tracker
