#pragma once
/// @file Extrinsic calibration with the robot as the target: the robot's own surface model,
/// posed by forward kinematics at known joint angles, is registered into one camera's depth
/// frames, which fixes all six degrees of freedom of T_world_camera (unlike the table plane,
/// plane_calibration.hpp, which fixes only z, roll and pitch).
///
/// Method: robust point-to-plane ICP over the camera pose (Gauss-Newton, see the .cpp). Data:
/// the frames' camera-frame points, mapped to the world with the current estimate; points near
/// the table (world z < table_z_m + table_clearance_m in the current estimate) and points
/// farther than the correspondence gate from the model are left out. Model: the link clouds
/// (robots/link_cloud.hpp) posed at each view's q, only the surface facing the camera. The gate
/// shrinks from max_correspondence_start_m to max_correspondence_end_m, so the start may be a
/// few cm and degrees off. Several views (frames of the same camera at different q) constrain the
/// pose better than one. No PCL (nanoflann k-d trees).

#include "robots/robot_model.hpp"
#include "robots/surface_cloud.hpp"
#include "calibration/calibration_pose.hpp"
#include "tracker/depth_frame.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <utility>
#include <vector>

namespace armsight::calibration {

struct RobotTargetConfig {
  /** Use every n-th pixel in both directions (1 = all). @pre >= 1 */
  int pixel_stride = 1;
  /** Depths outside (min_depth_m, max_depth_m) are ignored, m. @pre 0 <= min < max */
  double min_depth_m = 0.1;
  double max_depth_m = 8.0;
  /** Point spacing of the link clouds sampled from the visual meshes, m (overload without
      link clouds only). @pre > 0 */
  double model_resolution_m = 0.003;
  /** Height of the table top in the world, m. @pre finite */
  double table_z_m = 0.0;
  /** Points below table_z_m + this (world, current estimate) are the table: left out, m.
      @pre >= 0 */
  double table_clearance_m = 0.02;
  /** Correspondence gate: a data point pairs with the nearest camera-facing model point within
      this distance, m. It starts at max_correspondence_start_m (about the displacement of the
      robot in the initial guess: 5 deg at 1.5 m moves it by 13 cm) and shrinks by
      gate_shrink per iteration to max_correspondence_end_m (a few sigma of the sensor noise).
      @pre 0 < end <= start */
  double max_correspondence_start_m = 0.15;
  double max_correspondence_end_m = 0.02;
  /** @pre in (0, 1] */
  double gate_shrink = 0.8;
  /** Noise model of the residuals, for their weights (maximum likelihood): a depth camera's
      error is along the pixel's ray, sigma_z = depth_sigma_1m_m * z^depth_sigma_exponent (z in
      m), so a point-to-plane residual has sigma = sqrt((sigma_z cos(theta))^2 +
      model_sigma_m^2), theta between the ray and the model normal. model_sigma_m caps the
      weight of surfaces seen at grazing angles (the robot's outline): with 1 mm they dominated
      and the R200 error doubled (their points are less exact than the model says); 3 mm gives
      predicted sigmas (RobotTargetResult::position_std_m) that match the measured errors.
      Defaults: the R200 (structured light, sigma_z = z^2 sigma_d / (f B) = 2.7 mm at 1 m);
      Kinect v2 style ToF: ~1.5 mm, exponent 0. model_sigma_m covers the model's own error
      (sampling, mesh vs the real robot). @pre depth_sigma_1m_m >= 0, exponent finite,
      model_sigma_m > 0 */
  double depth_sigma_1m_m = 0.0027;
  double depth_sigma_exponent = 2.0;
  double model_sigma_m = 0.003;
  /** Huber threshold in sigmas of the residual: larger normalised residuals get weight
      huber_sigmas / |r / sigma| (outliers, sensor artefacts at edges). @pre > 0 */
  double huber_sigmas = 2.0;
  /** Gauss-Newton iterations in all. @pre >= 1 */
  int max_iterations = 100;
  /** Converged when, at the final gate, an update moves no model point within 1 m of the world
      origin by more than this, m (translation + rotation x 1 m), or the pose is back within
      this of where it was two updates ago (correspondences flipping between two sets: a
      2-cycle of ~15 um steps with R200 frames). @pre > 0 */
  double convergence_m = 1e-6;
  /** Fewer matched points than this (all views together) in any iteration: not converged.
      @pre >= 6 */
  int min_correspondences = 300;
  /** A converged estimate with a smaller RobotTargetResult::inlier_fraction is rejected as a
      wrong local minimum (converged = false): measured 0.99 at the right pose, 0.6 in a wrong
      one 17 deg off (R200 frames). @pre in [0, 1] */
  double min_inlier_fraction = 0.9;
  /// Throws std::invalid_argument naming the field, e.g.
  /// "robot_target.pixel_stride: expected >= 1, got 0".
  void ValidateOrThrow() const;
};

/// One view: a frame of the camera being calibrated and the robot's joint angles when it was
/// taken (rad / m, ordered as RobotModel::q_joints). The frame's own T_world_camera is ignored.
using RobotTargetView = std::pair<tracker::DepthFrame, Eigen::VectorXd>;

struct RobotTargetResult {
  /// Gauss-Newton converged at the final gate with enough matched points. When false,
  /// `reason` says why and T_world_camera holds the last estimate (the initial one when
  /// nothing matched); never an exception.
  bool converged = false;
  std::string reason;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  /// All six when converged; none otherwise.
  DofMask determined;
  int iterations = 0;
  double rms_residual_m = 0;      ///< point-to-plane RMS of the final correspondences, m
  int inliers = 0;                ///< final correspondences, all views
  std::vector<int> view_inliers;  ///< per view
  int points = 0;                 ///< valid data points (after the stride), all views
  /// inliers / the data points above the table within the gate of the model's bounding box:
  /// near 1 when the model explains what the camera sees around the robot; low for a wrong
  /// local minimum (or clutter next to the robot).
  double inlier_fraction = 0;
  double final_gate_m = 0;  ///< the correspondence gate of the last iteration, m
  /// Predicted 1-sigma uncertainty from the Gauss-Newton information matrix under the config's
  /// noise model (independent pixels; real sensors correlate neighbours, so take it as a lower
  /// bound): the largest standard deviation of the camera centre over all directions, m, and of
  /// the orientation over all axes, rad. A direction the views barely constrain shows up here.
  double position_std_m = 0;
  double rotation_std_rad = 0;
};

/// The link clouds of every link (link frame; empty for links without visual geometry), as
/// CalibrateFromRobot samples them: SampleLinkCloud at `resolution_m`. Sample once and pass them
/// to the second overload to calibrate several cameras. Throws std::invalid_argument for a bad
/// resolution.
std::vector<SurfaceCloud> SampleRobotLinkClouds(const RobotModel& robot, double resolution_m);

/// Calibrates one camera from 1+ views of the robot, starting from T_world_camera_initial (a
/// nominal pose, or CalibrateFromTablePlane's result). Deterministic. Throws
/// std::invalid_argument for an invalid config, no views, or a q of the wrong size; bad frames
/// (wrong size, no depth, robot out of view) give converged = false.
RobotTargetResult CalibrateFromRobot(const RobotModel& robot,
                                     const std::vector<RobotTargetView>& views,
                                     const Eigen::Isometry3d& T_world_camera_initial,
                                     const RobotTargetConfig& config = {});
/// The same with link clouds from SampleRobotLinkClouds (one per link, link frame).
RobotTargetResult CalibrateFromRobot(const RobotModel& robot,
                                     const std::vector<SurfaceCloud>& link_clouds,
                                     const std::vector<RobotTargetView>& views,
                                     const Eigen::Isometry3d& T_world_camera_initial,
                                     const RobotTargetConfig& config = {});

}  // namespace armsight::calibration
