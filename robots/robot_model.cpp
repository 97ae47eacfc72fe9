#include "robots/robot_model.hpp"

#include <stdexcept>

namespace armsight {

const char* ToString(JointType type) {
  switch (type) {
    case JointType::kFixed:
      return "fixed";
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
  }
  return "?";
}

namespace {
template <typename Items>
std::string NameList(const Items& items) {
  std::string list;
  for (const auto& item : items) list += (list.empty() ? "" : ", ") + item.name;
  return list;
}
}  // namespace

int RobotModel::FindLink(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::LinkIndex(const std::string& link_name) const {
  const int i = FindLink(link_name);
  if (i < 0) {
    throw std::out_of_range("robot '" + name + "' has no link '" + link_name +
                            "'; its links are: " + NameList(links));
  }
  return i;
}

int RobotModel::JointIndex(const std::string& joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  throw std::out_of_range("robot '" + name + "' has no joint '" + joint_name +
                          "'; its joints are: " + NameList(joints));
}

Eigen::VectorXd RobotModel::LowerLimits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[q_joints[i]].lower;
  return v;
}

Eigen::VectorXd RobotModel::UpperLimits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[q_joints[i]].upper;
  return v;
}

double RobotModel::TotalMass() const {
  double m = 0;
  for (const auto& l : links) m += l.inertial.mass;
  return m;
}

int TcpLink(const RobotModel& robot) {
  for (const char* name : {"gripper_tcp", "tool0"}) {
    if (robot.FindLink(name) >= 0) return robot.FindLink(name);
  }
  return static_cast<int>(robot.links.size()) - 1;
}

}  // namespace armsight
