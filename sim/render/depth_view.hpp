#pragma once
/// @file What one camera view saw before any sensor effect: per pixel, the exact depth, the
/// surface normal, the object hit and its infrared albedo. The renderer produces these; the
/// sensor models turn them into the depth a real camera would report.

#include "robots/camera.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace armsight::sim {

/// Label of a pixel that saw nothing (background).
constexpr std::uint16_t kNoLabel = 0;

struct DepthView {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  ///< optical frame
  double time = 0;                      ///< s, sim time of the rendered instant
  std::vector<float> depth;             ///< z in the camera frame, m; 0 where nothing was hit
  std::vector<Eigen::Vector3f> normal;  ///< unit surface normal, camera frame, facing the camera
  std::vector<std::uint16_t> label;     ///< object label; kNoLabel where nothing was hit
  std::vector<float> albedo;            ///< infrared reflectance of the surface, 0..1
  /// Per row v, the columns [hit_span[v].x(), hit_span[v].y()) that hold every hit of the row
  /// (x >= y: none): what Renderer::Recycle clears. Empty where nobody recorded them.
  std::vector<Eigen::Vector2i> hit_span;

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  size_t Index(int u, int v) const { return static_cast<size_t>(v) * intrinsics.width + u; }
  bool Valid(size_t i) const { return depth[i] > 0; }
  /// Allocates all images for `K`, filled with "nothing hit".
  void Resize(const CameraIntrinsics& K) {
    intrinsics = K;
    const size_t n = static_cast<size_t>(K.width) * K.height;
    depth.assign(n, 0.0f);
    normal.assign(n, Eigen::Vector3f::Zero());
    label.assign(n, kNoLabel);
    albedo.assign(n, 0.0f);
    hit_span.clear();
  }
};

}  // namespace armsight::sim
