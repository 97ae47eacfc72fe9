#include "robots/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace armsight {

void CheckJointVector(const RobotModel& model, const Eigen::VectorXd& q) {
  if (q.size() != model.dof()) {
    throw std::invalid_argument("expected " + std::to_string(model.dof()) + " joint values, got " +
                                std::to_string(q.size()));
  }
  for (int i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i])) {
      throw std::invalid_argument("joint value for " + model.JointName(i) + " is not finite");
    }
  }
}

double JointPosition(const RobotModel& model, int joint_index, const Eigen::VectorXd& q) {
  const Joint& j = model.joints[joint_index];
  if (j.q_index >= 0) return q[j.q_index];
  if (j.mimic_q_index >= 0) return j.mimic_multiplier * q[j.mimic_q_index] + j.mimic_offset;
  return 0;
}

namespace {
Eigen::Isometry3d JointMotion(const Joint& j, double value) {
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  switch (j.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      M.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      M.translation() = value * j.axis;
      break;
    case JointType::kFixed:
      break;
  }
  return M;
}
}  // namespace

LinkPoses ForwardKinematics(const RobotModel& model, const Eigen::VectorXd& q) {
  CheckJointVector(model, q);
  LinkPoses T_base(model.links.size(), Eigen::Isometry3d::Identity());
  for (size_t i = 1; i < model.links.size(); ++i) {  // links[0] is the root
    const int ji = model.links[i].parent_joint;
    const Joint& j = model.joints[ji];
    T_base[i] =
        T_base[j.parent_link] * j.T_parent_joint * JointMotion(j, JointPosition(model, ji, q));
  }
  return T_base;
}

Eigen::Matrix3Xd PointJacobian(const RobotModel& model, const LinkPoses& poses, int link,
                               const Eigen::Vector3d& p_base) {
  Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, model.dof());
  for (int l = link; model.links[l].parent_joint >= 0;) {
    const int ji = model.links[l].parent_joint;
    const Joint& j = model.joints[ji];
    const int column = j.q_index >= 0 ? j.q_index : j.mimic_q_index;
    const double gain = j.q_index >= 0 ? 1.0 : j.mimic_multiplier;
    if (j.type != JointType::kFixed && column >= 0) {
      // The joint frame moves with the child link: axis and origin from the child's pose.
      const Eigen::Vector3d axis = poses[l].linear() * j.axis;
      if (j.type == JointType::kPrismatic) {
        J.col(column) += gain * axis;
      } else {
        J.col(column) += gain * axis.cross(p_base - poses[l].translation());
      }
    }
    l = j.parent_link;
  }
  return J;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> FrameJacobian(const RobotModel& model,
                                                       const LinkPoses& poses, int link) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.dof());
  J.setZero();
  J.topRows<3>() = PointJacobian(model, poses, link, poses[link].translation());
  for (int l = link; model.links[l].parent_joint >= 0;) {
    const int ji = model.links[l].parent_joint;
    const Joint& j = model.joints[ji];
    const int column = j.q_index >= 0 ? j.q_index : j.mimic_q_index;
    const double gain = j.q_index >= 0 ? 1.0 : j.mimic_multiplier;
    if ((j.type == JointType::kRevolute || j.type == JointType::kContinuous) && column >= 0) {
      J.block<3, 1>(3, column) += gain * (poses[l].linear() * j.axis);
    }
    l = j.parent_link;
  }
  return J;
}

}  // namespace armsight
