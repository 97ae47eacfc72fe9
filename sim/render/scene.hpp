#pragma once
/// @file What the renderer draws: objects (meshes with labels and albedo) at world poses.

#include "robots/mesh.hpp"
#include "robots/robot_model.hpp"
#include "sim/render/depth_view.hpp"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace armsight::sim {

/// Labels: 0 nothing, 1 the table/floor, 2 + i robot link i (RobotModel::links index),
/// kFirstObstacleLabel + k the k-th environment object.
constexpr std::uint16_t kTableLabel = 1;
constexpr std::uint16_t kFirstLinkLabel = 2;
constexpr std::uint16_t kFirstObstacleLabel = 1000;

struct SceneObject {
  std::string name;
  std::uint16_t label = kNoLabel;
  std::shared_ptr<const Mesh> mesh;  ///< in the object's own frame, m
  float albedo = 0.6f;               ///< infrared reflectance 0..1 (sensor models use it)
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
};

/// A list of objects; poses change per frame, meshes do not (the renderer caches them by
/// pointer).
struct Scene {
  std::vector<SceneObject> objects;

  /// Adds every link of `robot` that has visual geometry, labelled kFirstLinkLabel + link index.
  void AddRobot(const RobotModel& robot, float albedo = 0.6f);
  /// Sets the robot link poses from ForwardKinematics output, world = T_world_base * base frame.
  void SetRobotPoses(const RobotModel& robot,
                     const std::vector<Eigen::Isometry3d,
                                       Eigen::aligned_allocator<Eigen::Isometry3d>>& T_base_link,
                     const Eigen::Isometry3d& T_world_base = Eigen::Isometry3d::Identity());
  /// The object with this label, or nullptr.
  const SceneObject* FindLabel(std::uint16_t label) const;
  /// Name for a label ("nothing" for kNoLabel, "?" when unknown).
  std::string LabelName(std::uint16_t label) const;
  size_t TriangleCount() const;
};

}  // namespace armsight::sim
