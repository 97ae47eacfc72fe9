#include "robots/link_cloud.hpp"

#include "config/check.hpp"
#include "robots/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace armsight {

void LinkCloudOptions::ValidateOrThrow() const {
  const config::Check c("link_cloud.");
  c.InRange("resolution", resolution, config::Range::Above(0));
  c.InRange("view_subdivisions", view_subdivisions, config::Range::Closed(0, 4));
}

namespace {

struct Sample {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
};

// One orthographic view looking along -dir; appends what each pixel sees.
void RenderView(const Mesh& mesh, const std::vector<Eigen::Vector3d>& normals,
                const Eigen::Vector3d& dir, double pixel, std::vector<Sample>& out) {
  // Image axes u, v perpendicular to the view direction.
  const Eigen::Vector3d helper =
      std::abs(dir.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = dir.cross(helper).normalized();
  const Eigen::Vector3d v = dir.cross(u);
  std::vector<Eigen::Vector3d> proj(mesh.vertices.size());  // (u, v, height toward the viewer)
  Eigen::AlignedBox2d box;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& p = mesh.vertices[i];
    proj[i] = {u.dot(p), v.dot(p), dir.dot(p)};
    box.extend(proj[i].head<2>());
  }
  const int w = static_cast<int>(std::ceil(box.sizes().x() / pixel)) + 2;
  const int h = static_cast<int>(std::ceil(box.sizes().y() / pixel)) + 2;
  const Eigen::Vector2d origin = box.min() - Eigen::Vector2d::Constant(pixel / 2);
  std::vector<double> zbuf(static_cast<size_t>(w) * h, -INFINITY);
  std::vector<int> tri_of(static_cast<size_t>(w) * h, -1);

  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (normals[t].dot(dir) <= 1e-9) continue;  // back-facing or edge-on
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d &a = proj[tri[0]], &b = proj[tri[1]], &c = proj[tri[2]];
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(area) < 1e-18) continue;
    const int x0 = std::max(
        0, static_cast<int>(std::floor((std::min({a.x(), b.x(), c.x()}) - origin.x()) / pixel)));
    const int x1 = std::min(
        w - 1, static_cast<int>(std::ceil((std::max({a.x(), b.x(), c.x()}) - origin.x()) / pixel)));
    const int y0 = std::max(
        0, static_cast<int>(std::floor((std::min({a.y(), b.y(), c.y()}) - origin.y()) / pixel)));
    const int y1 = std::min(
        h - 1, static_cast<int>(std::ceil((std::max({a.y(), b.y(), c.y()}) - origin.y()) / pixel)));
    for (int y = y0; y <= y1; ++y) {
      const double py = origin.y() + (y + 0.5) * pixel;
      for (int x = x0; x <= x1; ++x) {
        const double px = origin.x() + (x + 0.5) * pixel;
        // Barycentric coordinates of the pixel centre in the projected triangle.
        const double wa = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / area;
        const double wb = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const double z = wa * a.z() + wb * b.z() + wc * c.z();  // exact on the triangle's plane
        const size_t k = static_cast<size_t>(y) * w + x;
        if (z > zbuf[k]) {
          zbuf[k] = z;
          tri_of[k] = static_cast<int>(t);
        }
      }
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t k = static_cast<size_t>(y) * w + x;
      if (tri_of[k] < 0) continue;
      const double px = origin.x() + (x + 0.5) * pixel, py = origin.y() + (y + 0.5) * pixel;
      out.push_back({px * u + py * v + zbuf[k] * dir, normals[tri_of[k]]});
    }
  }
}

}  // namespace

SurfaceCloud SampleLinkCloud(const Mesh& mesh, const LinkCloudOptions& options) {
  options.ValidateOrThrow();
  SurfaceCloud cloud;
  if (mesh.empty()) return cloud;
  std::vector<Eigen::Vector3d> normals(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) normals[t] = TriangleNormal(mesh, t);

  std::vector<Sample> samples;
  for (const auto& dir : IcosphereDirections(options.view_subdivisions)) {
    RenderView(mesh, normals, dir, options.resolution / 2, samples);
  }
  // Fuse on a voxel grid: per voxel, the sample nearest the voxel centre (stays on the surface).
  using Key = std::tuple<long, long, long>;
  std::map<Key, std::pair<double, size_t>> best;
  const double r = options.resolution;
  for (size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d cell = (samples[i].point / r).array().floor();
    const Key key{static_cast<long>(cell.x()), static_cast<long>(cell.y()),
                  static_cast<long>(cell.z())};
    const double d2 = (samples[i].point - (cell.array() + 0.5).matrix() * r).squaredNorm();
    const auto it = best.find(key);
    if (it == best.end() || d2 < it->second.first) best[key] = {d2, i};
  }
  for (const auto& [key, entry] : best) {
    cloud.points.push_back(samples[entry.second].point);
    cloud.normals.push_back(samples[entry.second].normal);
  }
  return cloud;
}

}  // namespace armsight
