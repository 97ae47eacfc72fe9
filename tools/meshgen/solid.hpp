#pragma once
/// @file Solids for the mesh generator: a closed mesh plus an exact inside test, so that the mass
/// properties of a union of overlapping primitives can be integrated without double counting.

#include "robots/mesh.hpp"
#include "robots/robot_model.hpp"

#include <functional>
#include <vector>

namespace armsight::meshgen {

struct Solid {
  Mesh mesh;                                           ///< closed, outward; in the part frame
  std::function<bool(const Eigen::Vector3d&)> inside;  ///< exact membership, part frame
};

/// Axis-aligned box spanning [lo, hi].
Solid Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
/// Cylinder of `radius` around the line through `centre` along unit `axis` (x, y or z), spanning
/// [from, to] along that axis relative to `centre`.
Solid Cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
               double from, double to, int segments = 48);

struct Part {
  std::vector<Solid> solids;
  Mesh MergedMesh() const;
  bool Inside(const Eigen::Vector3d& p) const;
};

/// Volume (m³), centre of mass and inertia about it of the union of a part's solids at uniform
/// `density`, by midpoint integration on a grid of `cell` metres over the part's bounds.
Inertial IntegrateMassProperties(const Part& part, double density, double cell);
/// Volume of the union, same integration.
double UnionVolume(const Part& part, double cell);

}  // namespace armsight::meshgen
