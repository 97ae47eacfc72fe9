#pragma once
/// @file The articulated tracker: all joint angles at once from the depth frames of any number
/// of calibrated cameras, by joint-space Levenberg–Marquardt on robust point-to-plane residuals
/// in both directions (articulated_solver.hpp), started from a constant-velocity prediction,
/// with an optional encoder prior, lost detection and recovery (wrist-flip hypotheses). Each
/// frame's fit is fused over time by a per-joint Kalman filter of two constant-velocity models,
/// an agile and a still one mixed by their likelihoods (joint_filter.hpp, ArticulatedConfig's
/// process_acceleration_std and still_acceleration_std), whose prediction also starts the next
/// fit.

#include "robots/robot_model.hpp"
#include "tracker/articulated_config.hpp"
#include "tracker/joint_filter.hpp"
#include "tracker/link_models.hpp"
#include "tracker/model_refinement.hpp"
#include "tracker/tracker.hpp"
#include "tracker/worker_pool.hpp"

#include <memory>

namespace armsight::tracker {

class ArticulatedSolver;
struct SolveResult;
struct SolveInput;
class Observation;

class ArticulatedTracker : public Tracker {
 public:
  /// Builds the link models (about a second; on config threads side by side). Throws
  /// std::invalid_argument for a bad config.
  explicit ArticulatedTracker(const RobotModel& robot, const ArticulatedConfig& config = {});
  /// Shares link models built for the same robot (and the same model/search fields of config).
  ArticulatedTracker(const RobotModel& robot, std::shared_ptr<const LinkModels> models,
                     const ArticulatedConfig& config = {});
  ~ArticulatedTracker() override;

  /// Throws std::invalid_argument when q0 has the wrong size or a non-finite value.
  void Reset(const Eigen::VectorXd& q0) override;
  TrackResult Update(const FrameSet& frames, const Prior* prior = nullptr) override;
  std::string name() const override { return "articulated"; }

  const ArticulatedConfig& config() const { return config_; }
  const std::shared_ptr<const LinkModels>& models() const { return models_; }
  const RobotModel& robot() const { return robot_; }
  /// The threads an update uses: config threads, at most the machine's cores.
  int threads() const override { return pool_ ? pool_->threads() : 1; }

 private:
  std::vector<Eigen::VectorXd> Hypotheses(const Prior* prior) const;
  /// Per observed point, the link model whose box (posed at q) holds it, the smallest first;
  /// models().models().size() for none. Observation::ThinBalanced's strata.
  std::vector<int> LinkGroups(const Observation& obs, const Eigen::VectorXd& q) const;
  bool Passes(const SolveResult& s) const;
  double Score(const SolveResult& s) const;
  /// What the probes of the fit's neighbours found (see Confirm's definition).
  struct Confirmation {
    Eigen::Array<bool, Eigen::Dynamic, 1> unconfirmed;  ///< per joint: the fit moved on a probe
    /// Per joint, rad: the std the cost's rise over the probes supports (the profile), 0 where
    /// the joint was not probed.
    Eigen::VectorXd profile_std;
  };
  /// Probes the fit's neighbours (see the definition); may replace `best` with a better fit.
  Confirmation Confirm(const Observation& obs, const SolveInput& in, SolveResult& best,
                       int& iterations) const;

  /// Scans the joints the data has lost hold of (config search_*); may replace `best`. Returns
  /// per joint whether the scan moved it (found again: not motion, for the filter).
  Eigen::Array<bool, Eigen::Dynamic, 1> Search(const Observation& obs, const SolveInput& in,
                                               SolveResult& best, int& iterations, double t);

  /// The fit of one frame set from `in`: the solve, the recovery from several starts when it
  /// fails or the track is lost, and the narrow loss's continuation (fine_loss_scale_m).
  /// Leaves `in` as the last solve started (the confirmation and the search probe from it).
  SolveResult Fit(const Observation& obs, SolveInput& in, const Prior* prior,
                  int& iterations) const;

  /// A fit that passes, into the filter (restarted after a gap, a loss or a Reset); the estimate
  /// reported is the filter's, with the std the fit, the profile and the filter support.
  void Accept(const SolveResult& best, const Confirmation& confirmation,
              const Eigen::Array<bool, Eigen::Dynamic, 1>& found, bool fresh, double t,
              TrackResult& result);

  RobotModel robot_;
  ArticulatedConfig config_;
  std::shared_ptr<const LinkModels> models_;
  /// With config refine.enabled: the tracker's own models (models_ points at them), which the
  /// refiner rebuilds from the data.
  std::shared_ptr<LinkModels> own_models_;
  std::unique_ptr<ModelRefiner> refiner_;
  std::unique_ptr<WorkerPool> pool_;  ///< config threads > 1 only
  /// config_ with loss_scale_m = fine_loss_scale_m when that is set: solver_'s, for the fit's
  /// continuation, the scan and the probes; coarse_solver_ (only then) fits with config_.
  ArticulatedConfig fine_config_;
  std::unique_ptr<ArticulatedSolver> solver_;
  std::unique_ptr<ArticulatedSolver> coarse_solver_;
  JointFilter filter_;
  Eigen::VectorXd max_velocity_;  ///< rad/s per joint (URDF `velocity`; 0: not given)
  Eigen::VectorXd last_good_;     ///< the last estimate that passed the checks (held when lost)
  Eigen::VectorXd working_;       ///< where the next failed-track search continues from
  bool started_ = false;          ///< the filter has a time base (a frame passed since Reset)
  /// Per joint: some fit since Reset had a std below search_min_std_rad / 2 (the joint can be
  /// seen on this rig); only such joints are searched.
  Eigen::Array<bool, Eigen::Dynamic, 1> seen_well_;
  /// Per joint, where and when (frame time) it was last seen well: a scan covers only what the
  /// joint's speed limit allows since then.
  Eigen::VectorXd well_q_, well_t_;
  /// Per joint, the last reported std (up to unobservable_std), decayed from remembered_std_t_
  /// (NaN: none since Reset) by disagreement_memory_s.
  Eigen::VectorXd remembered_std_;
  double remembered_std_t_ = 0;
  long updates_ = 0;  ///< Update calls since Reset (search_every's clock)
  bool lost_ = false;
  bool unseen_ = false;      ///< the last frame(s) had no observation
  double unseen_since_ = 0;  ///< time of the first of them
};

}  // namespace armsight::tracker
