#pragma once
/// @file The renderable scene of a simulated world: robot links, table, obstacles and moving
/// occluders, each with its label, posed for a sim instant.

#include "robots/kinematics.hpp"
#include "sim/world/environment.hpp"
#include "sim/render/scene.hpp"

namespace armsight::sim {

/// Robot links (labels kFirstLinkLabel + link index), the table (kTableLabel) and environment
/// objects (kFirstObstacleLabel + k, in Environment::ObjectAt order), with their meshes.
Scene BuildScene(const RobotModel& robot, const Environment& env, float robot_albedo = 0.6f,
                 float table_albedo = 0.5f, float object_albedo = 0.4f);

/// Poses everything for sim time `t`: links from `T_world_link` (ForwardKinematics in the world
/// frame = base_link), environment objects from their paths.
void PoseScene(Scene& scene, const RobotModel& robot, const LinkPoses& T_world_link,
               const Environment& env, double t);

}  // namespace armsight::sim
