#pragma once
/// @file Loading the robot a command names: `--robot PATH [--tool PATH]`.

#include "robots/robot_model.hpp"

#include <string>

namespace armsight::harness {

/// The bundled IRB 120 folder: robots/irb120_cad in the source tree (ABB's CAD meshes; the
/// procedural robots/irb120 is the named variant for speed).
std::string BundledRobotPath();
/// The bundled two-finger gripper folder.
std::string BundledGripperPath();

/// Loads `robot_path` (folder or URDF) and, when `tool_path` is not empty, mounts that tool on
/// the robot's tool0. `tool_path` "gripper" names the bundled gripper. Throws for a robot
/// without movable joints (CheckTrackable).
RobotModel LoadRobotWithTool(const std::string& robot_path, const std::string& tool_path,
                             bool load_geometry);

}  // namespace armsight::harness
