#pragma once
/// @file Reading and writing a Trajectory as YAML. Angles are in degrees in the file, radians
/// inside:
///
///   start_deg: [0, 0, 0, 0, 0, 0]
///   segments:
///     - {type: move, to_deg: [30, 20, -10, 0, 45, 0], speed_deg_s: 90, accel_deg_s2: 360}
///     - {type: sine, amplitude_deg: [20, 10, 0, 0, 0, 0],
///        peak_speed_deg_s: [90, 45, 0, 0, 0, 0], duration_s: 4, ramp_s: 0.5}
///     - {type: hold, duration_s: 1}
///
/// Keys per segment type (others are errors):
///   move: to_deg (required), speed_deg_s, accel_deg_s2 (optional; a number for all joints or a
///         list with one per joint; defaults as in MoveSegment)
///   sine: amplitude_deg, peak_speed_deg_s (lists, one per joint), duration_s (required),
///         ramp_s (optional, default kDefaultSineRamp)
///   hold: duration_s (required)
/// start_deg and a non-empty segments list are required.
/// The caller includes <yaml-cpp/yaml.h>.

#include "robots/robot_model.hpp"
#include "sim/world/trajectory.hpp"

#include <string>

namespace YAML {
class Node;
}
namespace armsight::config {
class YamlReader;
}

namespace armsight::sim {

/// Builds a Trajectory from `node` (the value of a scenario's `trajectory` key). Throws
/// std::runtime_error "FILE:LINE: trajectory.KEY...: WHAT" for an unknown key (listing the valid
/// ones), a value of the wrong type, a missing key, an unknown segment type, and for everything
/// the Trajectory constructor rejects (then naming the YAML key of the offending value), e.g.
/// "scene.yaml:7: trajectory.segments[1].amplitude_deg: expected 6 values, got 5".
/// LINE is yaml-cpp's Mark().line + 1 of the offending node; `file` is only used in messages.
Trajectory TrajectoryFromYaml(const YAML::Node& node, const RobotModel& robot,
                              const std::string& file);
/// The same, with `reader` naming each node's file (a scenario merged from several) and the
/// section at `key_path`.
Trajectory TrajectoryFromYaml(const YAML::Node& node, const RobotModel& robot,
                              const config::YamlReader& reader,
                              const std::string& key_path = "trajectory");

/// The YAML form of a trajectory (its start and segments as given, in degrees), such that
/// TrajectoryFromYaml of it gives the same motion (to rounding of the degree conversion).
/// Caps left at their defaults are left out.
YAML::Node TrajectoryToYaml(const Trajectory& trajectory);

}  // namespace armsight::sim
