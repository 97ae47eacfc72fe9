#include "meshgen/solid.hpp"

#include "robots/primitives.hpp"

#include <cmath>

namespace armsight::meshgen {

Solid Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Solid s;
  s.mesh = MakeBox(hi - lo).Transformed(Eigen::Isometry3d(Eigen::Translation3d((lo + hi) / 2)));
  s.inside = [lo, hi](const Eigen::Vector3d& p) {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  };
  return s;
}

Solid Cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
               double from, double to, int segments) {
  // MakeCylinder is along z; rotate z onto `axis`.
  const Eigen::Quaterniond R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R.toRotationMatrix();
  T.translation() = centre + axis * (from + to) / 2;
  Solid s;
  s.mesh = MakeCylinder(radius, to - from, segments).Transformed(T);
  s.inside = [centre, axis, radius, from, to](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - centre;
    const double along = d.dot(axis);
    return along >= from && along <= to && (d - along * axis).squaredNorm() <= radius * radius;
  };
  return s;
}

Mesh Part::MergedMesh() const {
  Mesh m;
  for (const auto& s : solids) m.Append(s.mesh);
  return m;
}

bool Part::Inside(const Eigen::Vector3d& p) const {
  for (const auto& s : solids) {
    if (s.inside(p)) return true;
  }
  return false;
}

namespace {
template <typename F>
void ForEachInsideCell(const Part& part, double cell, F&& f) {
  const Eigen::AlignedBox3d box = Bounds(part.MergedMesh());
  const Eigen::Vector3i n = (box.sizes() / cell).array().ceil().cast<int>();
  for (int i = 0; i < n.x(); ++i) {
    for (int j = 0; j < n.y(); ++j) {
      for (int k = 0; k < n.z(); ++k) {
        const Eigen::Vector3d p =
            box.min() + cell * (Eigen::Vector3d(i, j, k).array() + 0.5).matrix();
        if (part.Inside(p)) f(p);
      }
    }
  }
}
}  // namespace

double UnionVolume(const Part& part, double cell) {
  double v = 0;
  ForEachInsideCell(part, cell, [&](const Eigen::Vector3d&) { v += cell * cell * cell; });
  return v;
}

Inertial IntegrateMassProperties(const Part& part, double density, double cell) {
  const double dm = density * cell * cell * cell;
  double mass = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // sum of m p p^T
  ForEachInsideCell(part, cell, [&](const Eigen::Vector3d& p) {
    mass += dm;
    first += dm * p;
    second += dm * p * p.transpose();
  });
  Inertial in;
  in.mass = mass;
  in.com = first / mass;
  // About the COM: I = sum m (|r|² 1 - r r^T) with r = p - com, plus each cell's own inertia
  // (a cube of side c: m c²/6 on the diagonal).
  const Eigen::Matrix3d S = second - mass * in.com * in.com.transpose();
  in.inertia = S.trace() * Eigen::Matrix3d::Identity() - S +
               Eigen::Matrix3d::Identity() * mass * cell * cell / 6.0;
  return in;
}

}  // namespace armsight::meshgen
