#include "tracker/articulated_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace armsight::tracker {

namespace {

template <typename T>
void Require(bool ok, const char* field, const char* expected, T got) {
  if (ok) return;
  std::ostringstream s;
  s << "articulated." << field << ": expected " << expected << ", got " << got;
  throw std::invalid_argument(s.str());
}

bool Positive(double v) { return std::isfinite(v) && v > 0; }
bool NonNegative(double v) { return std::isfinite(v) && v >= 0; }

}  // namespace

void ArticulatedConfig::ValidateOrThrow() const {
  back_projection.ValidateOrThrow();
  Require(max_observed_points >= 1, "max_observed_points", ">= 1", max_observed_points);
  Require(min_observed_points >= 1, "min_observed_points", ">= 1", min_observed_points);
  Require(Positive(model_resolution_m), "model_resolution_m", "> 0", model_resolution_m);
  Require(model_view_subdivisions >= 0 && model_view_subdivisions <= 4, "model_view_subdivisions",
          "0..4", model_view_subdivisions);
  Require(std::isfinite(model_to_observation_spacing_m) &&
              model_to_observation_spacing_m >= model_resolution_m,
          "model_to_observation_spacing_m", ">= model_resolution_m", model_to_observation_spacing_m);
  Require(Positive(field_voxel_m), "field_voxel_m", "> 0", field_voxel_m);
  Require(Positive(max_correspondence_m), "max_correspondence_m", "> 0", max_correspondence_m);
  Require(Positive(loss_scale_m), "loss_scale_m", "> 0", loss_scale_m);
  Require(NonNegative(occlusion_margin_m), "occlusion_margin_m", ">= 0", occlusion_margin_m);
  Require(NonNegative(observation_to_model_weight), "observation_to_model_weight", ">= 0",
          observation_to_model_weight);
  Require(NonNegative(model_to_observation_weight), "model_to_observation_weight", ">= 0",
          model_to_observation_weight);
  Require(max_iterations >= 1, "max_iterations", ">= 1", max_iterations);
  Require(NonNegative(initial_damping), "initial_damping", ">= 0", initial_damping);
  Require(std::isfinite(damping_factor) && damping_factor > 1, "damping_factor", "> 1", damping_factor);
  Require(Positive(max_step_rad), "max_step_rad", "> 0", max_step_rad);
  Require(max_step_retries >= 0, "max_step_retries", ">= 0", max_step_retries);
  Require(Positive(step_tolerance_rad), "step_tolerance_rad", "> 0", step_tolerance_rad);
  Require(NonNegative(cost_tolerance), "cost_tolerance", ">= 0", cost_tolerance);
  Require(Positive(residual_sigma_m), "residual_sigma_m", "> 0", residual_sigma_m);
  Require(NonNegative(prediction_weight), "prediction_weight", ">= 0", prediction_weight);
  Require(min_occluded_inlier_fraction >= 0 && min_occluded_inlier_fraction <= 1, "min_occluded_inlier_fraction", "in [0, 1]", min_occluded_inlier_fraction);
  Require(min_occluded_model_match_fraction >= 0 && min_occluded_model_match_fraction <= 1, "min_occluded_model_match_fraction", "in [0, 1]", min_occluded_model_match_fraction);
  Require(min_model_match_fraction >= 0 && min_model_match_fraction <= 1, "min_model_match_fraction", "in [0, 1]", min_model_match_fraction);
  Require(unobservable_std_rad > 0, "unobservable_std_rad", "> 0", unobservable_std_rad);
  Require(Positive(process_acceleration_std), "process_acceleration_std", "> 0", process_acceleration_std);
  Require(Positive(initial_velocity_std), "initial_velocity_std", "> 0", initial_velocity_std);
  Require(manoeuvre_gate_sigma > 0, "manoeuvre_gate_sigma", "> 0", manoeuvre_gate_sigma);
  Require(confirm_step_rad >= 0 && std::isfinite(confirm_step_rad), "confirm_step_rad", ">= 0", confirm_step_rad);
  Require(confirm_min_std_rad >= 0, "confirm_min_std_rad", ">= 0", confirm_min_std_rad);
  Require(Positive(reset_std_rad), "reset_std_rad", "> 0", reset_std_rad);
  Require(Positive(measurement_std_scale), "measurement_std_scale", "> 0", measurement_std_scale);
  Require(NonNegative(max_extrapolation_s), "max_extrapolation_s", ">= 0", max_extrapolation_s);
  Require(NonNegative(prior_weight_scale), "prior_weight_scale", ">= 0", prior_weight_scale);
  Require(std::isfinite(min_inlier_fraction) && min_inlier_fraction >= 0 && min_inlier_fraction <= 1,
          "min_inlier_fraction", "0..1", min_inlier_fraction);
  Require(Positive(max_residual_m), "max_residual_m", "> 0", max_residual_m);
  Require(recovery_iterations >= 1, "recovery_iterations", ">= 1", recovery_iterations);
}

}  // namespace armsight::tracker
