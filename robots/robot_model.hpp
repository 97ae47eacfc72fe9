#pragma once
/// @file The robot model: links, joints, geometry and inertia, as loaded from a URDF.

#include "robots/mesh.hpp"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace armsight {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

/// "fixed", "revolute", "continuous", "prismatic".
const char* ToString(JointType type);

/// Mass properties of a link, in the link frame.
struct Inertial {
  double mass = 0;                                    ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass, m, link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg m², about the COM, link axes
};

struct Link {
  std::string name;
  int parent_joint = -1;  ///< index into RobotModel::joints; -1 for the root link
  Inertial inertial;
  Mesh visual;     ///< all <visual> geometry merged, in the link frame, metres
  Mesh collision;  ///< all <collision> geometry merged (the visual when none is given)
  std::vector<std::string> mesh_files;  ///< resolved mesh paths, for reports and messages
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  /// Pose of the joint frame (= the child link frame at zero motion) in the parent link frame.
  Eigen::Isometry3d T_parent_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint frame
  double lower = 0;                                 ///< rad or m; -inf for continuous joints
  double upper = 0;                                 ///< rad or m; +inf for continuous joints
  double max_velocity = 0;  ///< rad/s or m/s (URDF `velocity`); 0 = not given
  double max_effort = 0;    ///< N m or N (URDF `effort`); 0 = not given
  int q_index = -1;         ///< position in the joint vector q; -1 for fixed and mimic joints
  /// Mimic joints follow another: value = multiplier * q[mimic_q_index] + offset.
  int mimic_q_index = -1;
  double mimic_multiplier = 1;
  double mimic_offset = 0;
};

/// An immutable robot: a tree of links joined by joints. `links` lists parents before children
/// (links[0] is the root); q holds the non-fixed, non-mimic joints in URDF document order.
struct RobotModel {
  std::string name;
  std::string source;  ///< the file it was loaded from
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<int> q_joints;  ///< q_joints[i] = index into `joints` of q[i]

  int dof() const { return static_cast<int>(q_joints.size()); }
  /// Index of the link with this name; throws std::out_of_range listing the known names.
  int LinkIndex(const std::string& link_name) const;
  /// -1 when there is no such link.
  int FindLink(const std::string& link_name) const;
  /// Index of the joint with this name; throws std::out_of_range listing the known names.
  int JointIndex(const std::string& joint_name) const;
  /// Name of q[i]'s joint.
  const std::string& JointName(int q_index) const { return joints[q_joints[q_index]].name; }
  /// Lower and upper position limits of every q entry.
  Eigen::VectorXd LowerLimits() const;
  Eigen::VectorXd UpperLimits() const;
  /// Sum of link masses, kg.
  double TotalMass() const;
};

/// The link whose origin is the TCP: gripper_tcp, else tool0, else the last link.
int TcpLink(const RobotModel& robot);

}  // namespace armsight
