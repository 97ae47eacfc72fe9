#include "robots/tool_mount.hpp"

#include <stdexcept>

namespace armsight {

RobotModel MountTool(const RobotModel& robot, const RobotModel& tool, const std::string& mount_link,
                     const Eigen::Isometry3d& T_mount_tool) {
  const int mount = robot.FindLink(mount_link);
  if (mount < 0) {
    throw std::invalid_argument("cannot mount tool '" + tool.name + "': robot '" + robot.name +
                                "' has no link '" + mount_link + "'");
  }
  for (const auto& l : tool.links) {
    if (robot.FindLink(l.name) >= 0) {
      throw std::invalid_argument("cannot mount tool '" + tool.name + "': link name '" + l.name +
                                  "' is already used by robot '" + robot.name + "'");
    }
  }
  RobotModel out = robot;
  out.name = robot.name + "+" + tool.name;
  const int link_offset = static_cast<int>(robot.links.size());
  const int joint_offset = static_cast<int>(robot.joints.size()) + 1;  // +1: the mount joint
  const int q_offset = robot.dof();

  Joint fixed;
  fixed.name = mount_link + "-" + tool.links.front().name;
  fixed.type = JointType::kFixed;
  fixed.parent_link = mount;
  fixed.child_link = link_offset;
  fixed.T_parent_joint = T_mount_tool;
  for (const auto& j : robot.joints) {
    if (j.name == fixed.name) {
      throw std::invalid_argument("cannot mount tool '" + tool.name + "': joint name '" +
                                  fixed.name + "' is already used");
    }
  }
  out.joints.push_back(fixed);

  for (const auto& l : tool.links) {
    Link copy = l;
    copy.parent_joint = l.parent_joint < 0 ? joint_offset - 1 : l.parent_joint + joint_offset;
    out.links.push_back(std::move(copy));
  }
  for (const auto& j : tool.joints) {
    for (const auto& r : robot.joints) {
      if (r.name == j.name) {
        throw std::invalid_argument("cannot mount tool '" + tool.name + "': joint name '" + j.name +
                                    "' is already used by robot '" + robot.name + "'");
      }
    }
    Joint copy = j;
    copy.parent_link += link_offset;
    copy.child_link += link_offset;
    if (copy.q_index >= 0) copy.q_index += q_offset;
    if (copy.mimic_q_index >= 0) copy.mimic_q_index += q_offset;
    out.joints.push_back(copy);
  }
  for (int qj : tool.q_joints) out.q_joints.push_back(qj + joint_offset);
  return out;
}

}  // namespace armsight
