#include "calibration/camera_frame_points.hpp"

#include <stdexcept>

namespace armsight::calibration {

bool FrameIsWellFormed(const tracker::DepthFrame& f) {
  try {
    f.intrinsics.ValidateOrThrow();
  } catch (const std::invalid_argument&) { return false; }
  return f.depth.size() == static_cast<size_t>(f.intrinsics.width) * f.intrinsics.height;
}

std::vector<Eigen::Vector3d> CameraFramePoints(const tracker::DepthFrame& f, int stride,
                                               double min_depth_m, double max_depth_m) {
  std::vector<Eigen::Vector3d> points;
  if (!FrameIsWellFormed(f) || stride < 1) return points;
  const CameraIntrinsics& K = f.intrinsics;
  const bool distorted = !K.distortion.IsZero();
  for (int v = 0; v < K.height; v += stride) {
    for (int u = 0; u < K.width; u += stride) {
      const double z = f.depth[static_cast<size_t>(v) * K.width + u];
      if (!(z > min_depth_m && z < max_depth_m)) continue;  // also rejects NaN
      points.push_back(distorted
                           ? Unproject(K, u, v, z)
                           : Eigen::Vector3d((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z));
    }
  }
  return points;
}

}  // namespace armsight::calibration
