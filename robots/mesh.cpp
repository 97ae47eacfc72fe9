#include "robots/mesh.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace armsight {

void Mesh::Append(const Mesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

Mesh Mesh::Transformed(const Eigen::Isometry3d& T_new_old) const {
  Mesh out = *this;
  for (auto& v : out.vertices) v = T_new_old * v;
  return out;
}

Mesh Mesh::Scaled(const Eigen::Vector3d& scale) const {
  Mesh out = *this;
  for (auto& v : out.vertices) v = v.cwiseProduct(scale);
  if (scale.prod() < 0) {
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  }
  return out;
}

Eigen::AlignedBox3d Bounds(const Mesh& mesh) {
  Eigen::AlignedBox3d box;  // default-constructed: empty
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

Eigen::Vector3d TriangleNormal(const Mesh& mesh, size_t i) {
  const auto& t = mesh.triangles[i];
  const Eigen::Vector3d n =
      (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double SignedVolume(const Mesh& mesh) {
  double six_v = 0;
  for (const auto& t : mesh.triangles) {
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_v / 6.0;
}

bool IsClosedAndConsistent(const Mesh& mesh) {
  // Each directed edge must appear once, and its reverse exactly once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return !mesh.triangles.empty();
}

std::vector<Mesh> SplitShells(const Mesh& mesh) {
  // Union-find over vertices joined by triangles.
  std::vector<int> parent(mesh.vertices.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  const auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : mesh.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::map<int, size_t> shell_of_root;
  std::vector<Mesh> shells;
  std::vector<int> new_index(mesh.vertices.size(), -1);
  for (const auto& t : mesh.triangles) {
    const int root = find(t[0]);
    auto it = shell_of_root.find(root);
    if (it == shell_of_root.end()) {
      it = shell_of_root.emplace(root, shells.size()).first;
      shells.emplace_back();
    }
    Mesh& shell = shells[it->second];
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      if (new_index[t[k]] < 0) {
        new_index[t[k]] = static_cast<int>(shell.vertices.size());
        shell.vertices.push_back(mesh.vertices[t[k]]);
      }
      tri[k] = new_index[t[k]];
    }
    shell.triangles.push_back(tri);
  }
  return shells;
}

double WindingNumber(const Mesh& mesh, const Eigen::Vector3d& p) {
  double omega = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - p;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - p;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * M_PI);
}

namespace {
// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}
}  // namespace

Eigen::Vector3d ClosestPointOnMesh(const Mesh& mesh, const Eigen::Vector3d& p) {
  Eigen::Vector3d best = p;
  double best_d2 = INFINITY;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d q =
        ClosestPointOnTriangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

}  // namespace armsight
