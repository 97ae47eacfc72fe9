#pragma once
/// @file Camera rigs: N cameras, each a preset (intrinsics, rate, sensor model) with per-camera
/// overrides, posed in the world frame (the robot's base_link frame).

#include "sim/sensors/sensor_model.hpp"
#include "config/yaml_reader.hpp"

#include "robots/camera.hpp"

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace armsight::sim {

struct CameraConfig {
  std::string name;
  std::string preset;  ///< the CameraPreset it started from
  CameraIntrinsics intrinsics;
  double rate_hz = 30;       ///< frames per second of sim time
  double time_offset_s = 0;  ///< first frame at this sim time (cameras need not be in phase)
  SensorModel sensor;
  /// Pose of the optical frame (x right, y down, z forward) in the world frame.
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  /// Throws std::invalid_argument naming the camera and field.
  void ValidateOrThrow() const;
};

/// Parses a `cameras:` list. Each camera: name, preset, and a pose as one of
/// `position` + `look_at` (+ optional `up`, default [0, 0, 1]), `xyz` + `rpy_deg`, or
/// `T_world_camera: {xyz, quaternion_wxyz}` (as `armsight render` writes cameras.yaml); optional
/// `rate_hz`, `time_offset_s`, `intrinsics` {width, height, fx, fy, cx, cy, distortion: [k1, k2,
/// p1, p2, k3]} (any subset overrides the preset's) and `sensor` {preset, parameters...} or
/// just a sensor preset name.
std::vector<CameraConfig> RigFromYaml(const YAML::Node& cameras, const config::YamlReader& reader,
                                      const std::string& key_path = "cameras");

/// Loads a rig file: a YAML map with a `cameras:` list.
std::vector<CameraConfig> LoadRig(const std::string& path);

}  // namespace armsight::sim
