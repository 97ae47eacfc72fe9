#pragma once
/// @file A TCP pose target as a joint target: damped least-squares inverse kinematics on the
/// tracker's model (FrameJacobian, robots/kinematics.hpp), started from a given configuration,
/// joints kept within their limits.

#include "robots/robot_model.hpp"

#include <Eigen/Geometry>

namespace armsight::control {

struct IkResult {
  Eigen::VectorXd q;                 ///< rad
  double position_error_m = 0;       ///< |p(q) - p_target|
  double orientation_error_rad = 0;  ///< angle of R(q)^T R_target
  int iterations = 0;
  bool converged = false;  ///< within 0.1 mm and 0.01°
};

/// Solves FK(model, q).link(tcp_link) = T_base_tcp, from `q_start`. Never throws for an
/// unreachable pose: it returns the closest configuration found with converged = false; throws
/// std::invalid_argument for an unknown link or a wrong-size q_start.
IkResult SolveTcpTarget(const RobotModel& model, int tcp_link, const Eigen::Isometry3d& T_base_tcp,
                        const Eigen::VectorXd& q_start, int max_iterations = 200);

}  // namespace armsight::control
