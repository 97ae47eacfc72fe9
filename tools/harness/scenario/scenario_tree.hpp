#pragma once
/// @file The YAML document of a scenario before it is parsed: the file, merged over the scenario
/// it `extends:` (recursively; maps merge key by key, anything else is replaced), then the
/// command line's `--set key=value` overrides applied. Paths in each file (robot.path,
/// robot.tool, rig) are made absolute against that file's folder first, so an inherited path
/// still points where its own file meant; a `--set` path is relative to the scenario's folder.
/// A key set to null (`trajectory: ~`) removes what the base scenario gave it.

#include "config/yaml_reader.hpp"

#include <string>
#include <vector>

namespace armsight::harness {

struct ScenarioTree {
  YAML::Node root;            ///< the merged document
  config::YamlReader reader;  ///< names, for any node, the file (or --set) it came from
};

/// `overrides`: "key.path=value" with dotted keys and numeric list indices
/// ("trajectory.segments.1.peak_speed_deg_s=[5,5,5,5,5,0]"); the value is parsed as YAML.
/// Throws std::runtime_error for a missing or malformed file, an `extends` cycle, or an
/// override without '=' or through a non-map ("--set seed.x=1: 'seed' is not a map").
ScenarioTree LoadScenarioTree(const std::string& path,
                              const std::vector<std::string>& overrides = {});

/// Applies one "key.path=value" override to `root` (as LoadScenarioTree does for each), the
/// value registered with `reader` as its own source ("--set key=value") for messages.
void ApplyOverride(YAML::Node& root, const std::string& assignment, config::YamlReader& reader);

}  // namespace armsight::harness
