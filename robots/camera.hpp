#pragma once
/// @file The pinhole camera model with Brown–Conrady distortion, shared by the simulator (which
/// renders through it) and the tracker (which back-projects through it).
///
/// Camera frame: the optical frame (x right, y down, z forward along the optical axis), as ROS
/// `*_optical_frame`s. Depth images hold z in this frame, in metres (0 = invalid), as Kinect and
/// RealSense report it.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace armsight {

/// Brown–Conrady (OpenCV "plumb_bob") coefficients: radial k1, k2, k3, tangential p1, p2.
struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool IsZero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
};

/// The largest image side (px) a camera may have: larger is a typo, not a camera.
constexpr int kMaxImageSide = 16384;

struct CameraIntrinsics {
  int width = 640;    ///< px
  int height = 480;   ///< px
  double fx = 525.0;  ///< px
  double fy = 525.0;  ///< px
  double cx = 319.5;  ///< px; pixel centres are at integer coordinates
  double cy = 239.5;  ///< px
  Distortion distortion;
  /// Throws config::ConfigError (a std::invalid_argument) naming the field ("intrinsics.fx:
  /// expected > 0, got -1"); width and height in [1, kMaxImageSide].
  void ValidateOrThrow() const;
};

/// Distorts normalised image coordinates (x/z, y/z).
Eigen::Vector2d Distort(const Distortion& d, const Eigen::Vector2d& xy);
/// Inverse of Distort by fixed-point iteration (converges for the mild distortion of depth
/// cameras; 20 iterations).
Eigen::Vector2d Undistort(const Distortion& d, const Eigen::Vector2d& xy_distorted);

/// Pixel (u, v) of a point in the camera frame (z > 0), with distortion.
Eigen::Vector2d Project(const CameraIntrinsics& K, const Eigen::Vector3d& p_camera);
/// The point in the camera frame at pixel (u, v) with depth z (the optical-axis coordinate).
Eigen::Vector3d Unproject(const CameraIntrinsics& K, double u, double v, double z);

/// Horizontal and vertical field of view in radians (undistorted pinhole).
double HorizontalFov(const CameraIntrinsics& K);
double VerticalFov(const CameraIntrinsics& K);

/// Pose of a camera (optical frame) at `eye` looking at `target`, image "up" towards `up`
/// (world frame). Throws std::invalid_argument when eye == target or up is along the view.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// The optical frame of a camera whose body (x forward, y left, z up, as ROS camera_link) is at
/// `xyz` with fixed-axis roll, pitch, yaw in radians (R_world_body = Rz(yaw) Ry(pitch) Rx(roll);
/// positive pitch tilts the view down). What rig files' `xyz` + `rpy_deg` mean.
Eigen::Isometry3d CameraPoseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);
/// The inverse: roll, pitch, yaw (rad; yaw in (-pi, pi]) of a camera's optical-frame pose.
Eigen::Vector3d CameraRollPitchYaw(const Eigen::Isometry3d& T_world_camera);

}  // namespace armsight
