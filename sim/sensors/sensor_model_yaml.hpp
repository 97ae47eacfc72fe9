#pragma once
/// @file Sensor models from YAML, per camera: a preset plus any parameter overridden
/// (names as in sim/sensors/sensor_model.hpp; angles `*_rad` are given as `*_deg`):
///
///   sensor:
///     preset: realsense_r200
///     structured_light: {exposure_samples: 1, disparity_sigma_px: 0.1, oblique_start_deg: 50}
///     # or, for ToF presets:  tof: {systematic_offset_m: 0.004, multipath_gain: 0.5}
///     physics: true          # the physical path (sim/sensors/physical_params.hpp)
///     physical: {dots: 30000, matcher: sgbm, ambient_e_per_ms: 40}

#include "sim/sensors/sensor_model.hpp"
#include "config/yaml_reader.hpp"

namespace armsight::sim {

/// Starts from `fallback` (or from `preset` when given) and applies the overrides; validates.
SensorModel SensorModelFromYaml(const YAML::Node& node, const config::YamlReader& reader,
                                const std::string& key_path, const SensorModel& fallback);

/// The keys of `physical:`.
std::vector<std::string> PhysicalParameterNames();

/// The YAML keys settable for a sensor type.
std::vector<std::string> SensorParameterNames(SensorType type);

}  // namespace armsight::sim
