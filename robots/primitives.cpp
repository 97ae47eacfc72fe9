#include "robots/primitives.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace armsight {

Mesh MakeBox(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = size / 2;
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

Mesh MakeCylinder(double radius, double length, int segments) {
  if (segments < 3)
    throw std::invalid_argument("MakeCylinder: expected segments >= 3, got " +
                                std::to_string(segments));
  Mesh m;
  const double h = length / 2;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), h);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -h);
  const int top = bottom + 1;
  m.vertices.emplace_back(0, 0, h);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom, b1, b0);
    m.triangles.emplace_back(top, t0, t1);
  }
  return m;
}

namespace {
Mesh Icosphere(int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Mesh m;
  m.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : m.vertices) v.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      const int idx = static_cast<int>(m.vertices.size()) - 1;
      midpoint.emplace(key, idx);
      return idx;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& tri : m.triangles) {
      const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      next.emplace_back(tri[0], a, c);
      next.emplace_back(tri[1], b, a);
      next.emplace_back(tri[2], c, b);
      next.emplace_back(a, b, c);
    }
    m.triangles = std::move(next);
  }
  return m;
}
}  // namespace

Mesh MakeSphere(double radius, int subdivisions) {
  Mesh m = Icosphere(subdivisions);
  for (auto& v : m.vertices) v *= radius;
  return m;
}

std::vector<Eigen::Vector3d> IcosphereDirections(int subdivisions) {
  return Icosphere(subdivisions).vertices;
}

Mesh MakeCapsule(double radius, double length, int segments, int rings) {
  // Latitude rings from the bottom pole to the top pole; the cylinder part joins the equators.
  Mesh m;
  const double h = length / 2;
  m.vertices.emplace_back(0, 0, -h - radius);
  for (int r = 1; r <= 2 * rings; ++r) {
    // r in 1..rings: bottom hemisphere; rings+1..2*rings: top hemisphere.
    const bool top = r > rings;
    const double phi = top ? M_PI / 2 * (r - rings - 1) / rings : -M_PI / 2 + M_PI / 2 * r / rings;
    const double z = radius * std::sin(phi) + (top ? h : -h);
    const double rho = radius * std::cos(phi);
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      m.vertices.emplace_back(rho * std::cos(a), rho * std::sin(a), z);
    }
  }
  const int top_pole = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, h + radius);
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.emplace_back(0, ring(1, s + 1), ring(1, s));
    m.triangles.emplace_back(top_pole, ring(2 * rings, s), ring(2 * rings, s + 1));
  }
  for (int r = 1; r < 2 * rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      m.triangles.emplace_back(ring(r, s), ring(r, s + 1), ring(r + 1, s + 1));
      m.triangles.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r + 1, s));
    }
  }
  return m;
}

}  // namespace armsight
