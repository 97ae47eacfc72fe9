#pragma once
/// @file The environment from YAML (metres, degrees at the edge):
///
///   environment:
///     table: {enabled: true, size: [1.2, 0.8, 0.75], offset_xy: [0.1, 0]}
///     obstacles:
///       - {name: box1, shape: box, size: [0.2, 0.2, 0.3], xyz: [0.4, -0.3, 0.15],
///          rpy_deg: [0, 0, 30]}
///       - {name: post, shape: cylinder, radius: 0.03, length: 0.5, xyz: [0.5, 0.3, 0.25]}
///     occluders:
///       - name: human_arm
///         shape: capsule            # box | cylinder | capsule | sphere
///         radius: 0.045
///         length: 0.35
///         path:                     # keyframes, linearly interpolated
///           - {t: 0.0, xyz: [0.8, -0.6, 0.5], rpy_deg: [90, 0, 0]}
///           - {t: 2.0, xyz: [0.8, 0.6, 0.5], rpy_deg: [90, 0, 0]}

#include "sim/world/environment.hpp"
#include "config/yaml_reader.hpp"

namespace armsight::sim {

/// Rotation from roll, pitch, yaw in degrees (URDF order: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Quaterniond FromRpyDeg(const Eigen::Vector3d& rpy_deg);

/// The `shape` of an object map at `path` (box: size; cylinder, capsule: radius, length;
/// sphere: radius), not yet validated (Shape's own checks do that).
Shape ShapeFromYaml(const YAML::Node& node, const config::YamlReader& reader,
                    const std::string& path);

/// Throws std::runtime_error "FILE:LINE: environment.KEY: ..." for unknown keys, wrong types and
/// invalid shapes or paths.
Environment EnvironmentFromYaml(const YAML::Node& node, const config::YamlReader& reader,
                                const std::string& key_path = "environment");

}  // namespace armsight::sim
