#include "harness/pipeline/belief_calibration.hpp"

#include "harness/pipeline/scenario_calibration.hpp"

namespace armsight::harness {

std::vector<CameraBelief> ResolveCameraBeliefs(const Scenario& s) {
  std::vector<CameraBelief> beliefs = ResolveBelief(s.belief, s.cameras, s.seed);
  if (s.belief.calibrate.empty()) return beliefs;
  CalibrateOptions o;
  o.robot_poses = s.belief.calibration_poses;
  o.seed_salt = 0xCA11B4A7Eull;  // calibration frames' noise differs from the tracked frames'
  for (const CameraBelief& b : beliefs) {
    o.start_poses.push_back(b.T_world_camera);
    o.intrinsics.push_back(b.intrinsics);
  }
  const std::vector<CameraCalibration> result = CalibrateScenario(s, o);
  for (size_t i = 0; i < beliefs.size(); ++i) {
    const CameraCalibration& c = result[i];
    CameraBelief& b = beliefs[i];
    if (s.belief.calibrate == "robot" && c.robot_converged) {
      b.T_world_camera = c.T_world_camera_robot;
      b.calibration = "robot as target";
    } else if (c.plane_converged) {
      b.T_world_camera = c.T_world_camera_plane;
      b.calibration = s.belief.calibrate == "robot"
                          ? "table plane (robot as target did not converge: " + c.reason + ")"
                          : "table plane (" + c.plane_dofs + ")";
    } else {
      b.calibration = "start guess (no method converged: " + c.reason + ")";
    }
    const Eigen::Isometry3d T_true_believed =
        s.cameras[i].T_world_camera.inverse() * b.T_world_camera;
    b.pose_error_m = T_true_believed.translation().norm();
    b.pose_error_rad = Eigen::AngleAxisd(T_true_believed.linear()).angle();
  }
  return beliefs;
}

}  // namespace armsight::harness
