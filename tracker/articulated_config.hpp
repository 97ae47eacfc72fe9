#pragma once
/// @file Settings of the articulated tracker (articulated_tracker.hpp): joint-space
/// Levenberg–Marquardt on point-to-plane residuals in both directions. SI units throughout.

#include "tracker/back_projection.hpp"

namespace armsight::tracker {

/// How an observed point finds its nearest model point (measured in tracker_benchmark.cpp).
enum class CorrespondenceSearch {
  kDistanceField,  ///< per-link voxel grid of the nearest model point, O(1) lookups (default)
  kKdTree,         ///< per-link nanoflann k-d tree in the link frame (exact nearest point)
};

/// Robust loss ρ(r) on the point-to-plane residuals, applied by IRLS weights w(r) = ρ'(r)/r.
enum class RobustLoss {
  kHuber,  ///< w = 1 for |r| <= s, s/|r| beyond
  kTukey,  ///< w = (1 - (r/s)²)² for |r| < s, 0 beyond
};

/// Online refinement of the link models from the data (model_refinement.hpp; YAML keys refine_*:
/// refine_model for `enabled`, refine_voxel_m, ...): where the model
/// and the robot differ (another CAD revision, a cable, a simplified mesh), the surface the
/// cameras see at well-known poses replaces the model's. SI units.
struct ModelRefinementConfig {
  /** On (the default) it runs whenever the model is said to be inexact (model_accuracy_m > 0). */
  bool enabled = true;
  /** The refined surface's cells (link frame), m. @pre > 0 */
  double voxel_m = 0.005;
  /** A cell becomes model surface once points fell into it in this many frames. @pre >= 1 */
  int min_frames = 3;
  /** An observed point is learned only where the pose (the reported joint std, through the
      chain) puts its link's surface to this, m; the model is judged where to half max_offset_m.
      @pre > 0 */
  double max_point_std_m = 0.0005;
  /** A model cell the cameras judge is dropped when its data sits further than this on average
      (signed, along its normal: a surface the model has in the wrong place), m. @pre > 0 */
  double max_offset_m = 0.004;
  /** Or when, judged in at least min_frames frames, it found no data within this distance in
      most (a surface the robot does not have), m. @pre > 0 */
  double match_distance_m = 0.015;
  /** How well a learned cell sits on the robot's surface, m: its std in the fit's model term
      (LinkModel::accuracy_m; the cell size and the depth noise of the frames it was learned
      from). @pre >= 0 */
  double accuracy_m = 0.001;
  /** The models are rebuilt from the cells on every n-th frame learned from. @pre >= 1 */
  int every = 5;
  /** The first frame after Reset is taken to show the robot at Reset's q0 (the start pose the
      run or the controller gives), and is learned from at q0 before the fit, when the data
      agrees with q0 (the fit's checks pass there). */
  bool learn_at_reset = true;
};

struct ArticulatedConfig {
  // --- observations ---------------------------------------------------------------------------
  /** Depth frames to world points (pixel stride, workspace crop, table removal). Default: every
      pixel (stride 1), thinned below to max_observed_points; the wrist needs the points. */
  BackProjectionConfig back_projection = [] {
    BackProjectionConfig c;
    c.pixel_stride = 1;
    return c;
  }();
  /** At most this many observed points enter the solve (uniformly thinned beyond), bounding the
      time per update. @pre >= 1 */
  int max_observed_points = 8000;
  /** Thin per link instead of uniformly (Observation::ThinBalanced): each point is grouped by
      the smallest link box, posed at the motion prediction, that holds it, and every link gets
      an equal share of max_observed_points; the points no box holds keep their proportional
      share. The wrist's few points are then all kept. Off by default: it lowers the wrist's
      std more than its error where the wrist is seen only past the robot's body (2 of 60
      frames confidently wrong in tests/tracker/honesty_test.cpp's hidden wrist, 0 without),
      and it made fast_motion's joint 5 less even over seeds (docs/performance.md). */
  bool link_balanced_thinning = false;
  /** The confirmation probes (ArticulatedTracker::Confirm) use every s-th observed and
      model→observation point, each pair weighted by s, s = max(1, floor(N / probe_observed_points))
      for N observed points (0: every point). Half the points halve the probes' price; a quarter
      made the cost's profile so jittery that a ±5° probe came out below the fit on half the
      frames, and each such probe costs a second fit (docs/performance.md). The scan of a lost
      joint (Search) is rare and uses every point. @pre >= 0 */
  int probe_observed_points = 4000;
  /** Fewer observed points than this: `no_observation`, the estimate is held. @pre >= 1 */
  int min_observed_points = 50;
  /** Threads of one update, counting the caller's: the association, the residuals, the probes
      and the back-projection run in chunks on them (and the link models are built on them). The
     estimate is the same, bit for bit, for every count (the chunks' parts are combined in point
     order). 1 (the default) starts none: an update stays on one core, and `armsight sweep --jobs N`
     runs N updates side by side (docs/performance.md, "The tracker on more threads"). @pre 1..256
   */
  int threads = 1;

  // --- link models ----------------------------------------------------------------------------
  /** Point spacing of the link models (SampleLinkCloud resolution), m. @pre > 0 */
  double model_resolution_m = 0.004;
  /** SampleLinkCloud view directions: icosphere subdivisions. @pre 0..4 */
  int model_view_subdivisions = 1;
  /** Spacing of the model points used for model→observation residuals (a voxel thinning of the
      link model), m. @pre >= model_resolution_m */
  double model_to_observation_spacing_m = 0.010;
  /** Nearest-model-point search for observation→model correspondences. */
  CorrespondenceSearch search = CorrespondenceSearch::kDistanceField;
  /** Voxel size of the per-link distance fields, m. @pre > 0 */
  double field_voxel_m = 0.003;

  // --- correspondences and loss ---------------------------------------------------------------
  /** Pairs further apart than this (Euclidean, m) are outliers; also the distance field's margin
      around each link. @pre > 0 */
  double max_correspondence_m = 0.03;
  /** The partner along the camera ray (detail::RayPartner) of an observation→model pair: the
      model point nearest where the plane of the point's nearest model point crosses the point's
      ray, when that is at most this far along the ray, m (0: the nearest model point only).
      Depth noise moves an observed point along its ray and its nearest model point across the
      surface with it; the ray partner stays put, to first order (docs/performance.md, "Joint
      4's bias"). @pre >= 0 */
  double ray_partner_max_shift_m = 0.01;
  /** true (the default): the ray partner gives only the residual's gradient (its normal and
      lever arm), so the step's direction does not correlate with the noise; the residual, the
      cost and the probes stay the nearest model point's. Joint 4 at the still home pose:
      0.48° → 0.31°; every bundled scenario's mean error falls or stays, but the first second
      of the Kinect v2 rig leaving home (joint 5 barely seen) gets worse, joint 5 0.76° → 0.93°;
      an update costs 15-21 % more (docs/performance.md). false: the ray
      partner is the pair's model point in the cost too, which flattens the cost away from the
      truth (a partner moved further than the noise reaches is the pose's error, and it pulls
      less than the nearest point). */
  bool ray_partner_gradient_only = true;
  /** Tukey by default: on 30 R200 frames of the paper's rig it halves the joint-4 bias of Huber
      at 8 mm (0.24 vs 0.34 deg RMS; points of a neighbouring link or of the table's edge stop
      pulling once they are 2 cm off). */
  RobustLoss loss = RobustLoss::kTukey;
  /** Scale s of the robust loss, m. @pre > 0 */
  double loss_scale_m = 0.02;
  /** A second, narrower loss scale, m (0: none, the default): each fit, made with loss_scale_m,
      is continued with this scale, and the scan and the confirmation probes use it. The wide
      scale keeps a fast joint in its basin; the narrow one lets the points a depth artefact
      moved more than a centimetre stop pulling (the Kinect v2's phase captures mixed by a
      moving wrist: docs/journal/performance.md, "Session 33"). @pre >= 0 */
  double fine_loss_scale_m = 0.0;
  /** A model point counts as hidden from a camera whose depth at its pixel is this much nearer
      than the point, m (occluded by another link or an object; a neighbouring link's surface
      nearer than this is told apart by model_to_observation_own_link). @pre >= 0 */
  double occlusion_margin_m = 0.02;
  /** Weight of each observation→model residual (observed point to the posed model). @pre >= 0 */
  double observation_to_model_weight = 1.0;
  /** Weight of each model→observation residual (visible model point to the nearest observed
      point): pulls the model onto data it misses. @pre >= 0 */
  double model_to_observation_weight = 1.0;
  /** A visible model point is paired with the observed point at its pixel only when that point
      lies nearer this link's model than any other's (detail::NearerAnotherLink): a point hidden
      a few mm behind a neighbouring link, within occlusion_margin_m, is otherwise pulled onto
      that link's surface (ABB's CAD wrist inside its fork: docs/performance.md, "The CAD
      robot's cost"). */
  bool model_to_observation_own_link = true;

  // --- Levenberg–Marquardt --------------------------------------------------------------------
  /** Iterations per update (each re-associates). @pre >= 1 */
  int max_iterations = 8;
  /** Initial damping λ of (H + λ diag(H) + μ I) δq = -g. @pre >= 0 */
  double initial_damping = 1e-3;
  /** Step rejected: λ *= this; accepted: λ /= this. @pre > 1 */
  double damping_factor = 4.0;
  /** Trust region: a step whose largest joint change exceeds this is scaled down to it, rad
      (keeps far starts from swinging the wrist onto wrong pairs). @pre > 0 */
  double max_step_rad = 0.05;
  /** Step retries per iteration before giving up on it. @pre >= 0 */
  int max_step_retries = 3;
  /** Stop when every |δq| is below this, rad. @pre > 0 */
  double step_tolerance_rad = 2e-4;
  /** Or when every |δq_j| is below this fraction of joint j's std (sqrt of (H⁻¹)_jj, the normal
      equations' with the assumed residual_sigma_m). Re-associated, the fit closes about half its
      remaining distance per iteration and then jitters by a few tenths of a std as points change
      partners; what a stop at 0.2 std leaves is the size of that jitter, and the iterations after
      it were about two of 5.5 per update (docs/performance.md, "Where the fit stops").
      0: the absolute tolerance alone. @pre >= 0 */
  double step_tolerance_std = 0.2;
  /** Or when the cost decreased by less than this fraction. @pre >= 0 */
  double cost_tolerance = 1e-9;
  /** Expected std of one residual, m: sets the data term 1/σ² against prior information 1/std²
      (and the absolute damping floor). @pre > 0 */
  double residual_sigma_m = 0.005;
  /** A joint whose own information (the diagonal of the data and prior terms) gives a std above
      this is not moved by the fit (held at the prediction), rad: joint 6 of a bare flange, a
      joint whose links are all occluded. Without it the solver lets such a joint wander along
      the nullspace (coupled to joint 4 near the wrist singularity). @pre > 0 */
  double unobservable_std_rad = 0.1;
  /** Weak pull towards the motion prediction (1/rad², same units as a prior's 1/std²), so that
      a joint the data cannot fix stays put instead of drifting. @pre >= 0 */
  double prediction_weight = 1.0;

  // --- motion model and prior -----------------------------------------------------------------
  /** Temporal fusion (joint_filter.hpp): white-noise acceleration of the constant-velocity model,
      rad/s² (1500°/s²). Smaller smooths more and lags more under acceleration: a joint swinging
      at 90°/s accelerates at ~280°/s², at 250°/s at ~1700°/s², and a filter whose velocity lags
      that predicts each next start (and, in realtime, the published estimate) behind the joint.
      The still model below keeps the smoothing of a joint at rest (docs/performance.md,
      "Session 32"). @pre > 0 */
  double process_acceleration_std = 1500.0 * 3.14159265358979323846 / 180;
  /** The filter's second, still model (JointFilter::set_still_model): its white-noise
      acceleration, rad/s² (60°/s²; 0: one model), and the mean time each model lasts, s. A joint
      at rest or moving steadily is averaged over many frames; one that accelerates hands over to
      the agile model above within a frame or two. With the moving model at 172°/s² (the default
      before session 32) it gained little; with a moving model agile enough for fast joints it is
      what keeps a still scene as smooth as before. @pre >= 0, > 0 */
  double still_acceleration_std = 60.0 * 3.14159265358979323846 / 180;
  double model_switch_time_s = 0.5;
  /** A joint the data cannot fix (held by the fit) gets no measurement: the filter predicts
      it, its std grows, and its velocity decays with this time constant, s (0: never; see
      JointFilter::set_unobserved_velocity_decay). @pre >= 0 */
  double unobserved_velocity_decay_s = 0.2;
  /** How long a joint's reported std remembers the recent frames' (up to unobservable_std), s:
      the time constant of its decay (0: not at all). A joint whose fits alternate between a
      well-pinned basin and a flat one (a wrist seen past the robot's own body) does not report
      the pinned frame's std for a fit that may sit in the wrong basin. @pre >= 0 */
  double disagreement_memory_s = 0.1;
  /** Velocity uncertainty after a Reset or a recovery, rad/s. @pre > 0 */
  double initial_velocity_std = 3.0;
  /** The filter's innovation gate, in standard deviations: a fit further than this from the
      prediction restarts the joint's filter from the fit (a manoeuvre; see joint_filter.hpp).
      @pre > 0 */
  double manoeuvre_gate_sigma = 4.0;
  /** Confirmation of a fit and its profile std (ArticulatedTracker::Confirm): the step of the
      probes (at ±1, 2, 3 steps) along each joint, rad (0: no probes and no profile std), and
      the std below which a joint is not probed. */
  double confirm_step_rad = 5.0 * 3.14159265358979323846 / 180;
  double confirm_min_std_rad = 0.3 * 3.14159265358979323846 / 180;
  /** Re-acquisition of a joint the data has lost hold of (ArticulatedTracker::Search): a joint
      that was once well seen (std below half search_min_std_rad) and whose fit's std is now above
      search_min_std_rad is scanned over its whole range at this step, rad (0: never), the
      others held (at most as far from where it was last seen well as its speed limit allows
      since); the best scan point, when its cost is clearly lower (a χ² drop of
      search_min_chi2_drop), starts a new fit, which replaces the old one when it passes and
      is better by as much. A joint is scanned on every search_every-th frame only (the scan costs
      range/step cost evaluations). A wrist hidden behind its own housing for a while and then
      seen again (a fast joint 5) is so found again instead of being left where it was lost.
      @pre >= 0, > 0, > 0, >= 1 */
  double search_step_rad = 10.0 * 3.14159265358979323846 / 180;
  double search_min_std_rad = 3.0 * 3.14159265358979323846 / 180;
  double search_min_chi2_drop = 25.0;
  int search_every = 3;
  /** Uncertainty of Reset's q0, rad. @pre > 0 */
  double reset_std_rad = 0.02;
  /** Multiplies each fit's std (information matrix and profile) before fusion and in the
      reported std: > 1 because the sensor noise is spatially correlated, so that summing the
      points as independent is optimistic. @pre > 0 */
  double measurement_std_scale = 1.5;
  /** No prediction across gaps (no usable frame) longer than this: the filter restarts, s; a
      robot unseen for longer than this also raises `lost`. @pre >= 0 */
  double max_extrapolation_s = 0.25;
  /** Multiplies the prior's information 1/std² (0 ignores priors). @pre >= 0 */
  double prior_weight_scale = 1.0;

  // --- lost detection and recovery ------------------------------------------------------------
  /** The fit passes when at least this fraction of observed points are inliers at the solution
      and min_model_match_fraction of the model points a camera can judge have data where they
      are (SolveResult::model_match_fraction). On the paper's rig: true pose 0.88 / 0.997; with
      a forearm in front of one camera 0.74 / 0.998; 5 deg off 0.87 / 0.93; 60 deg off
      0.41 / 0.52. @pre 0..1 */
  double min_inlier_fraction = 0.75;
  double min_model_match_fraction = 0.8;  ///< @pre 0..1
  /** Or, with fewer inliers (something that is not the robot adds points), when the inlier
      fraction is at least this and the model matches almost everywhere it is seen. @pre 0..1 */
  double min_occluded_inlier_fraction = 0.3;
  double min_occluded_model_match_fraction = 0.97;  ///< @pre 0..1
  /** Lost when the RMS of the inlier residuals exceeds this, m (0, the default: max_residual_sigmas
      residual stds, MaxResidual()). @pre >= 0 */
  double max_residual_m = 0;
  /** The residual gate in stds of one residual, the sensor's (residual_sigma_m) and the
      model's (model_accuracy_m) in quadrature: 2 x 5 mm = 10 mm for an exact model. @pre > 0 */
  double max_residual_sigmas = 2;
  /** On a failed check, also try the wrist flip (q4 ± π, -q5, q6 ± π) of each start. */
  bool try_wrist_flips = true;
  /** Iterations per recovery hypothesis. @pre >= 1 */
  int recovery_iterations = 30;

  // --- the model's accuracy ---------------------------------------------------------------------
  /** How well the link models match the robot's surface, m: "my model is good to about N mm"
      (0: exactly, as when the tracker holds the very meshes the simulator renders). Above 0 it
      widens the residual gate (MaxResidual), enters the fit's std (SolveResult::q_std_model)
      and starts the model's refinement from the data (refine, on by default). @pre >= 0 */
  double model_accuracy_m = 0;
  /** The length over which the model's shape error is alike, m: the fit's model term treats
      each patch of this size on a link as misplaced as a whole, independently of the others (a
      missing fillet, a face a few mm out; the whole link for a link that is shifted).
      @pre > 0 */
  double model_error_length_m = 0.05;
  ModelRefinementConfig refine;

  /// Refinement runs: refine.enabled and model_accuracy_m > 0.
  bool Refines() const { return refine.enabled && model_accuracy_m > 0; }
  /// The residual gate, m: max_residual_m, or when that is 0, max_residual_sigmas x
  /// sqrt(residual_sigma_m² + model_accuracy_m²).
  double MaxResidual() const;

  /// Throws config::ConfigError naming the field as the YAML spells it, in its units
  /// ("articulated.max_step_deg: expected > 0, got -1"; tracker/tracker_fields.cpp).
  void ValidateOrThrow() const;
};

}  // namespace armsight::tracker
