#pragma once
// A brute-force CPU ray caster: the independent route to the renderer's depth and labels.
#include "sim/render/depth_view.hpp"
#include "sim/render/scene.hpp"

#include <cmath>
#include <limits>

namespace armsight::sim::test {

/// Möller–Trumbore ray/triangle intersection; returns t (>0) or +inf.
inline double IntersectTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-15) return INFINITY;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) * inv;
  if (u < 0 || u > 1) return INFINITY;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0 || u + v > 1) return INFINITY;
  const double t = e2.dot(q) * inv;
  return t > 0 ? t : INFINITY;
}

/// Depth (z) and label per pixel, by casting each pixel's ray against every triangle.
inline DepthView RayCast(const Scene& scene, const CameraIntrinsics& K,
                         const Eigen::Isometry3d& T_world_camera, double near_m = 0.05,
                         double far_m = 20.0) {
  DepthView view;
  view.Resize(K);
  view.T_world_camera = T_world_camera;
  std::vector<Mesh> in_camera;
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const auto& o : scene.objects) {
    in_camera.push_back(o.mesh->Transformed(T_world_camera.inverse() * o.T_world_object));
    boxes.push_back(Bounds(in_camera.back()));
  }
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d d = Unproject(K, u, v, 1.0);  // z = 1: t is the depth
      double best = INFINITY;
      std::uint16_t label = kNoLabel;
      for (size_t i = 0; i < in_camera.size(); ++i) {
        // Slab test against the object's box first.
        double t0 = 0, t1 = INFINITY;
        for (int ax = 0; ax < 3; ++ax) {
          if (std::abs(d[ax]) < 1e-15) {
            if (0 < boxes[i].min()[ax] || 0 > boxes[i].max()[ax]) t0 = INFINITY;
            continue;
          }
          double a = boxes[i].min()[ax] / d[ax], b = boxes[i].max()[ax] / d[ax];
          if (a > b) std::swap(a, b);
          t0 = std::max(t0, a);
          t1 = std::min(t1, b);
        }
        if (t0 > t1 || t0 > best) continue;
        const Mesh& m = in_camera[i];
        for (const auto& tri : m.triangles) {
          const double t = IntersectTriangle(Eigen::Vector3d::Zero(), d, m.vertices[tri[0]],
                                             m.vertices[tri[1]], m.vertices[tri[2]]);
          if (t < best) {
            best = t;
            label = scene.objects[i].label;
          }
        }
      }
      if (best > near_m && best < far_m) {
        view.depth[view.Index(u, v)] = static_cast<float>(best);
        view.label[view.Index(u, v)] = label;
      }
    }
  }
  return view;
}

}  // namespace armsight::sim::test
