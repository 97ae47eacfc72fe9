// Extrinsic calibration: the paper's table-plane method (Eq. (7)) and the robot as target, on
// frames rendered from the paper's rig (two R200s), ideal and with the R200 noise model.
#include "calibration/calibration_pose.hpp"
#include "calibration/plane_calibration.hpp"
#include "calibration/robot_target_calibration.hpp"

#include "tracker/rendered_frames.hpp"
#include "sim/cameras/camera_rig.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <map>
#include <memory>

namespace armsight::calibration {
namespace {

using tracker::DepthFrame;
using tracker::FrameSet;

constexpr double kDeg = M_PI / 180.0;

/// One rendered world per sensor ("ideal", "" = the rig's R200), shared by the tests.
tracker::test::RenderedWorld& World(const std::string& sensor) {
  static std::map<std::string, std::unique_ptr<tracker::test::RenderedWorld>> worlds;
  auto& w = worlds[sensor];
  if (!w) w = std::make_unique<tracker::test::RenderedWorld>("paper_2xr200.yaml", sensor);
  return *w;
}

const std::vector<SurfaceCloud>& LinkClouds() {
  static const std::vector<SurfaceCloud> clouds =
      SampleRobotLinkClouds(World("ideal").robot(), RobotTargetConfig{}.model_resolution_m);
  return clouds;
}

Eigen::VectorXd Q(double a, double b, double c, double d, double e, double f) {
  return (Eigen::VectorXd(6) << a, b, c, d, e, f).finished();
}
const std::vector<Eigen::VectorXd>& Poses() {
  static const std::vector<Eigen::VectorXd> q = {Q(0.2, 0.3, -0.2, 0.0, 0.6, 0.0),
                                                 Q(-0.5, -0.2, 0.3, 0.8, -0.5, 0.4),
                                                 Q(0.9, 0.5, -0.6, -1.0, 0.9, -0.3)};
  return q;
}

/// The truth moved by dxyz (world, m) and turned by `angle` (rad) about `axis` (world) through
/// the camera centre.
Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& T, const Eigen::Vector3d& dxyz,
                            const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d P = T;
  P.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix() * T.linear();
  P.translation() += dxyz;
  return P;
}

TEST(CalibrationPose, RollPitchYawMatchesTheRigConvention) {
  const Eigen::Vector3d xyz(1.3, 0.2, 1.28), rpy(0.05, 30 * kDeg, 170 * kDeg);
  const Eigen::Isometry3d T = CameraPoseFromXyzRpy(xyz, rpy);
  EXPECT_TRUE(CameraRollPitchYaw(T).isApprox(rpy, 1e-12));
  const PoseError e = ComparePoses(Perturbed(T, {0.003, -0.004, 0}, {0, 0, 1}, 0.5 * kDeg), T);
  EXPECT_NEAR(e.translation_mm(), 5.0, 1e-9);
  EXPECT_NEAR(e.rotation_deg(), 0.5, 1e-9);
  EXPECT_NEAR(e.rpy_rad.z(), 0.5 * kDeg, 1e-9);
  EXPECT_EQ(e.ToString(), "5 mm, 0.5 deg");
  EXPECT_EQ((DofMask{false, false, true, true, true, false}).ToString(), "z roll pitch");
  EXPECT_EQ(DofMask::None().ToString(), "none");
}

void CheckPlane(const std::string& sensor, double tol_m, double tol_rad) {
  tracker::test::RenderedWorld& world = World(sensor);
  const FrameSet frames = world.Render(Poses()[0], 0, 11);
  for (size_t c = 0; c < frames.frames.size(); ++c) {
    const Eigen::Isometry3d truth = world.cameras()[c].T_world_camera;
    const Eigen::Vector3d rpy = CameraRollPitchYaw(truth);
    const Eigen::Isometry3d nominal =
        CameraPoseFromXyzRpy(truth.translation() + Eigen::Vector3d(0.03, -0.02, 0.04),
                             rpy + Eigen::Vector3d(2, -3, 2.5) * kDeg);
    const PlaneCalibrationResult r = CalibrateFromTablePlane(frames.frames[c], nominal, {});
    ASSERT_TRUE(r.converged) << r.reason;
    EXPECT_EQ(r.determined.ToString(), "z roll pitch");
    const PoseError vs_truth = ComparePoses(r.T_world_camera, truth);
    const PoseError vs_nominal = ComparePoses(r.T_world_camera, nominal);
    std::printf(
        "[plane %s %s] dz %.3f mm, droll %.4f deg, dpitch %.4f deg, inliers %d/%d, rms %.2f mm, "
        "Eq.(7) angle %.3f deg\n",
        sensor.empty() ? "r200" : sensor.c_str(), frames.frames[c].camera.c_str(),
        vs_truth.translation_xyz_m.z() * 1e3, vs_truth.rpy_rad.x() / kDeg,
        vs_truth.rpy_rad.y() / kDeg, r.inliers, r.points, r.rms_residual_m * 1e3,
        r.dihedral_angle_rad / kDeg);
    EXPECT_NEAR(vs_truth.translation_xyz_m.z(), 0, tol_m);
    EXPECT_NEAR(vs_truth.rpy_rad.x(), 0, tol_rad);
    EXPECT_NEAR(vs_truth.rpy_rad.y(), 0, tol_rad);
    // x, y and yaw are the nominal's, untouched.
    EXPECT_NEAR(vs_nominal.translation_xyz_m.x(), 0, 1e-12);
    EXPECT_NEAR(vs_nominal.translation_xyz_m.y(), 0, 1e-12);
    EXPECT_NEAR(vs_nominal.rpy_rad.z(), 0, 1e-12);
  }
}

// Measured: ideal < 0.001 mm / 0.0001 deg. R200 (seed 11): front dz -0.43 mm, roll 0.002 deg,
// pitch -0.014 deg; left +0.29 mm, -0.004, +0.015 deg (8 other frames: |dz| <= 0.61 mm, roll and
// pitch <= 0.042 deg; PCL's RANSAC fit alone: up to 7.6 mm / 0.40 deg).
TEST(PlaneCalibration, IdealFramesGiveRollPitchAndHeight) {
  CheckPlane("ideal", 1e-5, 0.001 * kDeg);
}
TEST(PlaneCalibration, R200FramesGiveRollPitchAndHeight) { CheckPlane("", 1e-3, 0.1 * kDeg); }

/// Calibrates both cameras from n_poses poses x frames_per_pose frames (still robot, fresh noise
/// per frame), starting 4.7 cm and 4 deg off; checks and prints the error.
void CheckRobot(const std::string& sensor, int n_poses, int frames_per_pose, double tol_m,
                double tol_rad) {
  tracker::test::RenderedWorld& world = World(sensor);
  std::vector<std::pair<FrameSet, int>> sets;
  for (int k = 0; k < n_poses; ++k) {
    for (int f = 0; f < frames_per_pose; ++f)
      sets.emplace_back(world.Render(Poses()[k], 0, 21 + 10 * k + f), k);
  }
  for (size_t c = 0; c < world.cameras().size(); ++c) {
    std::vector<RobotTargetView> views;
    for (const auto& [set, k] : sets) views.emplace_back(set.frames[c], Poses()[k]);
    const Eigen::Isometry3d truth = world.cameras()[c].T_world_camera;
    const Eigen::Isometry3d start = Perturbed(truth, {0.03, -0.03, 0.02}, {1, -2, 0.5}, 4 * kDeg);
    const RobotTargetResult r = CalibrateFromRobot(world.robot(), LinkClouds(), views, start, {});
    const PoseError e = ComparePoses(r.T_world_camera, truth);
    std::printf(
        "[robot %s %s %d poses x %d frames] start %s -> %s (predicted std %.2f mm, %.3f deg), %d "
        "it, "
        "%d inliers, rms %.2f mm\n",
        sensor.empty() ? "r200" : sensor.c_str(), world.cameras()[c].name.c_str(), n_poses,
        frames_per_pose, ComparePoses(start, truth).ToString().c_str(), e.ToString().c_str(),
        r.position_std_m * 1e3, r.rotation_std_rad / kDeg, r.iterations, r.inliers,
        r.rms_residual_m * 1e3);
    EXPECT_TRUE(r.converged) << r.reason;
    EXPECT_EQ(r.determined, DofMask::All());
    EXPECT_LT(e.translation_m, tol_m);
    EXPECT_LT(e.rotation_rad, tol_rad);
  }
}

// Measured (seeds fixed here; 5 other seeds per case in brackets, 1 pose x 1 frame):
//   ideal, 1 pose: front 0.090 mm / 0.0059 deg, left 0.064 mm / 0.0038 deg.
//   R200, 1 pose x 1 frame: front 2.39 mm / 0.142 deg, left 3.30 mm / 0.121 deg [0.35-2.5 mm];
//   1 pose x 4 frames: 1.44 / 2.09 mm; 2 poses: 0.80 / 1.38 mm; 3 poses: 0.82 / 1.23 mm, all
//   < 0.1 deg. One pose is limited by how well the robot's shape fixes its turn about the
//   vertical (the camera orbiting the robot); more poses fix it, more frames of one pose less so.
TEST(RobotTargetCalibration, IdealFramesOnePose) { CheckRobot("ideal", 1, 1, 1e-4, 0.01 * kDeg); }
TEST(RobotTargetCalibration, R200OnePose) { CheckRobot("", 1, 1, 3.5e-3, 0.2 * kDeg); }
TEST(RobotTargetCalibration, R200OnePoseFourFrames) { CheckRobot("", 1, 4, 2.5e-3, 0.2 * kDeg); }
TEST(RobotTargetCalibration, R200TwoPoses) { CheckRobot("", 2, 1, 2e-3, 0.2 * kDeg); }
TEST(RobotTargetCalibration, R200ThreePoses) { CheckRobot("", 3, 1, 2e-3, 0.2 * kDeg); }

TEST(RobotTargetCalibration, AWrongLocalMinimumIsNotConvergedAndThePlaneFixesTheStart) {
  // Starting 4.7 cm and 4 deg off the other way, the front camera's ICP settles 17 deg off:
  // flagged by the inlier fraction. The table plane first (z, roll, pitch), then the robot: right.
  tracker::test::RenderedWorld& world = World("");
  const FrameSet a = world.Render(Poses()[0], 0, 21), b = world.Render(Poses()[1], 0, 31);
  const Eigen::Isometry3d truth = world.cameras()[0].T_world_camera;
  const Eigen::Isometry3d start = Perturbed(truth, {-0.03, 0.03, -0.02}, {1, -2, 0.5}, -4 * kDeg);
  const std::vector<RobotTargetView> views = {{a.frames[0], Poses()[0]}, {b.frames[0], Poses()[1]}};
  const RobotTargetResult wrong =
      CalibrateFromRobot(world.robot(), LinkClouds(), {views[0]}, start, {});
  EXPECT_FALSE(wrong.converged);
  EXPECT_LT(wrong.inlier_fraction, 0.8);
  EXPECT_NE(wrong.reason.find("a wrong local minimum"), std::string::npos) << wrong.reason;
  EXPECT_EQ(wrong.determined, DofMask::None());

  const PlaneCalibrationResult plane = CalibrateFromTablePlane(a.frames[0], start, {});
  ASSERT_TRUE(plane.converged) << plane.reason;
  const RobotTargetResult r =
      CalibrateFromRobot(world.robot(), LinkClouds(), views, plane.T_world_camera, {});
  const PoseError e = ComparePoses(r.T_world_camera, truth);
  std::printf(
      "[plane then robot r200_front 2 poses] start %s -> plane %s -> robot %s, inlier fraction "
      "%.3f\n",
      ComparePoses(start, truth).ToString().c_str(),
      ComparePoses(plane.T_world_camera, truth).ToString().c_str(), e.ToString().c_str(),
      r.inlier_fraction);
  EXPECT_TRUE(r.converged) << r.reason;
  EXPECT_LT(e.translation_m, 2e-3);
  EXPECT_LT(e.rotation_rad, 0.2 * kDeg);
}

TEST(PlaneCalibration, NoTableOrBadFramesAreNotConvergedNotThrown) {
  tracker::test::RenderedWorld world("paper_2xr200.yaml", "ideal");
  world.environment().table.enabled = false;
  world.RebuildScene();
  const FrameSet frames = world.Render(Poses()[0]);
  const Eigen::Isometry3d nominal = world.cameras()[0].T_world_camera;
  // Only the robot in view: its faces are not the table (normal or height checks).
  const PlaneCalibrationResult r = CalibrateFromTablePlane(frames.frames[0], nominal, {});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.determined, DofMask::None());
  EXPECT_TRUE(r.T_world_camera.isApprox(nominal));
  EXPECT_EQ(r.reason.rfind("no table plane found: ", 0), 0u) << r.reason;
  std::printf("[plane, no table] %s\n", r.reason.c_str());

  DepthFrame bad = frames.frames[0];
  bad.depth.resize(10);
  EXPECT_EQ(CalibrateFromTablePlane(bad, nominal, {}).reason,
            "frame 'r200_front': 10 depth values for a 480 x 360 image");
  bad.depth.assign(480 * 360, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(CalibrateFromTablePlane(bad, nominal, {}).reason,
            "only 0 valid depth points (min_inliers = 1000)");
}

TEST(RobotTargetCalibration, RobotOutOfViewIsNotConvergedNotThrown) {
  tracker::test::RenderedWorld world("paper_2xr200.yaml", "ideal");
  // The front camera turned away from the robot: it sees the far end of the table at most.
  world.cameras()[0].T_world_camera = LookAt({1.3, 0, 1.28}, {2.5, 0.0, 0.0});
  const FrameSet frames = world.Render(Poses()[0]);
  const RobotTargetResult r =
      CalibrateFromRobot(world.robot(), LinkClouds(), {{frames.frames[0], Poses()[0]}},
                         world.cameras()[0].T_world_camera, {});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.determined, DofMask::None());
  EXPECT_EQ(r.reason.rfind("only 0 of ", 0), 0u) << r.reason;
  // An empty frame likewise.
  DepthFrame empty;
  const RobotTargetResult e = CalibrateFromRobot(world.robot(), LinkClouds(), {{empty, Poses()[0]}},
                                                 world.cameras()[0].T_world_camera, {});
  EXPECT_FALSE(e.converged);
  EXPECT_EQ(
      e.reason,
      "only 0 of 0 points matched the robot model within 0.150000 m (min_correspondences = 300)");
}

template <typename Config>
std::string Message(const Config& c) {
  try {
    c.ValidateOrThrow();
  } catch (const std::invalid_argument& e) { return e.what(); }
  return "";
}

TEST(CalibrationConfig, ValidationNamesTheField) {
  EXPECT_EQ(Message(PlaneCalibrationConfig{}), "");
  EXPECT_EQ(Message(RobotTargetConfig{}), "");
  PlaneCalibrationConfig p;
  p.pixel_stride = 0;
  EXPECT_EQ(Message(p), "plane_calibration.pixel_stride: expected >= 1, got 0");
  p = {};
  p.ransac_distance_m = -0.01;
  EXPECT_EQ(Message(p), "plane_calibration.ransac_distance_m: expected > 0, got -0.01");
  p = {};
  p.max_depth_m = 0.05;
  EXPECT_EQ(Message(p), "plane_calibration.max_depth_m: expected > min_depth_m (0.1), got 0.05");
  p = {};
  p.max_normal_deviation_rad = 2;
  EXPECT_EQ(Message(p), "plane_calibration.max_normal_deviation_rad: expected in (0, pi/2], got 2");
  p = {};
  p.max_planes = 0;
  EXPECT_EQ(Message(p), "plane_calibration.max_planes: expected >= 1, got 0");
  EXPECT_THROW(CalibrateFromTablePlane(DepthFrame{}, Eigen::Isometry3d::Identity(), p),
               std::invalid_argument);

  RobotTargetConfig r;
  r.max_correspondence_start_m = 0.01;
  EXPECT_EQ(
      Message(r),
      "robot_target.max_correspondence_start_m: expected >= max_correspondence_end_m, got 0.01");
  r = {};
  r.gate_shrink = 1.5;
  EXPECT_EQ(Message(r), "robot_target.gate_shrink: expected in (0, 1], got 1.5");
  r = {};
  r.model_sigma_m = 0;
  EXPECT_EQ(Message(r), "robot_target.model_sigma_m: expected > 0, got 0");
  r = {};
  r.min_inlier_fraction = 1.2;
  EXPECT_EQ(Message(r), "robot_target.min_inlier_fraction: expected in [0, 1], got 1.2");
  const RobotModel& robot = World("ideal").robot();
  try {
    CalibrateFromRobot(robot, LinkClouds(), {}, Eigen::Isometry3d::Identity(), {});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "robot_target.views: expected at least one view, got 0");
  }
  EXPECT_THROW(CalibrateFromRobot(robot, LinkClouds(), {{DepthFrame{}, Eigen::VectorXd(2)}},
                                  Eigen::Isometry3d::Identity(), {}),
               std::invalid_argument);  // q of the wrong size
}

}  // namespace
}  // namespace armsight::calibration
