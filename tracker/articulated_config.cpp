#include "tracker/articulated_config.hpp"

#include "tracker/tracker_fields.hpp"

#include <cmath>

namespace armsight::tracker {

double ArticulatedConfig::MaxResidual() const {
  return max_residual_m > 0 ? max_residual_m
                            : max_residual_sigmas * std::hypot(residual_sigma_m, model_accuracy_m);
}

void ArticulatedConfig::ValidateOrThrow() const {
  const std::string prefix = "articulated.";
  config::Validate(*this, ArticulatedFields(), prefix);
  back_projection.ValidateOrThrow(prefix);
  config::Check(prefix).Compare("model_to_observation_spacing_m", model_to_observation_spacing_m,
                                ">=", "model_resolution_m", model_resolution_m);
}

}  // namespace armsight::tracker
