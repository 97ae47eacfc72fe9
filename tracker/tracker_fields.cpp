#include "tracker/tracker_fields.hpp"

namespace armsight::tracker {

using config::Range;

namespace {
const Range kPositive = Range::Above(0), kNonNegative = Range::AtLeast(0),
            kFraction = Range::Closed(0, 1);
constexpr double kMaxPoints = 1e7;  ///< more points than any camera set gives: a typo
}  // namespace

const std::vector<config::Field<BackProjectionConfig>>& BackProjectionFields() {
  using B = BackProjectionConfig;
  static const std::vector<config::Field<B>> f = {
      config::Integer("pixel_stride", &B::pixel_stride, Range::Closed(1, 16384)),
      config::Number("table_clearance_m", &B::table_clearance_m, Range::Finite()),
      config::Number("table_z_m", &B::table_z_m, Range::Finite()),
      config::Number("min_depth_m", &B::min_depth_m, kNonNegative),
      config::Number("max_depth_m", &B::max_depth_m, kPositive),
      config::Flag("smooth_depth", &B::smooth_depth),
      config::Number("smooth_depth_band_m", &B::smooth_depth_band_m, kPositive),
  };
  return f;
}

const std::vector<config::Field<CloudFilterConfig>>& CloudFilterFields() {
  using F = CloudFilterConfig;
  static const std::vector<config::Field<F>> f = {
      config::Number("voxel_m", &F::voxel_m, kNonNegative),
      config::Flag("outlier_removal", &F::outlier_removal),
      config::Number("outlier_std", &F::outlier_std, kPositive),
      config::Flag("mls", &F::mls),
      config::Number("mls_radius_m", &F::mls_radius_m, kPositive),
  };
  return f;
}

const std::vector<config::Field<ModelRefinementConfig>>& ModelRefinementFields() {
  using R = ModelRefinementConfig;
  static const std::vector<config::Field<R>> f = {
      config::Flag("refine_model", &R::enabled),
      config::Number("refine_voxel_m", &R::voxel_m, kPositive),
      config::Integer("refine_min_frames", &R::min_frames, Range::Closed(1, 100000)),
      config::Number("refine_max_point_std_m", &R::max_point_std_m, kPositive),
      config::Number("refine_max_offset_m", &R::max_offset_m, kPositive),
      config::Number("refine_match_distance_m", &R::match_distance_m, kPositive),
      config::Number("refine_accuracy_m", &R::accuracy_m, kNonNegative),
      config::Integer("refine_every", &R::every, Range::Closed(1, 100000)),
      config::Flag("refine_at_reset", &R::learn_at_reset),
  };
  return f;
}

const std::vector<config::Field<ArticulatedConfig>>& ArticulatedFields() {
  using A = ArticulatedConfig;
  static const std::vector<config::Field<A>> f = config::Concat<A>(
      {
          config::Integer("max_observed_points", &A::max_observed_points,
                          Range::Closed(1, kMaxPoints)),
          config::Flag("link_balanced_thinning", &A::link_balanced_thinning),
          config::Integer("probe_observed_points", &A::probe_observed_points,
                          Range::Closed(0, kMaxPoints)),
          config::Integer("min_observed_points", &A::min_observed_points,
                          Range::Closed(1, kMaxPoints)),
          config::Integer("threads", &A::threads, Range::Closed(1, 256)),
          config::Number("model_resolution_m", &A::model_resolution_m, kPositive),
          config::Integer("model_view_subdivisions", &A::model_view_subdivisions,
                          Range::Closed(0, 4)),
          config::Number("model_to_observation_spacing_m", &A::model_to_observation_spacing_m,
                         kPositive),
          config::Choice("search", &A::search,
                         {{"distance_field", CorrespondenceSearch::kDistanceField},
                          {"kd_tree", CorrespondenceSearch::kKdTree}}),
          config::Number("field_voxel_m", &A::field_voxel_m, kPositive),
          config::Number("max_correspondence_m", &A::max_correspondence_m, kPositive),
          config::Number("ray_partner_max_shift_m", &A::ray_partner_max_shift_m, kNonNegative),
          config::Flag("ray_partner_gradient_only", &A::ray_partner_gradient_only),
          config::Choice("loss", &A::loss,
                         {{"huber", RobustLoss::kHuber}, {"tukey", RobustLoss::kTukey}}),
          config::Number("loss_scale_m", &A::loss_scale_m, kPositive),
          config::Number("fine_loss_scale_m", &A::fine_loss_scale_m, kNonNegative),
          config::Number("occlusion_margin_m", &A::occlusion_margin_m, kNonNegative),
          config::Number("observation_to_model_weight", &A::observation_to_model_weight,
                         kNonNegative),
          config::Number("model_to_observation_weight", &A::model_to_observation_weight,
                         kNonNegative),
          config::Flag("model_to_observation_own_link", &A::model_to_observation_own_link),
          config::Integer("max_iterations", &A::max_iterations, Range::Closed(1, 10000)),
          config::Number("initial_damping", &A::initial_damping, kNonNegative),
          config::Number("damping_factor", &A::damping_factor, Range::Above(1)),
          config::Angle("max_step_deg", &A::max_step_rad, kPositive),
          config::Integer("max_step_retries", &A::max_step_retries, Range::Closed(0, 100)),
          config::Angle("step_tolerance_deg", &A::step_tolerance_rad, kPositive),
          config::Number("step_tolerance_std", &A::step_tolerance_std, kNonNegative),
          config::Number("cost_tolerance", &A::cost_tolerance, kNonNegative),
          config::Number("residual_sigma_m", &A::residual_sigma_m, kPositive),
          config::Number("prediction_weight", &A::prediction_weight, kNonNegative),
          config::Angle("process_acceleration_std_deg_s2", &A::process_acceleration_std, kPositive),
          config::Angle("still_acceleration_std_deg_s2", &A::still_acceleration_std, kNonNegative),
          config::Number("model_switch_time_s", &A::model_switch_time_s, kPositive),
          config::Angle("initial_velocity_std_deg_s", &A::initial_velocity_std, kPositive),
          config::Angle("search_step_deg", &A::search_step_rad, kNonNegative),
          config::Angle("search_min_std_deg", &A::search_min_std_rad, kPositive),
          config::Number("search_min_chi2_drop", &A::search_min_chi2_drop, kPositive),
          config::Integer("search_every", &A::search_every, Range::Closed(1, 1000)),
          config::Number("unobserved_velocity_decay_s", &A::unobserved_velocity_decay_s,
                         kNonNegative),
          config::Number("disagreement_memory_s", &A::disagreement_memory_s, kNonNegative),
          config::Angle("reset_std_deg", &A::reset_std_rad, kPositive),
          config::Number("manoeuvre_gate_sigma", &A::manoeuvre_gate_sigma, kPositive),
          config::Angle("confirm_step_deg", &A::confirm_step_rad, Range::Closed(0, 90)),
          config::Angle("confirm_min_std_deg", &A::confirm_min_std_rad, kNonNegative),
          config::Number("measurement_std_scale", &A::measurement_std_scale, kPositive),
          config::Number("max_extrapolation_s", &A::max_extrapolation_s, kNonNegative),
          config::Number("prior_weight_scale", &A::prior_weight_scale, kNonNegative),
          config::Number("min_inlier_fraction", &A::min_inlier_fraction, kFraction),
          config::Number("min_model_match_fraction", &A::min_model_match_fraction, kFraction),
          config::Number("min_occluded_inlier_fraction", &A::min_occluded_inlier_fraction,
                         kFraction),
          config::Number("min_occluded_model_match_fraction", &A::min_occluded_model_match_fraction,
                         kFraction),
          config::Number("max_residual_m", &A::max_residual_m, kNonNegative),
          config::Number("max_residual_sigmas", &A::max_residual_sigmas, kPositive),
          config::Number("model_accuracy_m", &A::model_accuracy_m, kNonNegative),
          config::Number("model_error_length_m", &A::model_error_length_m, kPositive),
          config::Flag("try_wrist_flips", &A::try_wrist_flips),
          config::Angle("unobservable_std_deg", &A::unobservable_std_rad, kPositive),
          config::Integer("recovery_iterations", &A::recovery_iterations, Range::Closed(1, 10000)),
      },
      config::Concat(config::Nested(&A::back_projection, BackProjectionFields()),
                     config::Nested(&A::refine, ModelRefinementFields())));
  return f;
}

const std::vector<config::Field<PaperIcpConfig>>& PaperIcpFields() {
  using P = PaperIcpConfig;
  static const std::vector<config::Field<P>> f = config::Concat(
      config::Concat<P>(
          {
              config::Number("max_correspondence_distance_m", &P::max_correspondence_distance_m,
                             kPositive),
              config::Integer("max_iterations", &P::max_iterations, Range::Closed(1, 100000)),
              config::Number("transformation_epsilon", &P::transformation_epsilon, kNonNegative),
              config::Number("euclidean_fitness_epsilon", &P::euclidean_fitness_epsilon,
                             kNonNegative),
              config::Integer("sweeps_per_update", &P::sweeps_per_update, Range::Closed(1, 1000)),
              config::Flag("clamp_to_limits", &P::clamp_to_limits),
              config::Number("model_resolution_m", &P::model_resolution_m, kPositive),
              config::Integer("model_view_subdivisions", &P::model_view_subdivisions,
                              Range::Closed(0, 4)),
              config::Number("crop_margin_m", &P::crop_margin_m, kNonNegative),
              config::Integer("min_points", &P::min_points, Range::Closed(1, kMaxPoints)),
              config::Integer("min_correspondences", &P::min_correspondences,
                              Range::Closed(3, kMaxPoints)),
              config::Number("lost_min_inlier_fraction", &P::lost_min_inlier_fraction, kFraction),
              config::TextList("links", &P::links, 1),
          },
          config::Nested(&P::filter, CloudFilterFields())),
      config::Nested(&P::back_projection, BackProjectionFields()));
  return f;
}

}  // namespace armsight::tracker
