#pragma once
/// @file Denavit–Hartenberg tables and their forward kinematics (Eq. 1, 2 and 5 of the paper).

#include "robots/kinematics.hpp"

#include <string>
#include <vector>

namespace armsight {

enum class DhConvention {
  /// Distal (Denavit–Hartenberg 1955, the paper's Eq. 1):
  /// T_{i-1,i} = Rot_z(theta_i) Trans_z(d_i) Trans_x(a_i) Rot_x(alpha_i).
  kStandard,
  /// Proximal (Craig 1986): T_{i-1,i} = Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i)
  /// Trans_z(d_i); each row holds the alpha and a of the previous frame.
  kModified,
};

struct DhRow {
  std::string joint;        ///< URDF joint this row's theta belongs to
  std::string link;         ///< URDF link that frame i is fixed to
  double theta_offset = 0;  ///< rad; theta_i = q_i + theta_offset
  double d = 0;             ///< m
  double a = 0;             ///< m
  double alpha = 0;         ///< rad
};

struct DhTable {
  DhConvention convention = DhConvention::kStandard;
  std::string base_frame = "base_link";  ///< URDF frame that DH frame 0 coincides with
  std::string tool_frame;                ///< URDF frame that DH frame n coincides with ("" = none)
  std::vector<DhRow> rows;
};

/// Loads a DH YAML file (see robots/irb120/dh.yaml). Lengths in `length_unit` (m or mm),
/// angles in `angle_unit` (deg or rad). Throws std::runtime_error "FILE:LINE: ..." naming the key.
DhTable LoadDhTable(const std::string& path);

/// One DH transform in the given convention (Eq. 5 for kStandard).
Eigen::Isometry3d DhTransform(DhConvention convention, double theta, double d, double a,
                              double alpha);

/// T_0_i for i = 0..n (n+1 poses; T_0_0 = identity) by the chain product of Eq. (2).
/// Throws std::invalid_argument unless q.size() == rows.size().
LinkPoses DhForwardKinematics(const DhTable& table, const Eigen::VectorXd& q);

}  // namespace armsight
