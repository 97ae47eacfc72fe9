/// @file ValidateOrThrow of the sensor parameter structs: every message names the field as the
/// scenario spells it, in its units ("structured_light.oblique_start_deg: expected in [0, 90],
/// got 100"): the ranges of sim/sensors/sensor_fields.cpp, then the rules between fields.

#include "sim/sensors/sensor_fields.hpp"

#include "config/check.hpp"

namespace armsight::sim {

void StructuredLightParams::ValidateOrThrow() const {
  const std::string prefix = "structured_light.";
  config::Validate(*this, StructuredLightFields(), prefix);
  const config::Check c(prefix);
  c.Compare("max_range_m", max_range_m, ">", "min_range_m", min_range_m);
  c.Require(edge_window_px % 2 == 1, "edge_window_px", "an odd number >= 3", edge_window_px);
  c.Compare("oblique_full_deg", oblique_full_rad, ">", "oblique_start_deg", oblique_start_rad,
            config::kDegree);
  c.Compare("albedo_no_drop", albedo_no_drop, ">=", "albedo_full_drop", albedo_full_drop);
}

void TofParams::ValidateOrThrow() const {
  const std::string prefix = "tof.";
  config::Validate(*this, TofFields(), prefix);
  const config::Check c(prefix);
  c.Compare("unwrap_frequency_hz", unwrap_frequency_hz, "<=", "modulation_frequency_hz",
            modulation_frequency_hz);
  c.Compare("max_amplitude", max_amplitude, ">", "min_amplitude", min_amplitude);
  c.Compare("max_range_m", max_range_m, ">", "min_range_m", min_range_m);
}

void SensorModel::ValidateOrThrow() const {
  switch (type) {
    case SensorType::kIdeal:
      return;
    case SensorType::kStructuredLight:
      structured_light.ValidateOrThrow();
      return;
    case SensorType::kTof:
      tof.ValidateOrThrow();
      return;
  }
  config::Check().Fail("sensor.type", "ideal, structured_light or tof", static_cast<int>(type));
}

}  // namespace armsight::sim
