#include "harness/pipeline/scenario_calibration.hpp"

#include "harness/pipeline/sim_frames.hpp"

#include "robots/kinematics.hpp"
#include "robots/link_cloud.hpp"
#include "sim/cameras/camera_capture.hpp"
#include "sim/render/scene_builder.hpp"
#include "calibration/plane_calibration.hpp"
#include "calibration/robot_target_calibration.hpp"

#include <random>
#include <stdexcept>

namespace armsight::harness {
namespace {

Eigen::Isometry3d Perturb(const Eigen::Isometry3d& T, double mm, double deg, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  const Eigen::Vector3d dt = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * mm * 1e-3;
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::AngleAxisd(deg * M_PI / 180.0, axis).toRotationMatrix() * T.linear();
  out.translation() += dt;
  return out;
}

}  // namespace

std::vector<CameraCalibration> CalibrateScenario(const Scenario& s, const CalibrateOptions& o) {
  if (o.robot_poses < 1)
    throw std::invalid_argument("--poses: expected >= 1, got " + std::to_string(o.robot_poses));
  sim::Scene scene = sim::BuildScene(s.robot, s.environment);
  sim::Renderer renderer;
  std::vector<Eigen::VectorXd> poses;
  for (int k = 0; k < o.robot_poses; ++k) {
    poses.push_back(
        s.trajectory->Position(o.robot_poses == 1 ? 0.0 : s.duration_s * k / (o.robot_poses - 1)));
  }
  std::vector<SurfaceCloud> link_clouds;
  LinkCloudOptions cloud_options;
  cloud_options.resolution = 0.003;
  for (const auto& l : s.tracker_robot.links)
    link_clouds.push_back(SampleLinkCloud(l.visual, cloud_options));

  std::mt19937_64 rng(s.seed);
  std::vector<CameraCalibration> out;
  const int steps = static_cast<int>(s.cameras.size()) * (o.robot_poses + 1);
  int done = 0;
  const auto step = [&] {
    if (o.progress) o.progress(++done, steps);
  };
  for (size_t ci = 0; ci < s.cameras.size(); ++ci) {
    const sim::CameraConfig& cam = s.cameras[ci];
    CameraCalibration r;
    r.camera = cam.name;
    if (!o.start_poses.empty() && o.start_poses.size() != s.cameras.size()) {
      throw std::invalid_argument("CalibrateScenario: one start pose per camera expected");
    }
    if (!o.intrinsics.empty() && o.intrinsics.size() != s.cameras.size()) {
      throw std::invalid_argument("CalibrateScenario: one set of intrinsics per camera expected");
    }
    const Eigen::Isometry3d nominal =
        o.start_poses.empty() ? Perturb(cam.T_world_camera, o.perturb_mm, o.perturb_deg, rng)
                              : o.start_poses[ci];
    r.T_world_camera_start = nominal;
    r.nominal_error = calibration::ComparePoses(nominal, cam.T_world_camera);
    std::vector<calibration::RobotTargetView> views;
    for (size_t k = 0; k < poses.size(); ++k) {
      const Eigen::VectorXd q = poses[k];
      const sim::ScenePoser pose = [&](sim::Scene& sc, double t) {
        sim::PoseScene(sc, s.robot, ForwardKinematics(s.robot, q), s.environment, t);
      };
      const sim::CapturedFrame f = sim::CaptureFrame(
          renderer, scene, pose, cam, 0.0,
          sim::FrameSeed(s.seed ^ o.seed_salt, static_cast<int>(ci), static_cast<std::int64_t>(k)));
      tracker::DepthFrame frame = ToDepthFrame(cam, f);
      frame.T_world_camera = nominal;  // the calibration does not know the truth
      if (!o.intrinsics.empty()) frame.intrinsics = o.intrinsics[ci];
      views.emplace_back(frame, q);
      step();
    }
    const calibration::PlaneCalibrationResult plane =
        calibration::CalibrateFromTablePlane(views.front().first, nominal);
    r.plane_converged = plane.converged;
    r.plane_dofs = plane.determined.ToString();
    r.plane_error = calibration::ComparePoses(plane.T_world_camera, cam.T_world_camera);
    r.T_world_camera_plane = plane.T_world_camera;
    // The robot method starts from the plane result when there is one: it has roll, pitch and
    // height right, which keeps the solver out of the mirrored local minimum.
    const calibration::RobotTargetResult robot = calibration::CalibrateFromRobot(
        s.tracker_robot, link_clouds, views, plane.converged ? plane.T_world_camera : nominal);
    r.robot_converged = robot.converged;
    r.robot_error = calibration::ComparePoses(robot.T_world_camera, cam.T_world_camera);
    r.T_world_camera_robot = robot.T_world_camera;
    if (!plane.converged) r.reason += "plane: " + plane.reason + " ";
    if (!robot.converged) r.reason += "robot: " + robot.reason;
    out.push_back(r);
    step();
  }
  return out;
}

}  // namespace armsight::harness
