#pragma once
/// @file A camera's intrinsics from a ROS camera_calibration YAML (camera_info), as
/// `armsight render` writes it (harness/frame_writer.hpp WriteCameraInfo) and ROS's
/// camera_calibration saves it:
///
///   image_width: 628
///   image_height: 468
///   camera_name: r200_front
///   camera_matrix: {rows: 3, cols: 3, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}
///   distortion_model: plumb_bob                     # the only model read; 5 coefficients
///   distortion_coefficients: {rows: 1, cols: 5, data: [k1, k2, p1, p2, k3]}
///
/// rectification_matrix and projection_matrix are not read (depth cameras are not rectified).

#include "robots/camera.hpp"

#include <string>

namespace armsight::tracker {

/// Throws std::runtime_error naming the file and, where one is at fault, the key
/// ("cal.yaml: camera_matrix.data: expected 9 numbers, got 6"); a missing file likewise.
/// `camera_name` (optional) receives camera_name ("" when absent).
CameraIntrinsics ReadCameraInfo(const std::string& path, std::string* camera_name = nullptr);

}  // namespace armsight::tracker
