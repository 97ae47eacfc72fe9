#pragma once
/// @file Extrinsic calibration from the table plane: the reference paper's method (Sec. IV,
/// Eq. (7)). RANSAC finds the table (the plane the robot stands on, world z = table_z_m) in the
/// camera's cloud; its normal in the camera frame is the world's up direction, which fixes the
/// camera's roll and pitch (Eq. (7): the dihedral angle between the plane normal and the
/// camera's image-plane normal), and its distance is the camera's height above the table.
///
/// A plane fixes ONLY these three degrees of freedom (z, roll, pitch): sliding the camera
/// parallel to the table (x, y) or turning it about the vertical (yaw) leaves the plane where it
/// is in the camera frame. They are copied from the nominal pose the caller supplies (measured by
/// hand, from the rig drawing), and PlaneCalibrationResult::determined says so. For all six, use
/// robot_target_calibration.hpp (the robot as target), e.g. starting from this result.
/// PCL stays in plane_calibration.cpp.

#include "calibration/calibration_pose.hpp"
#include "tracker/depth_frame.hpp"

#include <Eigen/Geometry>

#include <string>

namespace armsight::calibration {

struct PlaneCalibrationConfig {
  /** Use every n-th pixel in both directions (1 = all). @pre >= 1 */
  int pixel_stride = 2;
  /** Depths outside (min_depth_m, max_depth_m) are ignored, m. @pre 0 <= min < max */
  double min_depth_m = 0.1;
  double max_depth_m = 8.0;
  /** RANSAC inlier distance from the plane, m (PCL SACSegmentation, SACMODEL_PLANE). Wide
      enough for the sensor's noise at the table's range: R200 at 2.5 m has sigma_z ~ 17 mm.
      @pre > 0 */
  double ransac_distance_m = 0.02;
  /** RANSAC iterations. @pre >= 1 */
  int ransac_iterations = 1000;
  /** After RANSAC: refine the plane by iteratively reweighted least squares of the points
      within this distance of it, m, re-selected around each iterate (Tukey biweights with a
      robust, median-based scale); 0 = keep PCL's least-squares fit of the RANSAC inliers (R200
      frames: up to 7 mm / 0.4 deg off). @pre >= 0 */
  double refine_scale_m = 0.03;
  /** Refine in inverse depth (1/z is linear in x/z, y/z on a plane; stereo and structured-light
      noise is Gaussian in disparity ~ 1/z with one sigma, so this is the maximum-likelihood
      fit); false: orthogonal distances (total least squares; noise perpendicular to the table,
      e.g. ToF at moderate angles). */
  bool inverse_depth_fit = true;
  /** A plane needs at least this many inlier points to count as the table. @pre >= 3 */
  int min_inliers = 1000;
  /** The table's normal may be at most this far from the nominal pose's up direction, rad:
      planes beyond it (walls, the robot's faces) are not the table. @pre in (0, pi/2] */
  double max_normal_deviation_rad = 15.0 * M_PI / 180.0;
  /** The table's height in the nominal pose may be at most this far from table_z_m, m: rejects
      horizontal faces of the robot and other furniture. @pre > 0 */
  double max_height_deviation_m = 0.10;
  /** Planes to try: when the largest plane is not the table, its inliers are removed and RANSAC
      runs again, up to this many times in all. @pre >= 1 */
  int max_planes = 3;
  /** Height of the table top in the world, m (the robot's base stands on it). @pre finite */
  double table_z_m = 0.0;
  /// Throws std::invalid_argument naming the field, e.g.
  /// "plane_calibration.pixel_stride: expected >= 1, got 0".
  void ValidateOrThrow() const;
};

struct PlaneCalibrationResult {
  /// A table plane was found and passed the checks. When false, T_world_camera is the nominal
  /// pose, determined is none and `reason` says why; never an exception.
  bool converged = false;
  std::string reason;
  /// The estimate: z, roll, pitch from the plane; x, y, yaw from the nominal pose.
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  /// z roll pitch when converged; none otherwise.
  DofMask determined;
  /// The table in the camera frame: n . p + d = 0, n unit pointing towards the camera (so d > 0
  /// is the camera's distance from the table plane).
  Eigen::Vector4d plane_camera = Eigen::Vector4d::Zero();
  /// Eq. (7): the angle between the plane normal and the image-plane normal (the optical axis),
  /// rad. The camera's pitch (down) is this minus pi/2.
  double dihedral_angle_rad = 0;
  double height_m = 0;        ///< camera centre above the table plane, m (= d)
  int points = 0;             ///< valid points in the frame (after the stride)
  int inliers = 0;            ///< points on the table plane (within ransac_distance_m)
  double rms_residual_m = 0;  ///< RMS distance of the inliers from the plane, m
  int planes_tried = 0;       ///< RANSAC runs (one per candidate plane)
  int refine_iterations = 0;  ///< iterations of the reweighted refinement
};

/// Calibrates one camera from one depth frame showing (part of) the table. `frame`'s own
/// T_world_camera is ignored; T_world_camera_nominal supplies x, y, yaw and is the reference
/// for the plane checks (normal and height). Deterministic (PCL's RANSAC with its fixed seed).
/// Throws std::invalid_argument only for an invalid config; bad frames (wrong size, no valid
/// depth, no table in view) give converged = false.
PlaneCalibrationResult CalibrateFromTablePlane(const tracker::DepthFrame& frame,
                                               const Eigen::Isometry3d& T_world_camera_nominal,
                                               const PlaneCalibrationConfig& config = {});

}  // namespace armsight::calibration
