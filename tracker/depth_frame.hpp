#pragma once
/// @file What a tracker receives: depth frames of calibrated cameras. Real cameras (OpenNI2,
/// recordings) and the simulator both produce these; the tracker never sees ground truth.

#include "robots/camera.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace armsight::tracker {

/// A 16-bit depth sample in `metres_per_unit` (1e-3: millimetres, 1e-4: 100 µm) as metres; 0
/// stays 0 (invalid). The one conversion every source of 16-bit depth uses (PNGs, OpenNI2
/// devices, recordings), so that the same samples give bit-identical frames whatever their route.
inline float DepthSampleToMetres(std::uint16_t sample, double metres_per_unit) {
  return static_cast<float>(sample * metres_per_unit);
}

struct DepthFrame {
  std::string camera;
  double time = 0;  ///< s
  CameraIntrinsics intrinsics;
  /// Calibrated pose of the optical frame (x right, y down, z forward) in the world frame
  /// (the robot's base_link frame).
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  std::vector<float> depth;  ///< z, m, row-major width x height; 0 or NaN = invalid
};

/// The frames of all cameras for one instant.
struct FrameSet {
  double time = 0;  ///< s
  /// Which set of its source this is (0, 1, ...; a recording's frame number), -1 = unknown.
  long index = -1;
  std::vector<DepthFrame> frames;
};

}  // namespace armsight::tracker
