#pragma once
/// @file Shared vocabulary of the extrinsic calibrations (plane_calibration, robot_target_
/// calibration): which degrees of freedom a method determined, the camera's roll/pitch/yaw, and
/// the error of an estimate against the truth. Plain Eigen.
///
/// Roll, pitch and yaw of a camera are those of its *body* frame (x forward = the optical axis,
/// y left, z up), Z-Y-X (yaw about world z, then pitch about the new y, then roll about the new
/// x), as the rig files' `rpy_deg`: a camera with rpy (0, 30 deg, 180 deg) looks along world -x,
/// 30 deg down. Yaw is the heading of the optical axis; positive pitch looks down.

#include "robots/camera.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace armsight::calibration {

/// Which of the six degrees of freedom of T_world_camera a calibration determined; the others
/// are copied from the nominal pose it was given. x, y, z: the translation in the world frame;
/// roll, pitch, yaw: as in the file comment.
struct DofMask {
  bool x = false, y = false, z = false, roll = false, pitch = false, yaw = false;
  static DofMask All() { return {true, true, true, true, true, true}; }
  static DofMask None() { return {}; }
  int Count() const { return x + y + z + roll + pitch + yaw; }
  /// The determined ones, space separated, e.g. "z roll pitch"; "none" when none.
  std::string ToString() const;
  bool operator==(const DofMask& o) const {
    return x == o.x && y == o.y && z == o.z && roll == o.roll && pitch == o.pitch && yaw == o.yaw;
  }
};

// CameraRollPitchYaw and CameraPoseFromXyzRpy (the rig files' xyz + rpy_deg) live in
// robots/camera.hpp, shared with the simulator.
using armsight::CameraPoseFromXyzRpy;
using armsight::CameraRollPitchYaw;

/// An estimate against the truth.
struct PoseError {
  double translation_m = 0;  ///< |t_estimate - t_truth|, m
  double rotation_rad = 0;   ///< angle of R_truth^T R_estimate, rad, in [0, pi]
  /// Per-axis differences estimate - truth: translation (world x, y, z), m, and body
  /// (roll, pitch, yaw), rad, wrapped to (-pi, pi].
  Eigen::Vector3d translation_xyz_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();
  double translation_mm() const { return translation_m * 1e3; }
  double rotation_deg() const { return rotation_rad * 180.0 / M_PI; }
  /// "0.12 mm, 0.004 deg" (for reports and messages).
  std::string ToString() const;
};

PoseError ComparePoses(const Eigen::Isometry3d& T_world_camera_estimate,
                       const Eigen::Isometry3d& T_world_camera_truth);

}  // namespace armsight::calibration
