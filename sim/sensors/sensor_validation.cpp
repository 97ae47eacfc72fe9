/// @file ValidateOrThrow of the sensor parameter structs: every message names the field as the
/// scenario spells it, in its units ("structured_light.oblique_start_deg: expected in [0, 90],
/// got 100"): the ranges of sim/sensors/sensor_fields.cpp, then the rules between fields.

#include "sim/sensors/sensor_fields.hpp"

#include "config/check.hpp"

#include <cmath>
#include <string>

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

void PhysicalParams::ValidateOrThrow() const {
  const std::string prefix = "physical.";
  config::Validate(*this, PhysicalFields(), prefix);
  const config::Check c(prefix);
  c.Require(census_window_px % 2 == 1, "census_window_px", "an odd number in [3, 7]",
            census_window_px);
  c.Require(aggregation_window_px % 2 == 1, "aggregation_window_px", "an odd number in [3, 15]",
            aggregation_window_px);
  for (int i = 0; i < 3; ++i)
    c.Require(std::isfinite(emitter_position_m[i]) && std::abs(emitter_position_m[i]) <= 0.25,
              "emitter_position_m[" + std::to_string(i) + "]",
              "in [-0.25, 0.25] (inside the camera body)", emitter_position_m[i]);
  for (int i = 0; i < 3; ++i)
    c.Require(std::isfinite(tof_frequencies_hz[i]) && tof_frequencies_hz[i] > 0,
              "tof_frequencies_mhz[" + std::to_string(i) + "]", "> 0",
              tof_frequencies_hz[i] / 1e6);
  if (matcher == PhysicalMatcher::kSgbm)
    c.Require(disparities % 16 == 0, "disparities", "a multiple of 16 for matcher sgbm",
              disparities);
}

void SensorModel::ValidateOrThrow() const {
  if (physical.enabled) {
    physical.ValidateOrThrow();
    const config::Check c;
    if (type == SensorType::kStructuredLight) {
      c.Require(structured_light.exposure_s > 0, "structured_light.exposure_s",
                "> 0 with sensor.physics: true (the imagers integrate light over it)",
                structured_light.exposure_s);
      if (physical.reference_distance_m > 0)
        c.Compare("physical.reference_distance_m", physical.reference_distance_m, ">",
                  "structured_light.min_range_m", structured_light.min_range_m);
    } else if (type == SensorType::kTof) {
      c.Require(tof.phase_capture_s > 0, "tof.phase_capture_s",
                "> 0 with sensor.physics: true (the captures integrate light over it)",
                tof.phase_capture_s);
    }
  }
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

void CheckSensorFitsImage(const SensorModel& model, const CameraIntrinsics& K) {
  if (!model.physical.enabled || model.type != SensorType::kStructuredLight) return;
  const PhysicalParams& p = model.physical;
  const config::Check c("physical.");
  const int widest = std::max(std::abs(p.min_disparity_px),
                              std::abs(p.min_disparity_px + p.disparities - 1));
  c.Require(widest + p.aggregation_window_px < K.width, "disparities",
            "a search (min_disparity_px .. + disparities - 1, plus the " +
                std::to_string(p.aggregation_window_px) + " px window) narrower than the image (" +
                std::to_string(K.width) + " px)",
            p.disparities);
}

}  // namespace armsight::sim
