#pragma once
/// @file The renderer's exact depth per pixel (sim/render/renderer.cpp): the triangles of a render
/// in the camera frame, each prepared once for ray tests; the grid that finds the triangles a ray
/// between rasterised facets may hit; the ray-triangle test. Internal to the renderer.

#include "robots/camera.hpp"
#include "robots/mesh.hpp"
#include "sim/render/scene.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <vector>

namespace armsight::sim::detail {

struct Hit {
  double z = 0;         // > 0 when the ray meets the triangle's plane in front of the camera
  bool inside = false;  // the ray passes through the triangle (not just its plane)
  bool exact_centre = false;
  const SceneObject* object = nullptr;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // camera frame
};

// One triangle in the camera frame with what every ray test needs, computed once per render
// (the first time a pixel asks for it). Edges e_0 = b - a, e_1 = c - b, e_2 = a - c start at
// v_0 = a, v_1 = b, v_2 = c; m_k = n × e_k, so that n·(e_k × (p - v_k)) = m_k·p - m_k·v_k
// (the scalar triple product is cyclic).
struct Tri {
  Eigen::Vector3d n;  // (b - a) × (c - a)
  Eigen::Vector3d unit_n;
  double n_dot_a = 0, n_norm = 0;
  Eigen::Vector3d m[3];
  double m_dot_v[3] = {0, 0, 0};
  double e_norm[3] = {0, 0, 0};
};

// The triangles of one object, each filled in on first use in a render.
struct TriCache {
  std::vector<Tri> tris;
  std::vector<std::uint32_t> stamp;  // the render that filled tris[t]
  const Tri& Get(const Mesh& mesh, const std::vector<Eigen::Vector3d>& V, std::uint32_t t,
                 std::uint32_t render) {
    if (tris.size() != mesh.triangles.size()) {
      tris.assign(mesh.triangles.size(), Tri{});
      stamp.assign(mesh.triangles.size(), 0);
    }
    Tri& T = tris[t];
    if (stamp[t] == render) return T;
    stamp[t] = render;
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = V[static_cast<size_t>(tri[0])];
    const Eigen::Vector3d& b = V[static_cast<size_t>(tri[1])];
    const Eigen::Vector3d& c = V[static_cast<size_t>(tri[2])];
    T.n = (b - a).cross(c - a);
    T.n_norm = T.n.norm();
    T.unit_n = T.n.normalized();
    T.n_dot_a = T.n.dot(a);
    const Eigen::Vector3d e[3] = {b - a, c - b, a - c};
    const Eigen::Vector3d* v[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      T.m[k] = T.n.cross(e[k]);
      T.m_dot_v[k] = T.m[k].dot(*v[k]);
      T.e_norm[k] = e[k].norm();
    }
    return T;
  }
};

// The triangles of one object by where they project (normalised image coordinates, cells of
// kCellPx render pixels), built once per render the first time a ray needs it: the rays no
// triangle around them holds (facets smaller than a pixel slip between the pixel centres) are
// tested against the triangles whose projected bounds hold them, not against every triangle.
// A ray (x, y, 1) meets a triangle wholly in front of the camera only where the triangle's
// projection holds (x, y), so the candidates include every triangle the ray can hit.
struct TriGrid {
  static constexpr double kCellPx = 8;
  std::uint32_t render = 0;  // the render it was built for
  double x0 = 0, y0 = 0, inv_w = 0, inv_h = 0;
  int nx = 0, ny = 0;
  std::vector<std::uint32_t> start,
      items;                          // cell c holds items[start[c] .. start[c + 1]), ascending
  std::vector<std::uint32_t> always;  // triangles not wholly in front of the camera
  std::vector<std::uint32_t> merged;  // a query's answer (reused)

  void Build(const Mesh& mesh, const std::vector<Eigen::Vector3d>& V, const CameraIntrinsics& R,
             std::uint32_t stamp) {
    render = stamp;
    x0 = (-1.0 - R.cx) / R.fx;
    y0 = (-1.0 - R.cy) / R.fy;
    inv_w = R.fx / kCellPx;
    inv_h = R.fy / kCellPx;
    nx = static_cast<int>(std::ceil((R.width + 1.0) / kCellPx)) + 1;
    ny = static_cast<int>(std::ceil((R.height + 1.0) / kCellPx)) + 1;
    always.clear();
    std::vector<Eigen::Vector4i> box(mesh.triangles.size(),
                                     Eigen::Vector4i(1, 0, 1, 0));  // ix0, ix1, iy0, iy1
    start.assign(static_cast<size_t>(nx) * ny + 1, 0);
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      double lx = 1e300, hx = -1e300, ly = 1e300, hy = -1e300;
      bool front = true;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& v = V[static_cast<size_t>(mesh.triangles[t][k])];
        if (!(v.z() > 1e-9)) front = false;
        const double x = v.x() / v.z(), y = v.y() / v.z();
        lx = std::min(lx, x);
        hx = std::max(hx, x);
        ly = std::min(ly, y);
        hy = std::max(hy, y);
      }
      if (!front) {
        always.push_back(static_cast<std::uint32_t>(t));
        continue;
      }
      const double m = 1e-9;  // rounding of the projection, far below a pixel
      const auto cell = [](double c, int n) {
        return static_cast<int>(std::clamp(std::floor(c), -1.0, static_cast<double>(n)));
      };
      Eigen::Vector4i b(cell((lx - m - x0) * inv_w, nx), cell((hx + m - x0) * inv_w, nx),
                        cell((ly - m - y0) * inv_h, ny), cell((hy + m - y0) * inv_h, ny));
      b[0] = std::max(b[0], 0);
      b[1] = std::min(b[1], nx - 1);
      b[2] = std::max(b[2], 0);
      b[3] = std::min(b[3], ny - 1);
      box[t] = b;
      for (int iy = b[2]; iy <= b[3]; ++iy)
        for (int ix = b[0]; ix <= b[1]; ++ix) ++start[static_cast<size_t>(iy) * nx + ix + 1];
    }
    for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    items.resize(start.back());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t t = 0; t < box.size(); ++t) {
      const Eigen::Vector4i& b = box[t];
      for (int iy = b[2]; iy <= b[3]; ++iy)
        for (int ix = b[0]; ix <= b[1]; ++ix)
          items[fill[static_cast<size_t>(iy) * nx + ix]++] = static_cast<std::uint32_t>(t);
    }
  }
  /// Every triangle the ray (x, y, 1) may hit, in ascending order.
  const std::vector<std::uint32_t>& Candidates(double x, double y) {
    merged.clear();
    const int ix = static_cast<int>(std::floor((x - x0) * inv_w)),
              iy = static_cast<int>(std::floor((y - y0) * inv_h));
    const std::uint32_t* a = nullptr;
    const std::uint32_t* a_end = nullptr;
    if (ix >= 0 && iy >= 0 && ix < nx && iy < ny) {
      const size_t c = static_cast<size_t>(iy) * nx + ix;
      a = items.data() + start[c];
      a_end = items.data() + start[c + 1];
    }
    std::merge(a, a_end, always.begin(), always.end(), std::back_inserter(merged));
    return merged;
  }
};

// Intersection of the ray (x, y, 1)·t with triangle T of `o`. `tol_rad` = tol_px / f: how far
// outside the triangle (tol_px pixels at focal length f) the ray may pass and still count as
// inside: the rasteriser decides coverage with 1/256-px fixed-point edges, so a pixel centre it
// gives to a triangle can lie ~1e-4 px beyond that triangle's exact edge. (Divided once per
// render, not per pixel: the division waited on the depth's, and was the pixel loop's slowest.)
inline Hit IntersectSeen(const SceneObject& o, const Tri& T, const Eigen::Vector3d& ray,
                         double tol_rad) {
  Hit h;
  const double denom = T.n.dot(ray);
  if (std::abs(denom) < 1e-15 * T.n_norm) return h;  // edge-on
  h.z = T.n_dot_a / denom;
  const Eigen::Vector3d p = h.z * ray;
  // Inside when p is on the inner side of all three edges: n·(e × (p − v)) = |n| |e| · (signed
  // distance of p from edge e), allowed down to −tol (metres at depth z: tol_rad · z).
  const double tol = tol_rad * std::abs(h.z) * T.n_norm;
  h.inside = T.m[0].dot(p) - T.m_dot_v[0] >= -tol * T.e_norm[0] &&
             T.m[1].dot(p) - T.m_dot_v[1] >= -tol * T.e_norm[1] &&
             T.m[2].dot(p) - T.m_dot_v[2] >= -tol * T.e_norm[2];
  h.object = &o;
  h.normal = T.unit_n;
  return h;
}

}  // namespace armsight::sim::detail
