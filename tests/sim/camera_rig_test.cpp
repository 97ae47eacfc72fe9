#include "sim/cameras/camera_rig.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight::sim {
namespace {

const std::string kRigs = armsight::test::SourceDir() + "/scenarios/rigs/";

double Deg(double rad) { return rad * 180.0 / M_PI; }
// Horizontal direction of a camera's optical axis, and its pitch below the horizon.
Eigen::Vector2d Heading(const CameraConfig& c) {
  return c.T_world_camera.linear().col(2).head<2>().normalized();
}
double PitchDownDeg(const CameraConfig& c) {
  return Deg(std::asin(-c.T_world_camera.linear().col(2).z()));
}

TEST(CameraRig, PaperRigTwoR200At90DegreesPitched30Down) {
  const auto rig = LoadRig(kRigs + "paper_2xr200.yaml");
  ASSERT_EQ(rig.size(), 2u);
  for (const auto& c : rig) {
    EXPECT_EQ(c.preset, "realsense_r200");
    EXPECT_EQ(c.sensor.type, SensorType::kStructuredLight);
    EXPECT_EQ(c.intrinsics.width, 480);
    EXPECT_DOUBLE_EQ(c.rate_hz, 60);
    EXPECT_NEAR(PitchDownDeg(c), 30.0, 1e-9);
    // Looking at the robot: the optical axis passes within 5 cm of the base's vertical axis,
    // about 1.5 m away (at the height where it crosses).
    const Eigen::Vector3d o = c.T_world_camera.translation(), z = c.T_world_camera.linear().col(2);
    const double s = -o.head<2>().dot(z.head<2>()) / z.head<2>().squaredNorm();
    EXPECT_LT((o + s * z).head<2>().norm(), 0.05);
    EXPECT_NEAR((s * z).norm(), 1.5, 0.05);
    // Image "down" points down in the world (the camera is upright).
    EXPECT_LT(c.T_world_camera.linear().col(1).z(), 0);
  }
  EXPECT_NEAR(Deg(std::acos(Heading(rig[0]).dot(Heading(rig[1])))), 90.0, 1e-9);
}

TEST(CameraRig, ThreeCamerasSixtyDegreesApartAndTof) {
  const auto rig = LoadRig(kRigs + "three_cameras_60deg.yaml");
  ASSERT_EQ(rig.size(), 3u);
  EXPECT_NEAR(Deg(std::acos(Heading(rig[0]).dot(Heading(rig[1])))), 60.0, 0.01);
  EXPECT_NEAR(Deg(std::acos(Heading(rig[1]).dot(Heading(rig[2])))), 60.0, 0.01);
  const auto tof = LoadRig(kRigs + "tof_2x.yaml");
  ASSERT_EQ(tof.size(), 2u);
  for (const auto& c : tof) {
    EXPECT_EQ(c.sensor.type, SensorType::kTof);
    EXPECT_EQ(c.intrinsics.width, 512);
  }
}

TEST(CameraRig, LookAtAndXyzRpyAgree) {
  // A camera at (1, 0, 1) looking at the origin's height 1 m lower along -x, pitched 45 deg.
  const Eigen::Isometry3d a = LookAt({1, 0, 1}, {0, 0, 0});
  const Eigen::Isometry3d b = CameraPoseFromXyzRpy({1, 0, 1}, {0, M_PI / 4, M_PI});
  EXPECT_LT((a.matrix() - b.matrix()).norm(), 1e-12);
}

TEST(CameraRig, OverridesIntrinsicsRateAndSensorParameters) {
  armsight::test::TempDir dir;
  armsight::test::WriteText(dir / "rig.yaml", R"(cameras:
  - name: a
    preset: kinect_v2
    position: [1, 0, 1]
    look_at: [0, 0, 0]
    rate_hz: 15
    intrinsics: {width: 256, fx: 180, distortion: [0.01, 0, 0, 0, 0]}
    sensor: {tof: {systematic_offset_m: 0.004, multipath_gain: 0}}
  - name: b
    preset: realsense_r200
    xyz: [0, 1, 1]
    rpy_deg: [0, 30, -90]
    sensor: {preset: kinect_v1, structured_light: {exposure_samples: 1, oblique_start_deg: 50}}
)");
  const auto rig = LoadRig(dir / "rig.yaml");
  EXPECT_EQ(rig[0].intrinsics.width, 256);
  EXPECT_EQ(rig[0].intrinsics.height, 424);  // from the preset
  EXPECT_DOUBLE_EQ(rig[0].intrinsics.fx, 180);
  EXPECT_DOUBLE_EQ(rig[0].intrinsics.distortion.k1, 0.01);
  EXPECT_DOUBLE_EQ(rig[0].rate_hz, 15);
  EXPECT_DOUBLE_EQ(rig[0].sensor.tof.systematic_offset_m, 0.004);
  EXPECT_DOUBLE_EQ(rig[0].sensor.tof.multipath_gain, 0);
  EXPECT_EQ(rig[1].sensor.preset, "kinect_v1");
  EXPECT_EQ(rig[1].sensor.structured_light.exposure_samples, 1);
  EXPECT_NEAR(rig[1].sensor.structured_light.oblique_start_rad, 50 * M_PI / 180, 1e-12);
}

std::string ErrorOf(const std::string& yaml) {
  armsight::test::TempDir dir;
  armsight::test::WriteText(dir / "rig.yaml", yaml);
  try {
    LoadRig(dir / "rig.yaml");
  } catch (const std::exception& e) {
    std::string m = e.what();
    return m.substr(m.find("rig.yaml") + 8);  // after the file name
  }
  return "(no exception)";
}

TEST(CameraRig, ErrorsNameLineKeyAndSuggest) {
  EXPECT_EQ(ErrorOf("cameras:\n  - name: a\n    preset: realsense_r200\n    position: [1, 0, 1]\n  "
                    "  lookat: [0, 0, 0]\n"),
            ":5: cameras[0].lookat: unknown key (did you mean 'look_at'?); valid keys: name, "
            "preset, position, look_at, "
            "up, xyz, rpy_deg, rate_hz, time_offset_s, intrinsics, sensor, T_world_camera");
  EXPECT_EQ(
      ErrorOf("cameras:\n  - {name: a, preset: r300, xyz: [0, 0, 1], rpy_deg: [0, 0, 0]}\n"),
      ":2: cameras[0].preset: camera preset: expected one of realsense_r200, realsense_d435, "
      "kinect_v1, kinect_v2, "
      "azure_kinect_nfov, ideal_vga, got 'r300'");
  EXPECT_EQ(ErrorOf("cameras:\n  - {name: a, preset: kinect_v2, xyz: [0, 0, 1]}\n"),
            ":2: cameras[0]: missing key 'rpy_deg'");
  EXPECT_EQ(ErrorOf("cameras:\n  - {name: a, preset: kinect_v2, xyz: [0, 0, 1], rpy_deg: [0, 0, "
                    "0], position: [1, 1, 1]}\n"),
            ":2: cameras[0]: give the pose as one of position + look_at, xyz + rpy_deg, or "
            "T_world_camera {xyz, quaternion_wxyz}");
  EXPECT_EQ(ErrorOf("cameras:\n  - {name: a, preset: kinect_v2, T_world_camera: {xyz: [0, 0, 1], "
                    "quaternion_wxyz: [0, 0, 0, 0]}}\n"),
            ":2: cameras[0].T_world_camera.quaternion_wxyz: expected a non-zero quaternion");
  EXPECT_EQ(ErrorOf("cameras:\n  - {name: a, preset: kinect_v2, sensor: kinect_v3, xyz: [0, 0, 1], "
                    "rpy_deg: [0, 0, 0]}\n")
                .substr(0, 30),
            ":2: cameras[0].sensor: sensor ");
  EXPECT_EQ(ErrorOf("cameras:\n  - {name: a, preset: kinect_v2, xyz: [0, 0, 1], rpy_deg: [0, 0, "
                    "0], sensor: {tof: {multipath_gian: 1}}}\n"),
            ":2: cameras[0].sensor.tof.multipath_gian: unknown key (did you mean "
            "'multipath_gain'?); valid keys: modulation_frequency_hz, unwrap_frequency_hz, "
            "supersample, exposure_samples, phase_capture_s, min_amplitude, max_amplitude, noise, "
            "noise_scale, axial_c0_m, axial_c1, axial_c2_per_m, axial_angle_c3, "
            "noise_reference_albedo, amplitude_noise_exponent, max_sigma_m, flying_pixel_filter, "
            "flying_close_m, flying_far_m, flying_max_m, multipath_gain, multipath_window_px, "
            "multipath_stride_px, systematic_offset_m, systematic_scale, min_range_m, max_range_m");
  EXPECT_EQ(
      ErrorOf("cameras:\n  - {name: a, preset: kinect_v2, xyz: [0, 0, 1], rpy_deg: [0, 0, 0], "
              "sensor: {structured_light: {noise: true}}}\n"),
      ":2: cameras[0].sensor.structured_light: the sensor 'kinect_v2' is not structured light");
  EXPECT_EQ(ErrorOf("cameras: []\n"), ":1: cameras: expected a non-empty list of cameras");
  EXPECT_EQ(ErrorOf("cameras:\n  - {name: a, preset: kinect_v2, xyz: [0, 0, 1], rpy_deg: [0, 0, "
                    "0]}\n  - {name: a, preset: kinect_v2, xyz: [0, 0, 1], rpy_deg: [0, 0, 0]}\n"),
            ":3: cameras[1].name: duplicate camera name 'a'");
  // A camera name becomes a folder and file names (render, overlays): one safe path component.
  EXPECT_EQ(
      ErrorOf(
          "cameras:\n  - {name: ../x, preset: kinect_v2, xyz: [0, 0, 1], rpy_deg: [0, 0, 0]}\n"),
      ":2: cameras[0].name: expected a name of letters, digits, '_', '-', '.' (at most 100, not "
      "'.' or '..'), got '../x'");
}

}  // namespace
}  // namespace armsight::sim
