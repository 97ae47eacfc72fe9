#include "sim/physics/bullet_shapes.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>

namespace armsight::sim::bullet {

btMatrix3x3 ToBt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(btScalar(R(0, 0)), btScalar(R(0, 1)), btScalar(R(0, 2)),  //
                     btScalar(R(1, 0)), btScalar(R(1, 1)), btScalar(R(1, 2)),  //
                     btScalar(R(2, 0)), btScalar(R(2, 1)), btScalar(R(2, 2)));
}

btTransform ToBt(const Eigen::Isometry3d& T) {
  return btTransform(ToBt(Eigen::Matrix3d(T.linear())), ToBt(Eigen::Vector3d(T.translation())));
}

Eigen::Isometry3d ToEigen(const btTransform& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& R = T.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = R[r][c];
  }
  out.translation() = ToEigen(T.getOrigin());
  return out;
}

std::unique_ptr<btConvexHullShape> MakeHullShape(const std::vector<Eigen::Vector3d>& points,
                                                 double margin) {
  std::vector<double> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  const int n = static_cast<int>(points.size());
  btConvexHullComputer hull;
  // Shrink each face inward by the margin (Bullet inflates hulls by it again).
  if (hull.compute(coords.data(), 3 * sizeof(double), n, btScalar(margin), btScalar(0.5)) < 0) {
    hull.compute(coords.data(), 3 * sizeof(double), n, 0, 0);  // degenerate: keep it whole
  }
  auto shape = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
  shape->recalcLocalAabb();
  shape->setMargin(btScalar(margin));
  return shape;
}

std::unique_ptr<btCollisionShape> MakePrimitiveShape(const Shape& shape, double margin) {
  switch (shape.type) {
    case ShapeType::kBox: {
      auto box = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * shape.box_size)));
      box->setMargin(btScalar(std::min(margin, 0.25 * shape.box_size.minCoeff())));
      return box;
    }
    case ShapeType::kCylinder: {
      auto cyl = std::make_unique<btCylinderShapeZ>(
          btVector3(btScalar(shape.radius), btScalar(shape.radius), btScalar(0.5 * shape.length)));
      cyl->setMargin(btScalar(std::min({margin, 0.5 * shape.radius, 0.25 * shape.length})));
      return cyl;
    }
    case ShapeType::kCapsule:
      return std::make_unique<btCapsuleShapeZ>(btScalar(shape.radius), btScalar(shape.length));
    case ShapeType::kSphere:
      return std::make_unique<btSphereShape>(btScalar(shape.radius));
  }
  return nullptr;
}

}  // namespace armsight::sim::bullet
