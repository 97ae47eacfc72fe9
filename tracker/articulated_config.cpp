#include "tracker/articulated_config.hpp"

#include "tracker/tracker_fields.hpp"

namespace armsight::tracker {

void ArticulatedConfig::ValidateOrThrow() const {
  const std::string prefix = "articulated.";
  config::Validate(*this, ArticulatedFields(), prefix);
  back_projection.ValidateOrThrow(prefix);
  config::Check(prefix).Compare("model_to_observation_spacing_m", model_to_observation_spacing_m,
                                ">=", "model_resolution_m", model_resolution_m);
}

}  // namespace armsight::tracker
