#include "robots/gravity.hpp"

#include "robots/kinematics.hpp"

#include <stdexcept>

namespace armsight {

Eigen::VectorXd GravityTorques(const RobotModel& robot, const Eigen::VectorXd& q,
                               const Eigen::Vector3d& gravity) {
  const LinkPoses poses = ForwardKinematics(robot, q);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(robot.dof());
  for (size_t l = 0; l < robot.links.size(); ++l) {
    const Inertial& in = robot.links[l].inertial;
    if (in.mass <= 0) continue;
    const Eigen::Vector3d c = poses[l] * in.com;
    // The force m g at c does work f . dc = f . J dq, so it acts as tau = J^T f.
    tau += PointJacobian(robot, poses, static_cast<int>(l), c).transpose() * (in.mass * gravity);
  }
  return tau;
}

Eigen::VectorXd GravitySag(const RobotModel& robot, const Eigen::VectorXd& q,
                           const Eigen::Vector3d& gravity, double stiffness) {
  if (!(stiffness > 0)) throw std::invalid_argument("GravitySag: stiffness must be > 0");
  return GravityTorques(robot, q, gravity) / stiffness;
}

}  // namespace armsight
