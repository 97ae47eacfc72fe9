#pragma once
/// @file Both extrinsic calibration methods (calibration/) on a scenario's rendered frames, against
/// the simulator's true camera poses: what `armsight calibrate` reports and what
/// `belief.extrinsics.calibrate` hands the tracker (harness/pipeline/belief_calibration.hpp).

#include "harness/scenario/scenario.hpp"
#include "calibration/calibration_pose.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace armsight::harness {

struct CalibrateOptions {
  int robot_poses = 3;     ///< robot-as-target views per camera (trajectory samples), 1..3+
  double perturb_mm = 30;  ///< the nominal/initial guess: the true pose moved this far...
  double perturb_deg = 3;  ///< ...and turned this much, in a seeded random direction
  /// Per camera, the guess to start from instead (belief.extrinsics.calibrate); empty: the
  /// perturbed truth above.
  std::vector<Eigen::Isometry3d> start_poses;
  /// Per camera, the intrinsics the calibration is told (a belief's); empty: the true ones.
  std::vector<CameraIntrinsics> intrinsics;
  std::uint64_t seed_salt =
      0;  ///< XORed into the frames' noise seeds (calibration frames in a run)
  /// Called after each step, `progress(done, total)`: a step is one rendered view or one
  /// camera's solve (both methods), cameras x (robot_poses + 1) in all.
  std::function<void(int, int)> progress;
};

struct CameraCalibration {
  std::string camera;
  calibration::PoseError nominal_error;  ///< of the starting guess
  calibration::PoseError plane_error;    ///< the paper's method (roll, pitch, height only)
  bool plane_converged = false;
  std::string plane_dofs;
  calibration::PoseError robot_error;  ///< robot as target (all six)
  bool robot_converged = false;
  std::string reason;  ///< why a method did not converge
  Eigen::Isometry3d T_world_camera_robot = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_camera_plane = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_camera_start = Eigen::Isometry3d::Identity();  ///< the guess
};

/// Renders each camera's frames (the scenario's sensor noise) at `robot_poses` configurations of
/// the trajectory, runs both methods from the perturbed guess, and compares with the truth.
std::vector<CameraCalibration> CalibrateScenario(const Scenario& scenario,
                                                 const CalibrateOptions& options);

}  // namespace armsight::harness
