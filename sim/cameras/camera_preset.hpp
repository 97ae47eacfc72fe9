#pragma once
/// @file Camera presets: the depth stream's intrinsics, frame rate and sensor model of real
/// cameras.

#include "robots/camera.hpp"

#include <string>
#include <vector>

namespace armsight::sim {

struct CameraPreset {
  std::string name;
  CameraIntrinsics intrinsics;
  double rate_hz = 30;
  std::string sensor_preset;  ///< the SensorPreset() name of its depth model
};

/// "realsense_r200", "realsense_d435", "kinect_v1", "kinect_v2", "azure_kinect_nfov", "ideal_vga".
/// Throws std::invalid_argument listing the names for an unknown one.
CameraPreset GetCameraPreset(const std::string& name);
std::vector<std::string> CameraPresetNames();

}  // namespace armsight::sim
