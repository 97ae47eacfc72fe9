#pragma once
/// @file A scenario's `tracker:` section: the tracker's settings (tracker/tracker_yaml.hpp) and,
/// for simulated runs only, joint encoders:
///
///   tracker:
///     method: articulated
///     articulated: {...}
///     prior: {std_deg: 0.5, bias_deg: 0.0}   # optional joint encoders (truth + bias + noise)

#include "config/yaml_reader.hpp"
#include "tracker/tracker_factory.hpp"

namespace armsight::harness {

/// Encoder readings given to the tracker as a Prior: the true angles plus a bias and seeded
/// Gaussian noise, reported to the tracker with std `std_deg`.
struct EncoderPriorConfig {
  bool enabled = false;
  double std_rad = 0.0087;  ///< 0.5 deg
  double bias_rad = 0;
};

struct TrackerSection {
  tracker::TrackerConfig config;
  EncoderPriorConfig prior;
};

/// Parses the section (absent: the defaults); errors name the file, line and key.
TrackerSection TrackerFromYaml(const YAML::Node& node, const config::YamlReader& reader);

}  // namespace armsight::harness
