// Structured-light model: each effect measured on analytic views against its formula.
#include "sim/sensors/sensor_model.hpp"
#include "sim/sensors/sensor_noise_models.hpp"
#include "synthetic_views.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace armsight::sim {
namespace {

using synth::Crop;
using synth::Render;

CameraIntrinsics R200Small() {
  return Crop(PresetIntrinsics("realsense_r200"), 160, 120);
}  // f 424
CameraIntrinsics KinectSmall() { return Crop(PresetIntrinsics("kinect_v1"), 160, 120); }  // f 580

/// A preset with every effect off, so a test can switch on the one it measures.
SensorModel Bare(const std::string& preset) {
  SensorModel m = SensorPreset(preset);
  StructuredLightParams& p = m.structured_light;
  p.noise = false;
  p.subpixel_step_px = 0;
  p.lateral_noise = false;
  p.shadows = false;
  p.edge_dropout = false;
  p.oblique_dropout = false;
  p.albedo_dropout = false;
  p.interference = false;
  p.exposure_samples = 1;
  return m;
}

struct Residuals {
  double mean = 0, sd = 0;
  size_t n = 0;
};

/// Statistics of (reported - true) depth over the valid pixels (truth: the mid view, s = 1).
Residuals Measure(const std::vector<float>& out, const DepthView& truth) {
  Residuals r;
  double s1 = 0, s2 = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    if (!(out[i] > 0)) continue;
    const double e = out[i] - truth.depth[i];
    s1 += e;
    s2 += e * e;
    ++r.n;
  }
  r.mean = s1 / r.n;
  r.sd = std::sqrt(s2 / r.n - r.mean * r.mean);
  return r;
}

size_t CountValid(const std::vector<float>& out) {
  return static_cast<size_t>(std::count_if(out.begin(), out.end(), [](float z) { return z > 0; }));
}

// ---- axial noise ----

TEST(StructuredLight, R200AxialSigmaMatchesKeselmanAt1mAnd2m) {
  const SensorModel m = SensorPreset("realsense_r200");  // every effect on, as the preset ships
  const CameraIntrinsics K = R200Small();
  for (double z : {1.0, 2.0}) {
    const synth::Capture c = Render(m, K, synth::FrontoPlane(z));
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 42);
    const Residuals r = Measure(out, c.exposure[1]);
    const double model = StereoDepthSigma(z, K.fx, m.structured_light.baseline_m, 0.08);
    std::printf("[ measured ] R200 z=%.0f m: sigma_z %.3f mm (model %.3f mm), n=%zu\n", z,
                r.sd * 1e3, model * 1e3, r.n);
    EXPECT_GT(r.n, 10000u);
    EXPECT_NEAR(r.sd, model, 0.10 * model) << "z = " << z;
    EXPECT_LT(std::abs(r.mean), 0.2 * model);
  }
}

// noise_scale (sweeps of noise): the measured sigma follows the model times the scale; 0 = only
// the quantisation left.
TEST(StructuredLight, NoiseScaleMultipliesTheAxialSigma) {
  const CameraIntrinsics K = R200Small();
  const synth::Capture c = Render(SensorPreset("realsense_r200"), K, synth::FrontoPlane(1.5));
  const double model =
      StereoDepthSigma(1.5, K.fx, SensorPreset("realsense_r200").structured_light.baseline_m, 0.08);
  for (double scale : {0.0, 2.0, 4.0}) {
    SensorModel m = SensorPreset("realsense_r200");
    m.structured_light.noise_scale = scale;
    const Residuals r = Measure(SimulateDepth(m, K, c.Inputs(), 43), c.exposure[1]);
    std::printf(
        "[ measured ] R200 z=1.5 m noise_scale %.0f: sigma_z %.3f mm (model x scale %.3f mm)\n",
        scale, r.sd * 1e3, scale * model * 1e3);
    if (scale == 0) {
      EXPECT_LT(r.sd, 0.5 * model);  // quantisation only (1/32 px steps)
    } else {
      EXPECT_NEAR(r.sd, scale * model, 0.10 * scale * model) << "scale " << scale;
    }
  }
}

TEST(StructuredLight, KinectV1AxialSigmaMatchesNguyenAt1mAnd2m) {
  const SensorModel m = SensorPreset("kinect_v1");
  const CameraIntrinsics K = KinectSmall();
  for (double z : {1.0, 2.0}) {
    const synth::Capture c = Render(m, K, synth::FrontoPlane(z));
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 7);
    const DepthView& truth = c.exposure[1];
    double model2 = 0;
    size_t n = 0;
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u)
        if (out[truth.Index(u, v)] > 0) {
          const double s =
              NguyenAxialSigma(m.structured_light, z, synth::IncidenceAngle(truth, u, v));
          model2 += s * s;
          ++n;
        }
    const double model = std::sqrt(model2 / n);
    const Residuals r = Measure(out, truth);
    std::printf("[ measured ] Kinect v1 z=%.0f m: sigma_z %.3f mm (Nguyen %.3f mm), n=%zu\n", z,
                r.sd * 1e3, model * 1e3, r.n);
    EXPECT_GT(r.n, 10000u);
    EXPECT_NEAR(r.sd, model, 0.10 * model) << "z = " << z;
  }
}

// ---- sub-pixel quantisation ----

/// Distinct reported depths of a fronto plane, and how their gaps compare with one disparity
/// quantum's depth step z^2 q / (f B).
void ExpectQuantisationLevels(const std::string& preset, const CameraIntrinsics& K, double z,
                              double step_px, int max_levels) {
  SensorModel m = SensorPreset(preset);
  m.structured_light.lateral_noise = false;
  const synth::Capture c = Render(m, K, synth::FrontoPlane(z));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 3);
  std::map<float, int> levels;
  for (float d : out)
    if (d > 0) ++levels[d];
  ASSERT_GE(levels.size(), 4u);
  EXPECT_LE(static_cast<int>(levels.size()), max_levels) << "quantised depth takes few values";
  int single = 0, total = 0;
  double worst = 0;
  for (auto it = levels.begin(), next = std::next(it); next != levels.end(); ++it, ++next) {
    const double mid = 0.5 * (it->first + next->first);
    const double expected =
        DisparityQuantumDepth(mid, K.fx, m.structured_light.baseline_m, step_px);
    const double ratio = (next->first - it->first) / expected;
    const double k = std::round(ratio);
    EXPECT_NEAR(ratio, k, 0.02 * k) << "every gap is a whole number of quanta";
    if (k == 1) {
      ++single;
      worst = std::max(worst, std::abs(ratio - 1));
    }
    ++total;
  }
  std::printf(
      "[ measured ] %s z=%.0f m: %zu levels, %d/%d gaps of one quantum (%.3f mm, worst dev %.2f "
      "%%)\n",
      preset.c_str(), z, levels.size(), single, total,
      DisparityQuantumDepth(z, K.fx, m.structured_light.baseline_m, step_px) * 1e3, worst * 100);
  EXPECT_GE(single, 0.8 * total);
}

TEST(StructuredLight, R200QuantisationLevelsAtOneThirtySecondPixel) {
  ExpectQuantisationLevels("realsense_r200", R200Small(), 1.0, 1.0 / 32, 40);
  ExpectQuantisationLevels("realsense_r200", R200Small(), 2.0, 1.0 / 32, 40);
}

TEST(StructuredLight, KinectV1QuantisationLevelsAtOneEighthPixel) {
  ExpectQuantisationLevels("kinect_v1", KinectSmall(), 1.0, 1.0 / 8, 12);
  ExpectQuantisationLevels("kinect_v1", KinectSmall(), 2.0, 1.0 / 8, 12);
}

// ---- occlusion shadows ----

TEST(StructuredLight, ShadowFallsOnTheSideAwayFromTheProjector) {
  SensorModel m = Bare("realsense_r200");
  m.structured_light.shadows = true;
  const CameraIntrinsics K = R200Small();
  const double zn = 1.0, zf = 2.0;
  const double fB = K.fx * m.structured_light.baseline_m;
  const double width_px = fB * (1 / zn - 1 / zf);  // disparity difference = shadow width
  const int v = K.height / 2;
  const int edge = static_cast<int>(std::ceil(K.cx));  // first column of the near surface

  // Projector at +x, near surface on the right: the far surface just left of the edge is shadowed.
  {
    const synth::Capture c = Render(m, K, synth::StepEdge(zn, zf, 0.0, true));
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
    int shadow = 0;
    for (int u = edge - 30; u < edge; ++u) shadow += out[c.exposure[0].Index(u, v)] > 0 ? 0 : 1;
    std::printf("[ measured ] R200 shadow %d px left of the edge (model %.2f px)\n", shadow,
                width_px);
    EXPECT_NEAR(shadow, width_px, 1.0);
    for (int u = edge - static_cast<int>(width_px) + 1; u < edge; ++u)
      EXPECT_EQ(out[c.exposure[0].Index(u, v)], 0.0f) << "u = " << u;
    for (int u = edge; u < edge + 20; ++u)
      EXPECT_GT(out[c.exposure[0].Index(u, v)], 0.0f) << "near surface, u = " << u;
  }
  // Near surface on the left: the projector sees round its right edge, no shadow there.
  {
    const synth::Capture c = Render(m, K, synth::StepEdge(zn, zf, 0.0, false));
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
    for (int u = edge - 20; u < edge + 30; ++u)
      EXPECT_GT(out[c.exposure[0].Index(u, v)], 0.0f) << "u = " << u;
  }
}

TEST(StructuredLight, SecondImagerFieldLimitsTheLeftBorder) {
  // R200's second imager has the camera's field: the leftmost f B / z columns have no match.
  SensorModel m = Bare("realsense_r200");
  m.structured_light.shadows = true;
  const CameraIntrinsics K = R200Small();
  const synth::Capture c = Render(m, K, synth::FrontoPlane(1.0));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
  const double band = K.fx * m.structured_light.baseline_m / 1.0;
  int missing = 0;
  for (int u = 0; u < K.width; ++u) missing += out[c.exposure[0].Index(u, 60)] > 0 ? 0 : 1;
  EXPECT_NEAR(missing, band, 1.0);
  // Kinect v1's projector is wider than its camera: no band.
  SensorModel k = Bare("kinect_v1");
  k.structured_light.shadows = true;
  const synth::Capture ck = Render(k, KinectSmall(), synth::FrontoPlane(1.0));
  EXPECT_EQ(CountValid(SimulateDepth(k, KinectSmall(), ck.Inputs(), 1)), 160u * 120u);
}

// ---- edge dropout ----

TEST(StructuredLight, EdgeDropoutWithinHalfAWindowOfDepthEdges) {
  SensorModel m = Bare("realsense_r200");
  m.structured_light.edge_dropout = true;
  const CameraIntrinsics K = R200Small();
  const synth::Capture c = Render(m, K, synth::StepEdge(1.0, 2.0, 0.0, false));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
  const double edge_x = K.cx;  // the edge runs along u = cx (between columns 79 and 80)
  const int h = m.structured_light.edge_window_px / 2;
  for (int v = h; v < K.height - h; ++v)
    for (int u = h; u < K.width - h; ++u) {
      const double dist = std::abs(u - edge_x);
      const bool valid = out[c.exposure[0].Index(u, v)] > 0;
      if (dist < h) {
        EXPECT_FALSE(valid) << u << "," << v;
      } else if (dist > h + 0.5) {
        EXPECT_TRUE(valid) << u << "," << v;
      }
    }
  // A tilted plane has no depth edge: nothing dropped away from the image border.
  const synth::Capture t = Render(m, K, synth::TiltedPlane(1.0, 45 * M_PI / 180));
  const std::vector<float> tilted = SimulateDepth(m, K, t.Inputs(), 1);
  for (int v = h; v < K.height - h; ++v)
    for (int u = h; u < K.width - h; ++u)
      EXPECT_GT(tilted[t.exposure[0].Index(u, v)], 0.0f) << u << "," << v;
}

// ---- oblique and dark surfaces ----

TEST(StructuredLight, ObliqueDropoutFollowsItsCosineRamp) {
  SensorModel m = Bare("realsense_r200");
  m.structured_light.oblique_dropout = true;
  const CameraIntrinsics K = R200Small();
  const synth::Capture c = Render(m, K, synth::TiltedPlane(1.0, 73 * M_PI / 180));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 5);
  double expected = 0;
  size_t seen = 0, dropped = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const size_t i = c.exposure[0].Index(u, v);
      if (!(c.exposure[0].depth[i] > 0)) continue;
      ++seen;
      expected +=
          ObliqueDropProbability(m.structured_light, synth::IncidenceAngle(c.exposure[0], u, v));
      dropped += out[i] > 0 ? 0 : 1;
    }
  expected /= seen;
  const double measured = static_cast<double>(dropped) / seen;
  std::printf("[ measured ] oblique dropout %.4f (model %.4f)\n", measured, expected);
  EXPECT_GT(expected, 0.2);
  EXPECT_LT(expected, 0.8);
  EXPECT_NEAR(measured, expected, 0.015);
  // Facing the camera: nothing dropped.
  const synth::Capture f = Render(m, K, synth::FrontoPlane(1.0));
  EXPECT_EQ(CountValid(SimulateDepth(m, K, f.Inputs(), 5)), 160u * 120u);
}

TEST(StructuredLight, DarkSurfacesDropOut) {
  SensorModel m = Bare("realsense_r200");
  m.structured_light.albedo_dropout = true;
  const CameraIntrinsics K = R200Small();
  const double n = K.width * K.height;
  for (float albedo : {0.02f, 0.10f, 0.5f}) {
    const synth::Capture c = Render(m, K, synth::FrontoPlane(1.0, albedo));
    const double dropped = 1.0 - CountValid(SimulateDepth(m, K, c.Inputs(), 9)) / n;
    const double expected = AlbedoDropProbability(m.structured_light, albedo);
    std::printf("[ measured ] albedo %.2f: dropped %.4f (model %.4f)\n", albedo, dropped, expected);
    EXPECT_NEAR(dropped, expected, 0.015);
  }
}

// ---- range ----

TEST(StructuredLight, RangeLimitsFromDisparityAndMaxRange) {
  const SensorModel r200 = SensorPreset("realsense_r200");
  const CameraIntrinsics K = R200Small();
  const double z_min = K.fx * 0.070 / 63.0;  // 63 px disparity limit: 0.471 m at f = 424
  auto valid_at = [&](const SensorModel& m, const CameraIntrinsics& Kc, double z) {
    const synth::Capture c = Render(m, Kc, synth::FrontoPlane(z));
    return CountValid(SimulateDepth(m, Kc, c.Inputs(), 2));
  };
  EXPECT_EQ(valid_at(r200, K, z_min - 0.02), 0u);
  EXPECT_GT(valid_at(r200, K, z_min + 0.03), 8000u);
  EXPECT_GT(valid_at(r200, K, 3.3), 10000u);
  EXPECT_EQ(valid_at(r200, K, 3.7), 0u);
  const SensorModel k1 = SensorPreset("kinect_v1");
  EXPECT_EQ(valid_at(k1, KinectSmall(), 0.45), 0u);
  EXPECT_GT(valid_at(k1, KinectSmall(), 0.55), 15000u);
  EXPECT_GT(valid_at(k1, KinectSmall(), 3.8), 15000u);
  EXPECT_EQ(valid_at(k1, KinectSmall(), 4.2), 0u);
}

// ---- interference ----

TEST(StructuredLight, InterferenceDropsPerOverlappingProjector) {
  SensorModel m = SensorPreset("kinect_v1");
  const CameraIntrinsics K = KinectSmall();
  const synth::World world = synth::FrontoPlane(1.5);
  CameraIntrinsics wide;  // the other projectors light the whole plane patch this camera sees
  wide.width = 320;
  wide.height = 240;
  wide.fx = wide.fy = 160;
  wide.cx = 159.5;
  wide.cy = 119.5;
  std::vector<Eigen::Isometry3d> others;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * M_PI * k / 5;
    others.push_back(LookAt(Eigen::Vector3d(0.4 * std::cos(a), 0.4 * std::sin(a), 0),
                            Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(0, -1, 0)));
  }
  const synth::Capture alone = Render(m, K, world);
  const std::vector<float> base = SimulateDepth(m, K, alone.Inputs(), 11);
  for (int n : {1, 5}) {
    const synth::Capture c = Render(
        m, K, world, std::vector<Eigen::Isometry3d>(others.begin(), others.begin() + n), wide);
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 11);
    size_t valid_before = 0, lost = 0;
    for (size_t i = 0; i < out.size(); ++i) {
      if (!(base[i] > 0)) continue;
      ++valid_before;
      lost += out[i] > 0 ? 0 : 1;
    }
    const double measured = static_cast<double>(lost) / valid_before;
    const double expected = 1 - std::pow(1 - m.structured_light.interference_drop_probability, n);
    std::printf("[ measured ] Kinect v1 with %d other projector(s): %.4f missing (model %.4f)\n", n,
                measured, expected);
    EXPECT_NEAR(measured, expected, n == 1 ? 0.006 : 0.012);
  }
  EXPECT_NEAR(1 - std::pow(1 - m.structured_light.interference_drop_probability, 5), 0.166, 0.002)
      << "Maimone & Fuchs 2012: 16.6 % with 6 Kinects";
  // R200: patterns add, no interference.
  const SensorModel r200 = SensorPreset("realsense_r200");
  const synth::Capture r_alone = Render(r200, R200Small(), world);
  const synth::Capture r_five = Render(r200, R200Small(), world, others, wide);
  EXPECT_EQ(SimulateDepth(r200, R200Small(), r_alone.Inputs(), 11),
            SimulateDepth(r200, R200Small(), r_five.Inputs(), 11));
}

// ---- lateral noise ----

TEST(StructuredLight, LateralNoiseJittersEdgesByNguyenSigma) {
  SensorModel m = Bare("kinect_v1");
  m.structured_light.lateral_noise = true;
  const CameraIntrinsics K = Crop(PresetIntrinsics("kinect_v1"), 40, 1000);
  const synth::Capture c =
      Render(m, K, synth::StepEdge(1.0, 1.5, 0.0, true));  // edge between u = 19, 20
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 13);
  const DepthView& truth = c.exposure[0];
  for (int k = 0; k < 2; ++k) {
    double expected = 0, crossed = 0, n = 0;
    for (int v = 0; v < K.height; ++v)
      for (int u : {20 + k, 19 - k}) {  // k pixels in from the edge, either side
        const size_t i = truth.Index(u, v);
        const double sigma =
            NguyenLateralSigmaPx(m.structured_light, synth::IncidenceAngle(truth, u, v));
        // The pixel reads the other surface when its shift rounds across the edge, i.e. by more
        // than k + 1/2 towards it: P = Phi(-(k + 0.5) / sigma).
        expected += 0.5 * std::erfc((k + 0.5) / sigma / std::sqrt(2.0));
        crossed += std::abs(out[i] - truth.depth[i]) > 0.1 ? 1 : 0;
        ++n;
      }
    std::printf("[ measured ] lateral: %d px from the edge, %.4f read across (model %.4f)\n", k,
                crossed / n, expected / n);
    EXPECT_NEAR(crossed / n, expected / n, k == 0 ? 0.03 : 0.012);
  }
}

// ---- motion ----

TEST(StructuredLight, MotionSmearsMovingEdgesIntoHoles) {
  SensorModel m = Bare("realsense_r200");
  m.structured_light.exposure_samples = 3;
  m.structured_light.exposure_s = 0.010;
  const CameraIntrinsics K = R200Small();
  auto holes_per_row = [&](double speed) {
    const synth::Capture c =
        Render(m, K, [speed](double t) { return synth::StepEdge(1.0, 2.0, speed * t, true); });
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 4);
    return static_cast<double>(K.width * K.height - CountValid(out)) / K.height;
  };
  // Sub-times at -T/3, 0, T/3: the edge covers (2/3) v T f / z pixels between the first and last.
  const double speed = 3.0;
  const double band = 2.0 / 3.0 * speed * m.structured_light.exposure_s * K.fx / 1.0;
  const double moving = holes_per_row(speed), still = holes_per_row(0);
  std::printf("[ measured ] SL motion: %.2f holes/row moving (model %.2f), %.2f still\n", moving,
              band, still);
  EXPECT_EQ(still, 0.0);
  EXPECT_NEAR(moving, band, 1.0);
}

TEST(StructuredLight, MotionInDepthAveragesDisparity) {
  SensorModel m = Bare("realsense_r200");
  m.structured_light.exposure_samples = 3;
  const CameraIntrinsics K = R200Small();
  const double speed = 2.0;  // m/s towards the far side
  const synth::Capture c =
      Render(m, K, [speed](double t) { return synth::FrontoPlane(1.0 + speed * t); });
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 4);
  double inv = 0;
  for (const DepthView& v : c.exposure) inv += 1.0 / v.depth[0];
  const double expected = c.exposure.size() / inv;  // z of the mean disparity: the harmonic mean
  for (float z : out) ASSERT_NEAR(z, expected, 2e-6);
  EXPECT_LT(expected, 1.0) << "harmonic mean below the frame-time depth";
}

}  // namespace
}  // namespace armsight::sim
