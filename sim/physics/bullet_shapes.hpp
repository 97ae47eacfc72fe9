#pragma once
/// @file Internal to the sim library (includes Bullet, which sim links privately): Eigen <->
/// Bullet conversions and the Bullet collision shapes of link shells and environment solids.

#include "sim/world/environment.hpp"

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace armsight::sim::bullet {

inline btVector3 ToBt(const Eigen::Vector3d& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
inline Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btMatrix3x3 ToBt(const Eigen::Matrix3d& R);
btTransform ToBt(const Eigen::Isometry3d& T);
Eigen::Isometry3d ToEigen(const btTransform& T);

/// Convex hull of `points` (m, in the frame the shape will be placed in), shrunk by `margin`
/// so that Bullet's hull-plus-margin is the original hull (the shrink is clamped to half the
/// hull's inner radius for thin pieces).
std::unique_ptr<btConvexHullShape> MakeHullShape(const std::vector<Eigen::Vector3d>& points,
                                                 double margin);

/// The Bullet solid for an environment shape, at its true size (box and cylinder margins are
/// inside Bullet's shapes; capsule and sphere are exact).
std::unique_ptr<btCollisionShape> MakePrimitiveShape(const Shape& shape, double margin);

}  // namespace armsight::sim::bullet
