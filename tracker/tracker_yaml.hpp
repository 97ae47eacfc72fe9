#pragma once
/// @file A `tracker:` section: the method by name and the settings of each, with the keys of
/// tracker/tracker_fields.cpp (angles as *_deg):
///
///   tracker:
///     method: articulated            # or paper
///     articulated: {max_iterations: 8, loss: tukey, loss_scale_m: 0.02, ...}
///     paper: {max_correspondence_distance_m: 0.003, max_iterations: 100, ...}

#include "config/yaml_reader.hpp"
#include "tracker/tracker_factory.hpp"

#include <string>
#include <vector>

namespace armsight::tracker {

/// Parses and validates the section at `key_path` (absent: the defaults); errors name the file,
/// line and key ("FILE:5: tracker.articulated.max_step_deg: expected > 0, got -1"), valid keys
/// listed for an unknown one. `extra_keys`: keys of the section the caller reads itself.
TrackerConfig TrackerConfigFromYaml(const YAML::Node& node, const config::YamlReader& reader,
                                    const std::string& key_path = "tracker",
                                    const std::vector<std::string>& extra_keys = {});

}  // namespace armsight::tracker
