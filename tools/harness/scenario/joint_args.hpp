#pragma once
/// @file Joint vectors at the command-line edge: degrees in, radians inside.

#include "robots/robot_model.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace armsight::harness {

/// Parses "q1,q2,...,qn" (degrees, commas, optional spaces) for `model`; returns radians
/// (metres for prismatic joints, given in millimetres). Throws std::invalid_argument:
/// "--q: expected 6 comma-separated joint values (degrees), got 5" or
/// "--q: value 3 ('abc') is not a number".
Eigen::VectorXd ParseJointValues(const std::string& text, const RobotModel& model,
                                 const std::string& flag = "--q");

/// Human-readable warnings for values outside the joint limits (empty when all are inside).
std::vector<std::string> LimitWarnings(const RobotModel& model, const Eigen::VectorXd& q);

}  // namespace armsight::harness
