#pragma once
/// @file The joint torques gravity puts on a robot at rest, from its links' masses and centres
/// of mass: tau = sum over links l of J_l(c_l)^T m_l g (virtual work; J_l the point Jacobian of
/// link l's centre of mass c_l). A positive tau_j turns joint j in its positive sense.

#include "robots/robot_model.hpp"

#include <Eigen/Core>

namespace armsight {

/// Gravity torques (N m; N for a prismatic joint) on every q entry at `q`, with `gravity` in
/// the base frame (m/s^2, e.g. (0, 0, -9.81)).
Eigen::VectorXd GravityTorques(const RobotModel& robot, const Eigen::VectorXd& q,
                               const Eigen::Vector3d& gravity);

/// Gravity sag of compliant joints: how far each joint's link turns past its motor's angle
/// under gravity, tau / stiffness (rad), with one `stiffness` (N m / rad) for every joint.
/// @pre stiffness > 0
Eigen::VectorXd GravitySag(const RobotModel& robot, const Eigen::VectorXd& q,
                           const Eigen::Vector3d& gravity, double stiffness);

}  // namespace armsight
