#include "sim/world/environment.hpp"

#include "config/check.hpp"
#include "robots/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace armsight::sim {

namespace {

const config::Check kCheck;

void CheckPositive(const std::string& field, double v) {
  kCheck.InRange(field, v, config::Range::Above(0));
}

void CheckFinite(const std::string& field, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i)
    kCheck.InRange(field + "[" + std::to_string(i) + "]", v[i], config::Range::Finite());
}

void CheckRigid(const std::string& field, const Eigen::Isometry3d& T) {
  CheckFinite(field + ".xyz", T.translation());
  const Eigen::Matrix3d R = T.linear();
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (!R.allFinite() || orthonormality > 1e-6 || R.determinant() < 0) {
    kCheck.Fail(field + ".rpy_deg", "a rigid transform (orthonormal rotation, det +1)",
                "|R^T R - I| = " + config::FormatNumber(orthonormality));
  }
}

std::string Index(const std::string& list, size_t i) {
  return "environment." + list + "[" + std::to_string(i) + "]";
}

}  // namespace

const char* ToString(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kCapsule:
      return "capsule";
    case ShapeType::kSphere:
      return "sphere";
  }
  return "?";
}

Shape Shape::Box(const Eigen::Vector3d& size) {
  Shape s;
  s.type = ShapeType::kBox;
  s.box_size = size;
  return s;
}

Shape Shape::Cylinder(double radius, double length) {
  Shape s;
  s.type = ShapeType::kCylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::Capsule(double radius, double length) {
  Shape s;
  s.type = ShapeType::kCapsule;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::Sphere(double radius) {
  Shape s;
  s.type = ShapeType::kSphere;
  s.radius = radius;
  return s;
}

void Shape::ValidateOrThrow(const std::string& field) const {
  switch (type) {
    case ShapeType::kBox:
      for (int i = 0; i < 3; ++i)
        CheckPositive(field + ".size[" + std::to_string(i) + "]", box_size[i]);
      break;
    case ShapeType::kCylinder:
      CheckPositive(field + ".radius", radius);
      CheckPositive(field + ".length", length);
      break;
    case ShapeType::kCapsule:
      CheckPositive(field + ".radius", radius);
      kCheck.InRange(field + ".length", length, config::Range::AtLeast(0));
      break;
    case ShapeType::kSphere:
      CheckPositive(field + ".radius", radius);
      break;
  }
}

Mesh ShapeMesh(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::kBox:
      return MakeBox(shape.box_size);
    case ShapeType::kCylinder:
      return MakeCylinder(shape.radius, shape.length);
    case ShapeType::kCapsule:
      return MakeCapsule(shape.radius, shape.length);
    case ShapeType::kSphere:
      return MakeSphere(shape.radius);
  }
  return {};
}

Eigen::Isometry3d TableConfig::T_world_table() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(offset_xy.x(), offset_xy.y(), -0.5 * size.z());
  return T;
}

Eigen::Isometry3d PathPose(const std::vector<Keyframe>& path, double t) {
  if (path.empty()) throw std::invalid_argument("PathPose: the path has no keyframes");
  const auto pose = [](const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = p;
    return T;
  };
  if (!(t > path.front().time)) return pose(path.front().position, path.front().orientation);
  if (t >= path.back().time) return pose(path.back().position, path.back().orientation);
  // First keyframe strictly after t; the segment is [it - 1, it].
  const auto it = std::upper_bound(path.begin(), path.end(), t,
                                   [](double time, const Keyframe& k) { return time < k.time; });
  const Keyframe& a = *(it - 1);
  const Keyframe& b = *it;
  const double s = (t - a.time) / (b.time - a.time);
  return pose((1 - s) * a.position + s * b.position,
              a.orientation.normalized().slerp(s, b.orientation.normalized()));
}

void Environment::ValidateOrThrow() const {
  if (table.enabled) {
    for (int i = 0; i < 3; ++i)
      CheckPositive("environment.table.size[" + std::to_string(i) + "]", table.size[i]);
    for (int i = 0; i < 2; ++i) {
      kCheck.InRange("environment.table.offset_xy[" + std::to_string(i) + "]", table.offset_xy[i],
                     config::Range::Finite());
    }
  }
  std::set<std::string> names{kTableName};
  const auto check_name = [&](const std::string& field, const std::string& name) {
    if (name.empty()) kCheck.Fail(field + ".name", "a non-empty name", "\"\"");
    if (!names.insert(name).second) {
      kCheck.Fail(field + ".name",
                  "a unique name (\"" + std::string(kTableName) + "\" is the table's)",
                  "\"" + name + "\"");
    }
  };
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const std::string field = Index("obstacles", i);
    check_name(field, obstacles[i].name);
    obstacles[i].shape.ValidateOrThrow(field);
    CheckRigid(field, obstacles[i].T_world_object);
  }
  for (size_t i = 0; i < occluders.size(); ++i) {
    const MovingOccluder& o = occluders[i];
    const std::string field = Index("occluders", i);
    check_name(field, o.name);
    o.shape.ValidateOrThrow(field);
    if (o.path.empty()) kCheck.Fail(field + ".path", "at least one keyframe", "none");
    for (size_t j = 0; j < o.path.size(); ++j) {
      const Keyframe& k = o.path[j];
      const std::string kf = field + ".path[" + std::to_string(j) + "]";
      kCheck.InRange(kf + ".t", k.time, config::Range::Finite());
      if (j > 0 && !(k.time > o.path[j - 1].time)) {
        kCheck.Fail(kf + ".t",
                    "> " + config::FormatNumber(o.path[j - 1].time) + " (the previous keyframe)",
                    k.time);
      }
      CheckFinite(kf + ".xyz", k.position);
      const double norm = k.orientation.norm();
      if (!std::isfinite(norm) || std::abs(norm - 1) > 1e-6) {
        kCheck.Fail(kf + ".rpy_deg", "a unit quaternion", "norm " + config::FormatNumber(norm));
      }
    }
  }
}

PlacedObject Environment::ObjectAt(int k, double t) const {
  if (k < 0 || k >= ObjectCount()) {
    throw std::out_of_range("environment object " + std::to_string(k) + ": expected 0.." +
                            std::to_string(ObjectCount() - 1));
  }
  PlacedObject p;
  if (k < static_cast<int>(obstacles.size())) {
    const Obstacle& o = obstacles[k];
    p.name = o.name;
    p.kind = ObjectKind::kObstacle;
    p.shape = o.shape;
    p.T_world_object = o.T_world_object;
  } else {
    const MovingOccluder& o = occluders[k - obstacles.size()];
    p.name = o.name;
    p.kind = ObjectKind::kOccluder;
    p.shape = o.shape;
    p.T_world_object = PathPose(o.path, t);
  }
  return p;
}

std::vector<PlacedObject> Environment::ObjectsAt(double t) const {
  std::vector<PlacedObject> out;
  out.reserve(ObjectCount());
  for (int k = 0; k < ObjectCount(); ++k) out.push_back(ObjectAt(k, t));
  return out;
}

}  // namespace armsight::sim
