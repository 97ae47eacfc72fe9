/// @file Is a surface point lit by a projector (or seen by a stereo pair's second imager)?
/// BlenSor ray-casts from the projector; the renderer's projector view is that ray cast, so the
/// test is a depth comparison in the projector view, as a stereo left-right check with 1 cm
/// tolerance (docs/sensors.md).

#include "sim/sensors/structured_light.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::sim::detail {

ProjectorSight SeenFrom(const DepthView& projector, const Eigen::Vector3d& p, double tolerance_m) {
  if (!(p.z() > 0)) return ProjectorSight::kOutside;
  const CameraIntrinsics& K = projector.intrinsics;
  // Undistorted, Project's distortion is the identity, exactly: skip its call.
  const Eigen::Vector2d uv = K.distortion.IsZero() ? Eigen::Vector2d(K.fx * (p.x() / p.z()) + K.cx,
                                                                     K.fy * (p.y() / p.z()) + K.cy)
                                                   : Project(K, p);
  if (!(uv.x() >= -0.5 && uv.x() < K.width - 0.5 && uv.y() >= -0.5 && uv.y() < K.height - 0.5))
    return ProjectorSight::kOutside;
  // Any of the 2x2 samples around the projection at or beyond the point means the projector's
  // ray reaches it. Comparing with the nearest sample alone would shadow grazing surfaces,
  // whose depth changes by more than the tolerance within half a pixel.
  const int u0 = static_cast<int>(std::floor(uv.x())), v0 = static_cast<int>(std::floor(uv.y()));
  const double limit = p.z() - tolerance_m;
  for (int dv = 0; dv <= 1; ++dv)
    for (int du = 0; du <= 1; ++du) {
      const int u = std::clamp(u0 + du, 0, K.width - 1), v = std::clamp(v0 + dv, 0, K.height - 1);
      const float d = projector.depth[projector.Index(u, v)];
      if (d <= 0 || d >= limit) return ProjectorSight::kLit;  // nothing nearer on this ray
    }
  return ProjectorSight::kShadowed;
}

}  // namespace armsight::sim::detail
