#pragma once
/// @file The reference paper's tracker, as published (Sec. II–III, Eq. 2–6, Table IV): link by
/// link from the base to the tip, PCL IterativeClosestPoint of the link's model cloud, posed at
/// the current estimate, against the observed cloud; of the rigid transform ICP returns only the
/// rotation about that link's joint axis is kept (Eq. 6, T_alpha = R_z(alpha)), applied to the
/// joint and passed down the chain (Eq. 3–4) before the next link is matched.
///
/// This is the baseline armsight compares against, weaknesses included: a 3 mm correspondence
/// gate (large errors are never pulled in), one joint at a time (an error in a parent is absorbed
/// by the children), full 6-DoF ICP per link of which 5 DoF are discarded, no prior, no
/// covariance. Kinematics come from the robot model's URDF chain (exact), not the paper's DH
/// Table III (wrong away from the start pose, see robots/irb120/README.md). PCL stays in the .cpp.

#include "robots/robot_model.hpp"
#include "tracker/back_projection.hpp"
#include "tracker/cloud_filters.hpp"
#include "tracker/tracker.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace armsight::tracker {

/// Every parameter of the paper's method. Defaults: Table IV for ICP, the rest as documented.
struct PaperIcpConfig {
  // --- ICP, Table IV (PCL IterativeClosestPoint, point-to-point, SVD) ---
  /** Correspondence gate, m: model/observed point pairs further apart are ignored. Table IV:
      0.003. @pre > 0 */
  double max_correspondence_distance_m = 0.003;
  /** ICP iterations per link match. Table IV: 100. @pre >= 1 */
  int max_iterations = 100;
  /** PCL's transformation epsilon (Table IV: 1e-8): ICP stops when one iteration's step has
      squared translation <= this (m², i.e. 0.1 mm) and 1 - cos(rotation angle) <= this (0.008°).
      @pre >= 0 */
  double transformation_epsilon = 1e-8;
  /** PCL's Euclidean fitness epsilon (Table IV: 5e-4): ICP stops when the mean squared
      correspondence distance changes by less than this fraction between iterations
      (dimensionless; the paper prints "m"). @pre >= 0 */
  double euclidean_fitness_epsilon = 5e-4;

  // --- The chain ---
  /** Links matched, in this order (base to tip, Eq. 3–4); each estimates its parent joint,
      which must be a revolute (or continuous) joint of q. Default link_1..link_6 = joint_1..6. */
  std::vector<std::string> links = {"link_1", "link_2", "link_3", "link_4", "link_5", "link_6"};
  /** Base-to-tip sweeps per Update. The paper ran one per camera frame. @pre >= 1 */
  int sweeps_per_update = 1;
  /** Clamp each joint to its URDF limits after its update (not in the paper; harmless). */
  bool clamp_to_limits = true;

  // --- Link model clouds (pcl_mesh2pcd in the paper: views fused on a voxel grid) ---
  /** Model point spacing, m (the paper gives none; this matches the observed voxel). @pre > 0 */
  double model_resolution_m = 0.004;
  /** View directions for the model sampling (icosphere subdivisions, 0..4). */
  int model_view_subdivisions = 1;

  // --- The observed cloud ---
  /** Every pixel (stride 1): at 1.5 m an R200 pixel (f = 424 px) covers 3.5 mm, already more
      than the 3 mm gate, so thinning the cloud would starve the correspondences. */
  BackProjectionConfig back_projection = DefaultBackProjection();
  /** Preprocessing: 2 mm voxels (below the R200's spacing at 1.5 m: bounds the density of near
      surfaces only), outlier removal on, MLS off (the paper found it did not help with R200
      data), normals off (point-to-point ICP does not use them). */
  CloudFilterConfig filter = DefaultFilter();
  /** Per-link crop, m: when > 0, each link is matched only against the observed points inside
      its model's bounding box (link frame, at the current estimate) grown by this margin. 0
      (default, the paper): every link against the whole robot cloud, so points of a neighbouring
      link within the gate can pull it. @pre >= 0 */
  double crop_margin_m = 0;

  // --- Data checks (results, never exceptions) ---
  /** Fewer observed points after preprocessing: no_observation. @pre >= 1 */
  int min_points = 50;
  /** A link with fewer model points within the gate of the observed cloud at its initial pose is
      not matched (its joint is held, the link counts as not converged). PCL needs >= 3. @pre >= 3
   */
  int min_correspondences = 10;
  /** The fitness test: lost when, after the update, fewer than this fraction of all matched
      links' model points have an observed point within the gate. A perfect fit on the paper's
      rig scores about 0.18 (ideal or R200 frames): most of a model faces away from both cameras
      or is self-occluded, and the R200's 3.5 mm pixel spacing at 1.5 m leaves some visible model
      points without a partner within 3 mm. (The RMS of the gated distances is no fitness
      measure: it cannot exceed the gate and is about 2.2 mm even at the true pose.)
      @pre in [0, 1] */
  double lost_min_inlier_fraction = 0.05;

  /// Throws std::invalid_argument naming the field ("paper.max_correspondence_distance_m:
  /// expected > 0, got 0"); validates the nested configs too.
  void ValidateOrThrow() const;

  static BackProjectionConfig DefaultBackProjection() {
    BackProjectionConfig c;
    c.pixel_stride = 1;
    return c;
  }
  static CloudFilterConfig DefaultFilter() {
    CloudFilterConfig c;
    c.voxel_m = 0.002;
    c.normals = false;
    return c;
  }
};

/// What happened to one link in the last Update (last sweep), for reports and tests.
struct PaperLinkMatch {
  std::string link;
  int q_index = -1;        ///< the joint it estimates
  bool matched = false;    ///< false: too few correspondences, ICP not run, joint held
  bool converged = false;  ///< ICP stopped on an epsilon (not the iteration cap, not failure)
  int iterations = 0;
  double alpha_rad = 0;  ///< Eq. (6): the twist about the joint axis applied to q
  int model_points = 0;
  int inliers = 0;        ///< model points within the gate at the final estimate
  double residual_m = 0;  ///< RMS inlier distance at the final estimate, m
};

/// The paper's per-link ICP tracker. Not thread-safe (one instance per thread); Update silences
/// PCL's console output while it runs (PCL's verbosity is process-global).
///
/// TrackResult: `converged` = every link matched and its ICP converged (stopped on an epsilon);
/// `iterations` = total ICP iterations over links and sweeps; `residual_m` = RMS distance of the
/// inlier pairs (model point to nearest observed point within the gate) over all links at the
/// final estimate; `inliers` = their number; `points` = observed points after preprocessing;
/// `q_std` = NaN for every joint: the method estimates no uncertainty (NaN = "not estimated",
/// not "unobservable"); `lost` = the inlier fraction is below lost_min_inlier_fraction (or no
/// inliers at all), in which case q is held at the estimate before the update; `no_observation` =
/// fewer than min_points observed points (empty, all-NaN, table-only or blank frames), q held. The
/// prior is ignored: the paper uses none.
class PaperIcpTracker : public Tracker {
 public:
  /// Samples the link model clouds (SampleLinkCloud, like pcl_mesh2pcd). Throws
  /// std::invalid_argument for a bad config or a link that is unknown, has no visual mesh or no
  /// revolute parent joint in q. The estimate starts at q = 0 (the paper's start pose).
  explicit PaperIcpTracker(const RobotModel& robot, PaperIcpConfig config = {});
  ~PaperIcpTracker() override;
  PaperIcpTracker(const PaperIcpTracker&) = delete;
  PaperIcpTracker& operator=(const PaperIcpTracker&) = delete;

  /// Throws std::invalid_argument when q0 has the wrong size or a non-finite value.
  void Reset(const Eigen::VectorXd& q0) override;
  TrackResult Update(const FrameSet& frames, const Prior* prior = nullptr) override;
  std::string name() const override { return "paper"; }

  const PaperIcpConfig& config() const { return config_; }
  const Eigen::VectorXd& q() const { return q_; }
  /// Per link, from the last Update that had an observation.
  const std::vector<PaperLinkMatch>& last_links() const { return last_links_; }
  /// Number of points of each matched link's model cloud (config order).
  std::vector<int> ModelPointCounts() const;

 private:
  struct Impl;
  RobotModel robot_;
  PaperIcpConfig config_;
  Eigen::VectorXd q_;
  std::vector<PaperLinkMatch> last_links_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace armsight::tracker
