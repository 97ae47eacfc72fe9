#pragma once
/// @file What a robot must have for armsight to track it and compute its kinematics.

#include "robots/robot_model.hpp"

namespace armsight {

/// Throws std::invalid_argument naming the URDF file and the robot when it has no movable
/// (revolute, continuous or prismatic, not mimic) joint: such a model loads (a tool, a fixture)
/// but nothing can be tracked, calibrated or posed on it.
void CheckTrackable(const RobotModel& robot);

}  // namespace armsight
