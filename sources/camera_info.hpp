#pragma once
/// @file Reading camera intrinsics from a ROS camera_calibration YAML file (`camera_info.yaml`,
/// as `armsight render` and ROS's camera_calibration write it): image_width, image_height,
/// camera_matrix.data [fx 0 cx 0 fy cy 0 0 1], distortion_model plumb_bob with
/// distortion_coefficients.data [k1 k2 p1 p2 k3] (fewer coefficients: the rest 0).

#include "robots/camera.hpp"

#include <string>

namespace armsight::sources {

/// Throws std::runtime_error naming the file (and the key) for a missing or malformed file or
/// a distortion model other than plumb_bob / none.
CameraIntrinsics ReadCameraInfo(const std::string& path, std::string* camera_name = nullptr);

}  // namespace armsight::sources
