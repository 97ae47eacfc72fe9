#pragma once
/// @file A depth frame's valid pixels as camera-frame points (the calibrations work in the
/// camera frame: T_world_camera is what they estimate). Plain loops, no PCL.

#include "tracker/depth_frame.hpp"

#include <Eigen/Core>
#include <vector>

namespace armsight::calibration {

/// Every `pixel_stride`-th pixel in both directions whose depth is finite and in
/// (min_depth_m, max_depth_m), unprojected with the frame's intrinsics (distortion honoured),
/// m, optical frame. A frame whose depth does not have width x height entries gives no points.
/// @pre pixel_stride >= 1 (not checked: the callers' configs validate it)
std::vector<Eigen::Vector3d> CameraFramePoints(const tracker::DepthFrame& frame, int pixel_stride,
                                               double min_depth_m, double max_depth_m);

/// True when the frame's depth has width x height entries and the intrinsics are valid.
bool FrameIsWellFormed(const tracker::DepthFrame& frame);

}  // namespace armsight::calibration
