// The physical sensor path (sim/sensors/physical_params.hpp): rendered infrared images matched as
// the devices do, ToF from correlation samples. Held to the real devices' published figures
// (docs/physical_sensors.md has the citations and the measured numbers), to its own radiometry
// and noise formulas, and to its bad-input messages.

#include "sim/sensors/physical.hpp"
#include "sim/sensors/sensor_figures.hpp"
#include "sim/sensors/sensor_model_yaml.hpp"
#include "synthetic_views.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

namespace armsight::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

SensorModel Physical(const std::string& preset) {
  SensorModel m = SensorPreset(preset);
  m.physical.enabled = true;
  return m;
}

double FocalBaseline(const SensorModel& m, const CameraIntrinsics& K) {
  return K.fx * m.structured_light.baseline_m;
}

// Intel's depth-RMS relation for active stereo, RMS = z^2 s / (f B), with the subpixel s Intel
// quotes: 0.08 px typical, "as low as 0.032" (librealsense #3904); Keselman et al. 2017 measure
// the R200's matcher in the same terms. The census matcher here must land in that band at every
// distance, with the z^2 growth (s about constant). The plane is turned 15 deg so that its
// pixels take every subpixel phase (a fronto-parallel plane has one disparity, so its RMS
// depends on where that falls between two pixels: the matcher's pixel locking).
TEST(PhysicalSensor, ActiveStereoPlaneRmsFollowsIntelsDepthRmsRelation) {
  const SensorModel m = Physical("realsense_r200");
  const CameraIntrinsics K = PresetIntrinsics("realsense_r200");
  double s_min = 1e9, s_max = 0;
  for (double z : {0.8, 1.2, 1.8, 2.5}) {
    const PlaneFigures f = MeasurePlane(m, K, {z, 15 * kDeg});
    const double s = f.rms_m * FocalBaseline(m, K) / (z * z);
    EXPECT_GT(f.fill, 0.95) << z;
    EXPECT_GT(s, 0.032) << z;
    EXPECT_LT(s, 0.16) << z;
    s_min = std::min(s_min, s);
    s_max = std::max(s_max, s);
  }
  EXPECT_LT(s_max / s_min, 1.6);  // RMS ~ z^2
}

// A box matcher locks its error over its window: neighbouring pixels share most of their
// window, so their errors are strongly correlated; the parametric path draws them independently.
TEST(PhysicalSensor, TheMatchersErrorIsCorrelatedOverItsWindow) {
  const CameraIntrinsics K = PresetIntrinsics("realsense_r200");
  const PlaneFigures physical = MeasurePlane(Physical("realsense_r200"), K, {1.5});
  EXPECT_GT(physical.correlation_1px, 0.6);
  EXPECT_GT(physical.correlation_3px, 0.25);
  const PlaneFigures parametric = MeasurePlane(SensorPreset("realsense_r200"), K, {1.5});
  EXPECT_LT(std::abs(parametric.correlation_1px), 0.05);
  EXPECT_LT(std::abs(parametric.correlation_3px), 0.05);
}

// Khoshelham and Elberink 2012: the Kinect v1's random error grows quadratically, from a few
// millimetres near to about 4 cm at 5 m, i.e. about 0.04 m (z / 5 m)^2.
TEST(PhysicalSensor, KinectV1RandomErrorGrowsAsKhoshelhamAndElberink) {
  const SensorModel m = Physical("kinect_v1");
  const CameraIntrinsics K = PresetIntrinsics("kinect_v1");
  EXPECT_LT(MeasurePlane(m, K, {0.8}).rms_m, 0.005);  // "a few millimetres"
  double last = 0;
  for (double z : {2.0, 2.75, 3.5}) {
    const PlaneFigures f = MeasurePlane(m, K, {z});
    const double published = 0.04 * (z / 5) * (z / 5);
    EXPECT_GT(f.fill, 0.95) << z;
    EXPECT_GT(f.rms_m, published / 2) << z;
    EXPECT_LT(f.rms_m, published * 2) << z;
    EXPECT_GT(f.rms_m, last) << z;
    last = f.rms_m;
  }
}

// Fankhauser et al. 2015, Kinect v2: sigma_z[mm] = 1.5 - 0.5 z + 0.3 z^2 (facing the camera).
// The physical path's noise is shot noise on the correlation samples, growing about as z (the
// returned light falls as 1/z^2); the published fit grows faster beyond 2 m: within 1.6x over
// 1-3.5 m.
TEST(PhysicalSensor, KinectV2NoiseFollowsFankhauserWithinItsShape) {
  const SensorModel m = Physical("kinect_v2");
  const CameraIntrinsics K = PresetIntrinsics("kinect_v2");
  for (double z : {1.0, 2.0, 3.0, 3.5}) {
    const PlaneFigures f = MeasurePlane(m, K, {z});
    const double published = (1.5 - 0.5 * z + 0.3 * z * z) * 1e-3;
    EXPECT_GT(f.fill, 0.98) << z;
    EXPECT_GT(f.rms_m, published / 1.6) << z;
    EXPECT_LT(f.rms_m, published * 1.6) << z;
    EXPECT_LT(std::abs(f.bias_m), 1e-3) << z;
  }
}

// Maimone and Fuchs 2012: with six Kinect v1 overlapping, 16.6 % of the pixels went missing;
// their patterns land in each other's images. Here five more Kinects light the plane from a ring
// around the camera; alone it loses nothing.
TEST(PhysicalSensor, OverlappingKinectV1LosePixelsToEachOthersDots) {
  const SensorModel m = Physical("kinect_v1");
  const CameraIntrinsics K = PresetIntrinsics("kinect_v1");
  const PlaneTarget plane{2.0};
  std::vector<OtherEmitter> others;
  for (int i = 0; i < 5; ++i) {
    OtherEmitter o;
    const double a = 2 * 3.14159265358979323846 * i / 5;
    const Eigen::Vector3d at(0.6 * std::cos(a), 0.6 * std::sin(a), 0);
    // Looking at the plane's centre from `at`: the rotation turning +z onto that direction.
    const Eigen::Vector3d dir = (Eigen::Vector3d(0, 0, 2.0) - at).normalized();
    o.T_camera_other = Eigen::Translation3d(at) *
                       Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir);
    o.sensor = Physical("kinect_v1");
    o.sensor.physical.pattern_seed = 100 + i;  // every device its own pattern
    o.intrinsics = K;
    others.push_back(o);
  }
  const double alone = MeasurePlane(m, K, plane).fill;
  const double six = MeasurePlane(m, K, plane, 1, 1, 0.5, others).fill;
  // The figures, for docs/physical_sensors.md (--gtest_output=xml shows them).
  RecordProperty("fill_alone", std::to_string(alone));
  RecordProperty("fill_six", std::to_string(six));
  EXPECT_GT(alone, 0.99);
  EXPECT_LT(six, alone - 0.05);  // Maimone and Fuchs: 16.6 % missing; docs/physical_sensors.md
  EXPECT_GT(six, 0.2);
}

// The R200s of the paper add their dots constructively (docs/sensors.md): a second R200 lighting
// the plane does not cost the first its depth.
TEST(PhysicalSensor, ASecondR200sDotsDoNotBreakTheStereoMatch) {
  const SensorModel m = Physical("realsense_r200");
  const CameraIntrinsics K = PresetIntrinsics("realsense_r200");
  OtherEmitter o;
  o.T_camera_other =
      Eigen::Translation3d(0.8, 0, 0.4) * Eigen::AngleAxisd(-30 * kDeg, Eigen::Vector3d::UnitY());
  o.sensor = Physical("realsense_r200");
  o.sensor.physical.pattern_seed = 7;
  o.intrinsics = K;
  const PlaneFigures alone = MeasurePlane(m, K, {1.5});
  const PlaneFigures two = MeasurePlane(m, K, {1.5}, 1, 1, 0.5, {o});
  EXPECT_GT(two.fill, alone.fill - 0.02);
  EXPECT_LT(two.rms_m, alone.rms_m * 1.3);
}

// Holes where the pattern is too dim: a dark surface far away returns little light; tilting the
// plane away spreads the dots and dims them by cos(theta).
TEST(PhysicalSensor, DimPatternsLeaveHoles) {
  const SensorModel m = Physical("realsense_r200");
  const CameraIntrinsics K = PresetIntrinsics("realsense_r200");
  EXPECT_GT(MeasurePlane(m, K, {2.5, 0, 0.6f}).fill, 0.9);
  EXPECT_LT(MeasurePlane(m, K, {2.5, 0, 0.02f}).fill, 0.5);
  EXPECT_LT(MeasurePlane(m, K, {1.5, 80 * kDeg}).fill, MeasurePlane(m, K, {1.5, 0}).fill);
}

// ToF unwrapping fails as a real one does: with little light (a dark surface at range) the
// three frequencies' phases disagree and the pixel is dropped, or a wrong wrap count is chosen;
// with enough light every pixel is right.
TEST(PhysicalSensor, TofUnwrappingFailsAtLowAmplitude) {
  SensorModel m = Physical("kinect_v2");
  m.tof.min_amplitude = 0;  // no amplitude gate: the unwrapping alone decides
  m.tof.flying_pixel_filter = false;
  const CameraIntrinsics K = synth::Crop(PresetIntrinsics("kinect_v2"), 160, 120);
  const PlaneFigures bright = MeasurePlane(m, K, {2.0, 0, 0.6f}, 1, 1, 1.0);
  EXPECT_GT(bright.fill, 0.999);
  const PlaneFigures dark = MeasurePlane(m, K, {4.4, 0, 0.01f}, 1, 1, 1.0);
  EXPECT_LT(dark.fill, 0.9);
}

// Another ToF camera's light reaches this one's pixels with another modulation: it adds shot
// noise to every sample but no phase, so the depth gets noisier and stays unbiased.
TEST(PhysicalSensor, AnotherTofCamerasLightAddsNoiseNotBias) {
  const SensorModel m = Physical("kinect_v2");
  const CameraIntrinsics K = synth::Crop(PresetIntrinsics("kinect_v2"), 120, 100);
  OtherEmitter o;
  o.T_camera_other =
      Eigen::Translation3d(0.3, 0, 0) * Eigen::AngleAxisd(0, Eigen::Vector3d::UnitY());
  o.sensor = Physical("kinect_v2");
  o.sensor.physical.emitter_e_per_ms *= 20;  // a much brighter neighbour, to see it clearly
  o.intrinsics = K;
  const PlaneFigures alone = MeasurePlane(m, K, {2.0}, 2, 1, 1.0);
  const PlaneFigures lit = MeasurePlane(m, K, {2.0}, 2, 1, 1.0, {o});
  EXPECT_GT(lit.rms_m, alone.rms_m * 1.5);
  EXPECT_LT(std::abs(lit.bias_m), 1e-3);
  EXPECT_GT(lit.fill, 0.99);
}

// Radiometry (ir_image.cpp (1)): the light a pixel collects is albedo cos(theta) / r^2 from the
// emitter; ambient light adds albedo A t.
TEST(PhysicalSensor, InfraredLightFollowsTheInverseSquareLawAndAlbedo) {
  SensorModel m = Physical("realsense_r200");
  m.physical.ambient_e_per_ms = 0;
  m.physical.dots = 200000;  // nearly uniform: the mean does not depend on where the dots fall
  const CameraIntrinsics K = synth::Crop(PresetIntrinsics("realsense_r200"), 64, 48);
  auto mean_light = [&](double z, float albedo) {
    const synth::Capture c = synth::Render(m, K, synth::FrontoPlane(z, albedo));
    const SensorInputs in = c.Inputs();
    const detail::IrLight light = detail::IrIrradiance(in.exposure, in.emitters, m.physical,
                                                       m.structured_light.exposure_s, 0.01);
    double sum = 0;
    for (float e : light.emitted) sum += e;
    return sum / static_cast<double>(light.emitted.size());
  };
  const double at1 = mean_light(1.0, 0.6f), at2 = mean_light(2.0, 0.6f);
  EXPECT_NEAR(at1 / at2, 4.0 * (2.0 * 2.0 + 0.035 * 0.035) / (4.0 + 4 * 0.035 * 0.035), 0.12);
  EXPECT_NEAR(mean_light(1.0, 0.3f) / at1, 0.5, 1e-6);
}

// Readout (ir_image.cpp): shot and read noise of variance e + read^2, speckle of contrast
// 1 / sqrt(k) on the projected light, clipped at the full well, 2^bits - 1 codes per full well.
TEST(PhysicalSensor, ReadoutNoiseHasItsFormulasMoments) {
  PhysicalParams p;
  p.bits = 16;
  p.full_well_e = 65535;  // 1 DN per electron
  p.read_noise_e = 5;
  p.speckle_shape = 0;
  const size_t n = 200000;
  detail::IrLight light;
  light.emitted.assign(n, 1000.0f);
  light.ambient.assign(n, 0.0f);
  auto moments = [&](const std::vector<std::uint16_t>& img) {
    double s = 0, s2 = 0;
    for (std::uint16_t x : img) s += x, s2 += static_cast<double>(x) * x;
    const double mean = s / static_cast<double>(img.size());
    return std::make_pair(mean, std::sqrt(s2 / static_cast<double>(img.size()) - mean * mean));
  };
  detail::Rng rng(3, detail::Stream::kIrLeft);
  auto [mean, sd] = moments(detail::IrReadout(light, p, &rng));
  EXPECT_NEAR(mean, 1000.0, 0.2);
  EXPECT_NEAR(sd, std::sqrt(1000.0 + 25 + 1.0 / 12), 0.03 * std::sqrt(1025.0));
  p.speckle_shape = 4.54;  // Landau et al. 2016
  std::tie(mean, sd) = moments(detail::IrReadout(light, p, &rng));
  EXPECT_NEAR(mean, 1000.0, 2.0);
  EXPECT_NEAR(sd, std::sqrt(1000.0 * 1000.0 / 4.54 + 1000 + 25), 0.03 * 1000 / std::sqrt(4.54));
  light.emitted.assign(n, 80000.0f);  // beyond the full well: every pixel saturates
  std::tie(mean, sd) = moments(detail::IrReadout(light, p, nullptr));
  EXPECT_EQ(mean, 65535.0);
}

TEST(PhysicalSensor, SameSeedSameBytesAnotherSeedDiffers) {
  for (const char* preset : {"realsense_r200", "kinect_v1", "kinect_v2"}) {
    const SensorModel m = Physical(preset);
    const CameraIntrinsics K = synth::Crop(PresetIntrinsics(preset), 160, 120);
    const synth::Capture c = synth::Render(m, K, synth::StepEdge(1.2, 1.8, 0.05));
    const SensorOutput a = SimulateSensor(m, K, c.Inputs(), 11),
                       b = SimulateSensor(m, K, c.Inputs(), 11),
                       d = SimulateSensor(m, K, c.Inputs(), 12);
    EXPECT_EQ(a.depth, b.depth) << preset;
    EXPECT_EQ(a.ir, b.ir) << preset;
    EXPECT_NE(a.depth, d.depth) << preset;
    EXPECT_EQ(a.ir.size(), a.depth.size()) << preset;
  }
}

// Depth edges fatten by up to half the window: the near surface's depth spills onto the far one.
TEST(PhysicalSensor, DepthEdgesFattenTowardsTheFarSurface) {
  const SensorModel m = Physical("realsense_r200");
  const CameraIntrinsics K = synth::Crop(PresetIntrinsics("realsense_r200"), 200, 100);
  const synth::World world = synth::StepEdge(1.0, 1.6, 0.0, /*near_on_right=*/true);
  const synth::Capture c = synth::Render(m, K, world);
  const DepthView truth = synth::RayCast(world, K);
  const std::vector<float> d = SimulateDepth(m, K, c.Inputs(), 5);
  // Columns left of the edge (far surface in truth) that report the near depth.
  long spilled = 0, far_pixels = 0;
  for (int v = 20; v < 80; ++v)
    for (int u = 80; u < 100; ++u) {
      const size_t i = truth.Index(u, v);
      if (truth.label[i] != 1) continue;
      ++far_pixels;
      if (d[i] > 0 && std::abs(d[i] - 1.0f) < 0.05f) ++spilled;
    }
  EXPECT_GT(far_pixels, 0);
  EXPECT_GT(spilled, 0);  // the parametric path never does this
  const std::vector<float> parametric =
      SimulateDepth(SensorPreset("realsense_r200"), K,
                    synth::Render(SensorPreset("realsense_r200"), K, world).Inputs(), 5);
  long parametric_spilled = 0;
  for (int v = 20; v < 80; ++v)
    for (int u = 80; u < 100; ++u) {
      const size_t i = truth.Index(u, v);
      if (truth.label[i] == 1 && parametric[i] > 0 && std::abs(parametric[i] - 1.0f) < 0.05f)
        ++parametric_spilled;
    }
  EXPECT_EQ(parametric_spilled, 0);
}

std::string YamlError(const std::string& yaml, const CameraIntrinsics* K = nullptr) {
  try {
    const config::YamlReader r("test.yaml");
    const SensorModel m =
        SensorModelFromYaml(YAML::Load(yaml), r, "sensor", SensorPreset("realsense_r200"));
    if (K) CheckSensorFitsImage(m, *K);
  } catch (const std::exception& e) { return e.what(); }
  return "(no exception)";
}

TEST(PhysicalSensor, SettingsThatCannotWorkAreRefusedNamingTheKey) {
  EXPECT_EQ(YamlError("{physics: true, physical: {dots: 0}}"),
            "test.yaml:1: sensor.physical.dots: expected an integer in [1, 10000000], got 0");
  EXPECT_EQ(YamlError("{physics: true, physical: {emitter_position_m: [0.5, 0, 0]}}"),
            "test.yaml:1: sensor.physical.emitter_position_m[0]: expected in [-0.25, 0.25] "
            "(inside the camera body), got 0.5");
  EXPECT_EQ(YamlError("{physics: true, structured_light: {exposure_s: 0}}"),
            "test.yaml:1: sensor.structured_light.exposure_s: expected > 0 with sensor.physics: "
            "true (the imagers integrate light over it), got 0");
  EXPECT_EQ(YamlError("{physics: true, physical: {matcher: sgbm, disparities: 70}}"),
            "test.yaml:1: sensor.physical.disparities: expected a multiple of 16 for matcher "
            "sgbm, got 70");
  EXPECT_EQ(YamlError("{physics: true, physical: {census_window_px: 9}}"),
            "test.yaml:1: sensor.physical.census_window_px: expected an integer in [3, 7], got 9");
  EXPECT_EQ(YamlError("{physics: true, physical: {matcher: bm}}"),
            "test.yaml:1: sensor.physical.matcher: expected census or sgbm, got 'bm'");
  const CameraIntrinsics narrow = synth::Crop(PresetIntrinsics("realsense_r200"), 64, 48);
  EXPECT_EQ(YamlError("{physics: true}", &narrow),
            "physical.disparities: expected a search (min_disparity_px .. + disparities - 1, "
            "plus the 7 px window) narrower than the image (64 px), got 64");
  EXPECT_EQ(YamlError("{physics: true}", &narrow).find("(no exception)"), std::string::npos);
  EXPECT_EQ(YamlError("{preset: ideal, physical: {dots: 10}}"),
            "test.yaml:1: sensor.physical: the sensor 'ideal' has no physical path (it is ideal)");
}

}  // namespace
}  // namespace armsight::sim
