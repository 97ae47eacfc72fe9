#pragma once
/// @file The JSON of `armsight fk` (architecture contract):
/// {"frames": {"base_link": {"position_m": [x, y, z], "quaternion_wxyz": [w, x, y, z]}, ...}}

#include "robots/kinematics.hpp"

#include <nlohmann/json.hpp>

namespace armsight::harness {

/// Pose of every link frame in the base frame, in model.links order. The quaternion has w >= 0.
nlohmann::ordered_json FkJson(const RobotModel& model, const LinkPoses& poses);

}  // namespace armsight::harness
