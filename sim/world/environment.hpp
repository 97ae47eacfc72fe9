#pragma once
/// @file The robot's surroundings: the table it stands on, static obstacles and moving occluders
/// (e.g. a capsule "human arm" passing between a camera and the robot). Plain config structs;
/// the physics (sim/bullet_world) and the renderer both take their geometry and poses from here.
///
/// World frame = the robot's base_link frame; the table's top surface is the plane z = 0.

#include "robots/mesh.hpp"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace armsight::sim {

enum class ShapeType { kBox, kCylinder, kCapsule, kSphere };

/// "box", "cylinder", "capsule", "sphere".
const char* ToString(ShapeType type);

/// A solid centred on its own frame's origin. Cylinders and capsules run along their z axis.
struct Shape {
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d box_size{0.1, 0.1, 0.1};  ///< m, box edge lengths along x, y, z (kBox)
  double radius = 0.05;                     ///< m (kCylinder, kCapsule, kSphere)
  /// m: cylinder height (kCylinder); distance between the two cap centres (kCapsule, >= 0, so
  /// the capsule's total length is length + 2 radius).
  double length = 0.1;

  static Shape Box(const Eigen::Vector3d& size);
  static Shape Cylinder(double radius, double length);
  static Shape Capsule(double radius, double length);
  static Shape Sphere(double radius);

  /// Throws std::invalid_argument "FIELD.radius: expected > 0, got -1" (FIELD = `field`).
  void ValidateOrThrow(const std::string& field) const;
};

/// Closed, outward mesh of the shape in its own frame (robots/primitives.hpp).
Mesh ShapeMesh(const Shape& shape);

/// The table the robot stands on: a static box whose top surface is at world z = 0.
struct TableConfig {
  bool enabled = true;
  Eigen::Vector3d size{1.2, 0.8, 0.75};  ///< m, along world x, y, z
  Eigen::Vector2d offset_xy{0, 0};       ///< m, the table centre's (x, y) in the world frame

  /// Pose of the box centre in the world: (offset_xy, -size.z / 2), axis-aligned.
  Eigen::Isometry3d T_world_table() const;
  Shape shape() const { return Shape::Box(size); }
};

/// A static object.
struct Obstacle {
  std::string name;  ///< unique within the environment; contact events name it
  Shape shape;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
};

/// One waypoint of a moving object's path.
struct Keyframe {
  double time = 0;                                                  ///< s, sim time
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< m, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< world, unit
};

/// An object that follows a path of keyframes (kinematically: nothing pushes it).
struct MovingOccluder {
  std::string name;  ///< unique within the environment
  Shape shape;
  std::vector<Keyframe> path;  ///< at least one keyframe, strictly increasing times
};

/// Pose on a path at time `t` (s): position linearly interpolated and orientation slerped
/// between the two keyframes that bracket t; the first pose before the first keyframe and the
/// last pose after the last. Throws std::invalid_argument for an empty path.
Eigen::Isometry3d PathPose(const std::vector<Keyframe>& path, double t);

/// What kind of object an environment object is.
enum class ObjectKind { kObstacle, kOccluder };

/// One object as the physics and the renderer see it at one instant.
struct PlacedObject {
  std::string name;
  ObjectKind kind = ObjectKind::kObstacle;
  Shape shape;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
};

/// Everything around the robot. Objects other than the table are numbered k = 0, 1, ...:
/// obstacles first, then occluders (the renderer labels object k kFirstObstacleLabel + k).
struct Environment {
  TableConfig table;
  std::vector<Obstacle> obstacles;
  std::vector<MovingOccluder> occluders;

  /// Name of the table in contact events and scene objects; no object may use it.
  static constexpr const char* kTableName = "table";

  /// Throws std::invalid_argument naming the field, e.g.
  /// "environment.occluders[0].path[2].time: expected > 1.5 (the previous keyframe), got 1".
  void ValidateOrThrow() const;

  /// Number of objects besides the table.
  int ObjectCount() const { return static_cast<int>(obstacles.size() + occluders.size()); }
  /// Object k (0 <= k < ObjectCount()) at time t (s): static objects ignore t. Throws
  /// std::out_of_range for a bad k.
  PlacedObject ObjectAt(int k, double t) const;
  /// All objects at time t, ordered by k.
  std::vector<PlacedObject> ObjectsAt(double t) const;
};

}  // namespace armsight::sim
