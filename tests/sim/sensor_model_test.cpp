// Sensor-model front door: presets, validation messages, view requests, super-sampling, the
// ideal model, determinism, input checks, and the published formulas at known values.
#include "sim/sensors/sensor_model.hpp"
#include "sim/sensors/sensor_noise_models.hpp"
#include "sim/sensors/sensor_noise_util.hpp"
#include "synthetic_views.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

namespace armsight::sim {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) { return e.what(); }
  return "(no exception)";
}

TEST(SensorModel, PresetNamesTypesAndUnknownName) {
  EXPECT_EQ(SensorPresetNames(), (std::vector<std::string>{"ideal", "realsense_r200", "realsense_d435",
                                                           "kinect_v1", "kinect_v2",
                                                           "azure_kinect_nfov"}));
  EXPECT_EQ(SensorPreset("ideal").type, SensorType::kIdeal);
  EXPECT_EQ(SensorPreset("realsense_r200").type, SensorType::kStructuredLight);
  EXPECT_EQ(SensorPreset("kinect_v1").type, SensorType::kStructuredLight);
  EXPECT_EQ(SensorPreset("kinect_v2").type, SensorType::kTof);
  EXPECT_EQ(SensorPreset("azure_kinect_nfov").type, SensorType::kTof);
  for (const std::string& name : SensorPresetNames()) {
    EXPECT_EQ(SensorPreset(name).preset, name);
    EXPECT_NO_THROW(SensorPreset(name).ValidateOrThrow()) << name;
  }
  EXPECT_EQ(ErrorOf([] { SensorPreset("kinect_v3"); }),
            "sensor preset: expected one of ideal, realsense_r200, realsense_d435, kinect_v1, "
            "kinect_v2, "
            "azure_kinect_nfov, "
            "got 'kinect_v3'");
  EXPECT_EQ(ErrorOf([] { PresetIntrinsics(""); }),
            "sensor preset: expected one of ideal, realsense_r200, realsense_d435, kinect_v1, "
            "kinect_v2, "
            "azure_kinect_nfov, got ''");
}

TEST(SensorModel, PresetsSetTheirPublishedParameters) {
  const StructuredLightParams r200 = SensorPreset("realsense_r200").structured_light;
  EXPECT_EQ(r200.baseline_m, 0.070);
  EXPECT_EQ(r200.subpixel_step_px, 1.0 / 32);
  EXPECT_EQ(r200.max_disparity_px, 63);
  EXPECT_EQ(r200.max_range_m, 3.5);
  EXPECT_FALSE(r200.interference);
  const StructuredLightParams k1 = SensorPreset("kinect_v1").structured_light;
  EXPECT_EQ(k1.baseline_m, 0.075);
  EXPECT_EQ(k1.subpixel_step_px, 1.0 / 8);
  EXPECT_EQ(k1.noise_model, StructuredLightNoise::kNguyen);
  EXPECT_TRUE(k1.interference);
  const TofParams k2 = SensorPreset("kinect_v2").tof;
  EXPECT_EQ(k2.min_range_m, 0.5);
  EXPECT_EQ(k2.max_range_m, 4.5);
  EXPECT_EQ(k2.flying_close_m, 0.05);
  EXPECT_EQ(k2.flying_far_m, 0.03);
  EXPECT_EQ(k2.flying_max_m, 0.10);
  const TofParams az = SensorPreset("azure_kinect_nfov").tof;
  EXPECT_EQ(az.max_sigma_m, 0.017);
  EXPECT_EQ(az.phase_capture_s, 0.0128);
  EXPECT_EQ(az.max_range_m, 3.86);
  const CameraIntrinsics Kaz = PresetIntrinsics("azure_kinect_nfov");
  EXPECT_EQ(Kaz.width, 640);
  EXPECT_EQ(Kaz.height, 576);
  EXPECT_EQ(PresetIntrinsics("kinect_v2").width, 512);
  EXPECT_EQ(PresetIntrinsics("kinect_v1").fx, 580);
}

TEST(SensorModel, ValidationMessagesNameTheField) {
  SensorModel sl = SensorPreset("realsense_r200");
  sl.structured_light.baseline_m = 0;
  EXPECT_EQ(ErrorOf([&] { sl.ValidateOrThrow(); }),
            "structured_light.baseline_m: expected > 0, got 0");
  sl = SensorPreset("realsense_r200");
  sl.structured_light.edge_window_px = 4;
  EXPECT_EQ(ErrorOf([&] { sl.ValidateOrThrow(); }),
            "structured_light.edge_window_px: expected an odd number >= 3, got 4");
  sl = SensorPreset("realsense_r200");
  sl.structured_light.max_range_m = 0.2;
  sl.structured_light.min_range_m = 0.5;
  EXPECT_EQ(ErrorOf([&] { sl.ValidateOrThrow(); }),
            "structured_light.max_range_m: expected > structured_light.min_range_m (0.5), got 0.2");
  sl = SensorPreset("kinect_v1");
  sl.structured_light.interference_drop_probability = 1.5;
  EXPECT_EQ(ErrorOf([&] { sl.ValidateOrThrow(); }),
            "structured_light.interference_drop_probability: expected in [0, 1], got 1.5");
  sl = SensorPreset("kinect_v1");
  sl.structured_light.exposure_samples = 0;
  EXPECT_EQ(ErrorOf([&] { sl.ValidateOrThrow(); }),
            "structured_light.exposure_samples: expected an integer in [1, 64], got 0");

  SensorModel tof = SensorPreset("kinect_v2");
  tof.tof.modulation_frequency_hz = -1;
  EXPECT_EQ(ErrorOf([&] { tof.ValidateOrThrow(); }),
            "tof.modulation_frequency_hz: expected > 0, got -1");
  tof = SensorPreset("kinect_v2");
  tof.tof.supersample = 0;
  EXPECT_EQ(ErrorOf([&] { tof.ValidateOrThrow(); }),
            "tof.supersample: expected an integer in [1, 16], got 0");
  tof = SensorPreset("kinect_v2");
  tof.tof.unwrap_frequency_hz = 1e9;
  EXPECT_EQ(ErrorOf([&] { tof.ValidateOrThrow(); }),
            "tof.unwrap_frequency_hz: expected <= tof.modulation_frequency_hz (80000000), got "
            "1000000000");
  tof = SensorPreset("kinect_v2");
  tof.tof.multipath_gain = std::nan("");
  EXPECT_EQ(ErrorOf([&] { tof.ValidateOrThrow(); }), "tof.multipath_gain: expected >= 0, got nan");

  // Only the active block is checked; SimulateDepth validates first.
  SensorModel ideal;
  ideal.tof.supersample = 0;
  EXPECT_NO_THROW(ideal.ValidateOrThrow());
  tof = SensorPreset("kinect_v2");
  tof.tof.max_amplitude = 0;
  const CameraIntrinsics K = synth::Crop(PresetIntrinsics("kinect_v2"), 8, 6);
  const synth::Capture c = synth::Render(SensorPreset("kinect_v2"), K, synth::FrontoPlane(1.0));
  EXPECT_EQ(ErrorOf([&] { SimulateDepth(tof, K, c.Inputs(), 1); }),
            "tof.max_amplitude: expected > tof.min_amplitude (0.01), got 0");
}

TEST(SensorModel, InputsOfTheWrongShapeAreRejected) {
  const CameraIntrinsics K = synth::Crop(PresetIntrinsics("kinect_v2"), 8, 6);
  const SensorModel tof = SensorPreset("kinect_v2");
  const synth::Capture c = synth::Render(tof, K, synth::FrontoPlane(1.0));
  SensorInputs in = c.Inputs();
  in.supersample = 1;  // the views are 3x
  EXPECT_EQ(ErrorOf([&] { SimulateDepth(tof, K, in, 1); }),
            "SimulateDepth: inputs.exposure[0]: expected 8x6, got 24x18");
  in = c.Inputs();
  in.exposure.clear();
  EXPECT_EQ(ErrorOf([&] { SimulateDepth(tof, K, in, 1); }),
            "SimulateDepth: inputs.exposure: expected >= 1 views, got 0");

  const SensorModel sl = SensorPreset("realsense_r200");
  const synth::Capture s = synth::Render(sl, K, synth::FrontoPlane(1.0));
  in = s.Inputs();
  in.projector.pop_back();
  EXPECT_EQ(ErrorOf([&] { SimulateDepth(sl, K, in, 1); }),
            "SimulateDepth: inputs.projector: expected 3 views (one per exposure view), got 2");
  in = s.Inputs();
  DepthView broken = s.exposure[0];
  broken.albedo.clear();
  in.exposure[0] = &broken;
  EXPECT_EQ(ErrorOf([&] { SimulateDepth(sl, K, in, 1); }),
            "SimulateDepth: inputs.exposure[0]: expected images of 48 pixels, got depth 48, normal "
            "48, label 48, "
            "albedo 0");
}

TEST(SensorModel, RequiredViewsPerSensorType) {
  const ViewRequest ideal = RequiredViews(SensorPreset("ideal"));
  EXPECT_FALSE(ideal.projector_view);
  EXPECT_EQ(ideal.supersample, 1);
  EXPECT_EQ(ideal.exposure_samples, 1);

  const ViewRequest r200 = RequiredViews(SensorPreset("realsense_r200"));
  EXPECT_TRUE(r200.projector_view);
  EXPECT_TRUE(r200.T_camera_projector.translation().isApprox(Eigen::Vector3d(0.070, 0, 0)));
  EXPECT_TRUE(r200.T_camera_projector.linear().isIdentity());
  EXPECT_EQ(r200.supersample, 1);
  EXPECT_EQ(r200.exposure_samples, 3);
  EXPECT_EQ(r200.exposure_s, 0.010);

  const ViewRequest k2 = RequiredViews(SensorPreset("kinect_v2"));
  EXPECT_FALSE(k2.projector_view);
  EXPECT_EQ(k2.supersample, 3);
  EXPECT_EQ(k2.exposure_samples, 4);
  EXPECT_EQ(k2.exposure_s, 0.020);

  const std::vector<double> t = ExposureSubTimes(k2, 1.0);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_NEAR(t[0], 1.0 - 0.0075, 1e-12);
  EXPECT_NEAR(t[3], 1.0 + 0.0075, 1e-12);
  EXPECT_NEAR(ExposureSubTimes(r200, 2.0)[1], 2.0, 1e-12)
      << "odd counts put the middle view at the frame time";
  EXPECT_EQ(ExposureSubTimes(ideal, 3.0), std::vector<double>{3.0});
}

TEST(SensorModel, SupersampledIntrinsicsCoverEachOutputPixel) {
  CameraIntrinsics K = PresetIntrinsics("kinect_v2");
  K.distortion.k1 = 0.08;
  K.distortion.p1 = 0.001;
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> xy(-0.6, 0.6), z(0.5, 4.0);
  for (int s : {1, 2, 3, 4}) {
    const CameraIntrinsics S = SupersampledIntrinsics(K, s);
    EXPECT_EQ(S.width, K.width * s);
    EXPECT_EQ(S.height, K.height * s);
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d p(xy(gen), xy(gen), z(gen));
      const Eigen::Vector2d a = Project(K, p), b = Project(S, p);
      // output coordinate x <-> sub-pixel s x + (s - 1)/2: pixel u spans sub-pixels s u .. s u + s
      // - 1
      EXPECT_NEAR(b.x(), s * a.x() + (s - 1) / 2.0, 1e-9);
      EXPECT_NEAR(b.y(), s * a.y() + (s - 1) / 2.0, 1e-9);
    }
  }
  EXPECT_EQ(ErrorOf([&] { SupersampledIntrinsics(K, 0); }), "supersample: expected >= 1, got 0");
}

TEST(SensorModel, IdealReturnsTheMidExposureCentreSubpixelUnchanged) {
  const CameraIntrinsics K = synth::Crop(PresetIntrinsics("kinect_v1"), 32, 24);
  const CameraIntrinsics S = SupersampledIntrinsics(K, 3);
  std::vector<DepthView> views;
  for (double z : {1.0, 1.7, 2.4}) views.push_back(synth::RayCast(synth::TiltedPlane(z, 0.5), S));
  SensorInputs in;
  for (const DepthView& v : views) in.exposure.push_back(&v);
  in.supersample = 3;
  const std::vector<float> out = SimulateDepth(SensorPreset("ideal"), K, in, 1);
  ASSERT_EQ(out.size(), 32u * 24u);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u)
      ASSERT_EQ(out[static_cast<size_t>(v) * K.width + u],
                views[1].depth[views[1].Index(3 * u + 1, 3 * v + 1)]);
  // Without super-sampling: the view itself.
  const DepthView plain = synth::RayCast(synth::StepEdge(1.0, 2.0), K);
  SensorInputs one;
  one.exposure = {&plain};
  EXPECT_EQ(SimulateDepth(SensorPreset("ideal"), K, one, 9), plain.depth);
}

TEST(SensorModel, SameSeedSameBytesAnotherSeedDiffers) {
  for (const char* name : {"realsense_r200", "kinect_v1", "kinect_v2", "azure_kinect_nfov"}) {
    const SensorModel m = SensorPreset(name);
    const CameraIntrinsics K = synth::Crop(PresetIntrinsics(name), 64, 48);
    const synth::Capture c = synth::Render(
        m, K, [](double t) { return synth::StepEdge(1.0, 1.6, 0.3 * t, true, 0.2); }, 0.0);
    const std::vector<float> a = SimulateDepth(m, K, c.Inputs(), 1234);
    const std::vector<float> b = SimulateDepth(m, K, c.Inputs(), 1234);
    const std::vector<float> other = SimulateDepth(m, K, c.Inputs(), 1235);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << name;
    EXPECT_NE(std::memcmp(a.data(), other.data(), a.size() * sizeof(float)), 0) << name;
  }
}

// Two routes to one sequence: the streams' branch-free Mersenne Twister against the standard
// library's std::mt19937_64, over several twists and seeds.
TEST(SensorModel, TheStreamsMersenneTwisterIsStdMt19937x64) {
  for (std::uint64_t seed : {0ull, 1ull, 5489ull, 0x9E3779B97F4A7C15ull, ~0ull}) {
    detail::Mt19937x64 ours(seed);
    std::mt19937_64 theirs(seed);
    for (int i = 0; i < 5000; ++i) ASSERT_EQ(ours(), theirs()) << "seed " << seed << ", draw " << i;
  }
}

// The random streams behind every noise effect: moments of the uniform and normal variates
// against their values, each within 5 standard errors (n = 10^6, fixed seed), no correlation
// between neighbours or between two streams, and the normal tail at 3 sigma.
TEST(SensorModel, RandomStreamsHaveTheirDistributionsMoments) {
  const int n = 1000000;
  detail::Rng a(42, detail::Stream::kSlAxial), b(42, detail::Stream::kSlLateral),
      u(42, detail::Stream::kSlOblique);
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0, lag = 0, cross = 0, prev = 0, u1 = 0, u2 = 0, lo = 1,
         hi = 0;
  int tail = 0;
  for (int i = 0; i < n; ++i) {
    const double x = a.Normal(), y = b.Normal(), w = u.Uniform();
    m1 += x, m2 += x * x, m3 += x * x * x, m4 += x * x * x * x;
    lag += x * prev, cross += x * y, prev = x;
    tail += std::abs(x) > 3;
    u1 += w, u2 += w * w, lo = std::min(lo, w), hi = std::max(hi, w);
  }
  const double se = 1 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(m1 / n, 0.0, 5 * se);
  EXPECT_NEAR(m2 / n, 1.0, 5 * std::sqrt(2.0) * se);
  EXPECT_NEAR(m3 / n, 0.0, 5 * std::sqrt(15.0) * se);  // var(x^3) = 15
  EXPECT_NEAR(m4 / n, 3.0, 5 * std::sqrt(96.0) * se);  // var(x^4) = 105 - 9
  EXPECT_NEAR(lag / n, 0.0, 5 * se);
  EXPECT_NEAR(cross / n, 0.0, 5 * se);
  const double p3 = std::erfc(3 / std::sqrt(2.0));  // 0.0027
  EXPECT_NEAR(static_cast<double>(tail) / n, p3, 5 * std::sqrt(p3 * (1 - p3)) * se);
  EXPECT_NEAR(u1 / n, 0.5, 5 * std::sqrt(1.0 / 12) * se);
  EXPECT_NEAR(u2 / n, 1.0 / 3, 5 * std::sqrt(4.0 / 45) * se);  // var(w^2) = 1/5 - 1/9
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_LT(lo, 1e-5);
  EXPECT_GT(hi, 1 - 1e-5);
  // The same seed and stream give the same numbers; another seed others.
  detail::Rng again(42, detail::Stream::kSlAxial), other(43, detail::Stream::kSlAxial);
  detail::Rng first(42, detail::Stream::kSlAxial);
  EXPECT_EQ(first.Next(), again.Next());
  EXPECT_NE(first.Next(), other.Next());
}

TEST(SensorModel, PublishedFormulasAtKnownValues) {
  // Keselman 2017 with R200 numbers at 1 m, f = 424 px: 1^2 * 0.08 / (424 * 0.07) = 2.70 mm.
  EXPECT_NEAR(StereoDepthSigma(1.0, 424, 0.070, 0.08), 2.695e-3, 1e-6);
  EXPECT_NEAR(DisparityQuantumDepth(2.0, 424, 0.070, 1.0 / 32), 4.0 / (424 * 0.07 * 32), 1e-12);
  const StructuredLightParams k1 = SensorPreset("kinect_v1").structured_light;
  EXPECT_NEAR(NguyenAxialSigma(k1, 1.0, 0), 0.0012 + 0.0019 * 0.36, 1e-12);
  EXPECT_NEAR(NguyenAxialSigma(k1, 1.0, M_PI / 3), 0.0012 + 0.0019 * 0.36 + 0.0001 * 4.0, 1e-9);
  EXPECT_NEAR(NguyenLateralSigmaPx(k1, M_PI / 4), 0.8 + 0.035, 1e-12);
  const TofParams k2 = SensorPreset("kinect_v2").tof;
  EXPECT_NEAR(TofAxialSigma(k2, 1.0, 0), 1.3e-3, 1e-12);  // Fankhauser 2015: 1.5 - 0.5 + 0.3 mm
  EXPECT_NEAR(TofAxialSigma(k2, 2.0, 0), 1.7e-3, 1e-12);
  EXPECT_NEAR(TofAxialSigma(k2, 4.0, M_PI / 4), 1e-3 * (1.5 - 2 + 4.8 + 0.1 * 8 * 1.0), 1e-9);
  EXPECT_NEAR(ObliqueDropProbability(SensorPreset("realsense_r200").structured_light, 0.5), 0.0,
              1e-12);
}

}  // namespace
}  // namespace armsight::sim
