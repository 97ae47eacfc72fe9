#pragma once
/// @file Off-screen rendering of exact depth with OSMesa (software: no GPU, no display).
///
/// The rasteriser decides only *which triangle* each pixel sees (each triangle is drawn in a
/// unique colour); the depth is then computed exactly, in double precision, by intersecting the
/// pixel's ray with that triangle's plane. So depth is free of depth-buffer quantisation and
/// agrees with a ray cast to ~1e-6 mm wherever both see the same surface.

#include "sim/render/depth_view.hpp"
#include "sim/render/scene.hpp"

#include <memory>

namespace armsight::sim {

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `scene` (objects at their T_world_object) from a camera with intrinsics `K`
  /// (distortion honoured) at pose `T_world_camera` (optical frame). Surfaces nearer than
  /// `near_m` or beyond `far_m` are not seen. Throws std::invalid_argument for invalid
  /// intrinsics or a scene with more than 255 objects / 2^24 triangles per object.
  DepthView Render(const Scene& scene, const CameraIntrinsics& K,
                   const Eigen::Isometry3d& T_world_camera, double time = 0, double near_m = 0.05,
                   double far_m = 20.0);

  /// Hands back a view that Render returned, unmodified, once it is no longer needed. A later
  /// Render of the same image size fills it instead of allocating a new one; only the pixels it
  /// had hit are cleared, where a new view is zeroed whole (a Kinect v2 exposure sub-view is
  /// 44 MB, and most of it sees nothing). A view without its hit spans is dropped.
  void Recycle(DepthView&& view);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace armsight::sim
