#include "robots/dh_check.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace armsight {
namespace {
double RotationAngle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }
}  // namespace

DhCheckResult CheckDhAgainstModel(const DhTable& table, const RobotModel& model, int samples,
                                  std::uint32_t seed) {
  const size_t n = table.rows.size();
  if (static_cast<int>(n) != model.dof()) {
    throw std::invalid_argument("DH table has " + std::to_string(n) + " rows, robot '" +
                                model.name + "' has " + std::to_string(model.dof()) + " joints");
  }
  std::vector<int> link(n);
  for (size_t i = 0; i < n; ++i) {
    if (model.JointName(static_cast<int>(i)) != table.rows[i].joint) {
      throw std::invalid_argument(
          "DH row " + std::to_string(i + 1) + " names joint '" + table.rows[i].joint + "', but q[" +
          std::to_string(i) + "] of the robot is '" + model.JointName(static_cast<int>(i)) + "'");
    }
    link[i] = model.LinkIndex(table.rows[i].link.empty()
                                  ? model.links[model.joints[model.q_joints[i]].child_link].name
                                  : table.rows[i].link);
  }
  const int base = model.LinkIndex(table.base_frame);
  const int tool = table.tool_frame.empty() ? -1 : model.LinkIndex(table.tool_frame);

  DhCheckResult r;
  r.samples = samples;
  r.attachment_position_error.assign(n, 0);
  r.attachment_rotation_error.assign(n, 0);
  r.axis_offset_error.assign(n, 0);
  r.axis_angle_error.assign(n, 0);
  r.tool_position_error = tool < 0 ? NAN : 0;
  r.tool_rotation_error = tool < 0 ? NAN : 0;
  std::mt19937 rng(seed);
  LinkPoses first_attachment(n);
  for (int s = 0; s < samples; ++s) {
    const Eigen::VectorXd q = RandomConfiguration(model, rng);
    const LinkPoses urdf = ForwardKinematics(model, q);
    const Eigen::Isometry3d T_world_base = urdf[base];
    const LinkPoses dh = DhForwardKinematics(table, q);
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Isometry3d T_world_dh = T_world_base * dh[i + 1];
      const Eigen::Isometry3d attach = urdf[link[i]].inverse() * T_world_dh;
      if (s == 0) first_attachment[i] = attach;
      r.attachment_position_error[i] =
          std::max(r.attachment_position_error[i],
                   (attach.translation() - first_attachment[i].translation()).norm());
      r.attachment_rotation_error[i] =
          std::max(r.attachment_rotation_error[i],
                   RotationAngle(first_attachment[i].linear().transpose() * attach.linear()));
      // Joint i+1 turns about z of DH frame i; URDF joint of row i: the child link's frame.
      const Joint& j = model.joints[model.q_joints[i]];
      const Eigen::Vector3d urdf_axis = urdf[j.child_link].linear() * j.axis;
      const Eigen::Vector3d urdf_origin = urdf[j.child_link].translation();
      const Eigen::Isometry3d T_world_prev = T_world_base * dh[i];
      const Eigen::Vector3d z = T_world_prev.linear().col(2);
      r.axis_angle_error[i] =
          std::max(r.axis_angle_error[i], std::atan2(z.cross(urdf_axis).norm(), z.dot(urdf_axis)));
      r.axis_offset_error[i] =
          std::max(r.axis_offset_error[i],
                   (T_world_prev.translation() - urdf_origin).cross(urdf_axis).norm());
    }
    if (tool >= 0) {
      const Eigen::Isometry3d T_world_dh = T_world_base * dh[n];
      r.tool_position_error = std::max(
          r.tool_position_error, (T_world_dh.translation() - urdf[tool].translation()).norm());
      r.tool_rotation_error =
          std::max(r.tool_rotation_error,
                   RotationAngle(urdf[tool].linear().transpose() * T_world_dh.linear()));
    }
  }
  for (size_t i = 0; i < n; ++i) {
    r.max_position_error =
        std::max({r.max_position_error, r.attachment_position_error[i], r.axis_offset_error[i]});
    r.max_rotation_error =
        std::max({r.max_rotation_error, r.attachment_rotation_error[i], r.axis_angle_error[i]});
  }
  if (tool >= 0) {
    r.max_position_error = std::max(r.max_position_error, r.tool_position_error);
    r.max_rotation_error = std::max(r.max_rotation_error, r.tool_rotation_error);
  }
  return r;
}

}  // namespace armsight
