// Time-of-flight model: each effect measured on analytic views against its formula.
#include "sim/sensors/sensor_model.hpp"
#include "sim/sensors/sensor_noise_models.hpp"
#include "synthetic_views.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

namespace armsight::sim {
namespace {

using synth::Crop;
using synth::Render;

constexpr double kC = 299792458.0;

CameraIntrinsics K2Small() { return Crop(PresetIntrinsics("kinect_v2"), 160, 120); }  // f 365.5

/// A ToF preset with every effect off except the phasor measurement itself.
SensorModel Bare(const std::string& preset = "kinect_v2") {
  SensorModel m = SensorPreset(preset);
  TofParams& p = m.tof;
  p.noise = false;
  p.flying_pixel_filter = false;
  p.multipath_gain = 0;
  p.min_amplitude = 0;
  p.max_amplitude = 1e9;
  p.min_range_m = 0;
  p.max_range_m = 100;
  p.exposure_samples = 1;
  return m;
}

/// The exact depth an output pixel stands for: the mid view's centre sub-pixel.
double TrueDepth(const synth::Capture& c, int u, int v) {
  const DepthView& mid = c.exposure[c.exposure.size() / 2];
  const int s = c.supersample;
  return mid.depth[mid.Index(s * u + s / 2, s * v + s / 2)];
}

double RayNorm(const CameraIntrinsics& K, int u, int v) { return Unproject(K, u, v, 1.0).norm(); }

size_t CountValid(const std::vector<float>& out) {
  return static_cast<size_t>(std::count_if(out.begin(), out.end(), [](float z) { return z > 0; }));
}

/// Sample sd of (reported - true) over valid pixels, and the RMS of the per-pixel model sigma.
struct NoiseCheck {
  double measured = 0, model = 0;
  size_t n = 0;
};
NoiseCheck MeasureNoise(const SensorModel& m, const CameraIntrinsics& K, const synth::Capture& c,
                        const std::vector<float>& out) {
  double s1 = 0, s2 = 0, m2 = 0;
  NoiseCheck r;
  const DepthView& mid = c.exposure[c.exposure.size() / 2];
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const float z = out[static_cast<size_t>(v) * K.width + u];
      if (!(z > 0)) continue;
      const double zt = TrueDepth(c, u, v);
      const int s = c.supersample;
      const size_t idx = mid.Index(s * u + s / 2, s * v + s / 2);
      const double theta = synth::IncidenceAngle(mid, s * u + s / 2, s * v + s / 2);
      const double range = zt * RayNorm(K, u, v);
      const double sigma =
          TofSigma(m.tof, zt, range, theta, mid.albedo[idx] * std::cos(theta) / (range * range));
      s1 += z - zt;
      s2 += (z - zt) * (z - zt);
      m2 += sigma * sigma;
      ++r.n;
    }
  const double mean = s1 / r.n;
  r.measured = std::sqrt(s2 / r.n - mean * mean);
  r.model = std::sqrt(m2 / r.n);
  return r;
}

// ---- axial noise ----

TEST(Tof, KinectV2AxialSigmaMatchesFankhauserAt1mAnd2m) {
  const SensorModel m = SensorPreset("kinect_v2");
  const CameraIntrinsics K = K2Small();
  for (double z : {1.0, 2.0}) {
    const synth::Capture c = Render(m, K, synth::FrontoPlane(z));
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 21);
    const NoiseCheck r = MeasureNoise(m, K, c, out);
    const double published = 1e-3 * (1.5 - 0.5 * z + 0.3 * z * z);  // Fankhauser 2015 at theta = 0
    std::printf(
        "[ measured ] Kinect v2 z=%.0f m: sigma_z %.3f mm (model %.3f mm, Fankhauser theta=0 %.3f "
        "mm), n=%zu\n",
        z, r.measured * 1e3, r.model * 1e3, published * 1e3, r.n);
    EXPECT_EQ(r.n, 160u * 120u);
    EXPECT_NEAR(r.measured, r.model, 0.10 * r.model) << "z = " << z;
    EXPECT_NEAR(r.model, published, 0.02 * published);
  }
}

TEST(Tof, NoiseScaleMultipliesTheAxialSigma) {
  const CameraIntrinsics K = K2Small();
  SensorModel m = SensorPreset("kinect_v2");
  const synth::Capture c = Render(m, K, synth::FrontoPlane(1.5));
  const NoiseCheck one = MeasureNoise(m, K, c, SimulateDepth(m, K, c.Inputs(), 22));
  m.tof.noise_scale = 3;
  const NoiseCheck three = MeasureNoise(m, K, c, SimulateDepth(m, K, c.Inputs(), 22));
  std::printf("[ measured ] Kinect v2 z=1.5 m: sigma_z %.3f mm, x3: %.3f mm\n", one.measured * 1e3,
              three.measured * 1e3);
  EXPECT_NEAR(three.model, 3 * one.model, 1e-12);
  EXPECT_NEAR(three.measured, three.model, 0.10 * three.model);
}

TEST(Tof, NoiseGrowsAsAmplitudeDropsAndAzureCapsItAt17mm) {
  const CameraIntrinsics K = K2Small();
  {  // Kinect v2, a quarter of the reference albedo: sigma x (0.6 / 0.15)^0.5 = x 2.
    const SensorModel m = SensorPreset("kinect_v2");
    const synth::Capture c = Render(m, K, synth::FrontoPlane(1.0, 0.15f));
    const NoiseCheck r = MeasureNoise(m, K, c, SimulateDepth(m, K, c.Inputs(), 5));
    std::printf("[ measured ] Kinect v2 albedo 0.15 at 1 m: sigma %.3f mm (model %.3f mm)\n",
                r.measured * 1e3, r.model * 1e3);
    EXPECT_NEAR(r.model, 2 * 1.3e-3, 0.05e-3);
    EXPECT_NEAR(r.measured, r.model, 0.10 * r.model);
  }
  {  // Azure, a very dark surface: the uncapped sigma would exceed the 17 mm spec.
    SensorModel m = SensorPreset("azure_kinect_nfov");
    m.tof.min_amplitude = 0;
    m.tof.flying_pixel_filter = false;  // it would remove the noisiest pixels
    const synth::Capture c = Render(m, K, synth::FrontoPlane(2.0, 0.005f));
    const NoiseCheck r = MeasureNoise(m, K, c, SimulateDepth(m, K, c.Inputs(), 5));
    std::printf("[ measured ] Azure albedo 0.005 at 2 m: sigma %.3f mm (cap 17 mm)\n",
                r.measured * 1e3);
    EXPECT_NEAR(r.model, 0.017, 1e-9);
    EXPECT_NEAR(r.measured, 0.017, 0.0017);
  }
}

// ---- mixed (flying) pixels ----

/// Distance (px) of pixel (u, v) from the image line of a StepEdge(z_near, ..., x_edge = 0, slope).
double EdgeDistance(const CameraIntrinsics& K, int u, int v, double slope) {
  return std::abs(u - (K.cx + slope * (v - K.cy))) / std::sqrt(1 + slope * slope);
}

bool Flying(float z, double z_near, double z_far) {
  return z > 0 && std::abs(z - z_near) > 0.005 && std::abs(z - z_far) > 0.005;
}

TEST(Tof, FlyingPixelsOnlyAtDepthEdges) {
  SensorModel m = Bare();
  const CameraIntrinsics K = K2Small();
  const double slope = 0.1;
  const synth::Capture c = Render(m, K, synth::StepEdge(1.0, 1.5, 0.0, true, slope));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
  int flying = 0;
  double farthest = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u)
      if (Flying(out[static_cast<size_t>(v) * K.width + u], 1.0, 1.5)) {
        ++flying;
        farthest = std::max(farthest, EdgeDistance(K, u, v, slope));
      }
  std::printf("[ measured ] flying pixels %d (%.2f per row), farthest %.2f px from the edge\n",
              flying, static_cast<double>(flying) / K.height, farthest);
  EXPECT_GT(flying, K.height / 2);
  EXPECT_LE(farthest, 1.0);
  // Flat areas are exact.
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u)
      if (EdgeDistance(K, u, v, slope) > 1.0) {
        EXPECT_NEAR(out[static_cast<size_t>(v) * K.width + u], TrueDepth(c, u, v), 1e-5)
            << u << "," << v;
      }

  // libfreenect2's filter removes most of them.
  m.tof.flying_pixel_filter = true;
  const std::vector<float> filtered = SimulateDepth(m, K, c.Inputs(), 1);
  int left = 0;
  for (float z : filtered) left += Flying(z, 1.0, 1.5) ? 1 : 0;
  std::printf("[ measured ] after the flying-pixel filter: %d\n", left);
  EXPECT_LE(left, flying / 2);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u)
      if (EdgeDistance(K, u, v, slope) > 1.5) {
        EXPECT_GT(filtered[static_cast<size_t>(v) * K.width + u], 0.0f);
      }
}

TEST(Tof, MixedPixelIsTheAmplitudeWeightedPhasorMean) {
  const SensorModel m = Bare();
  const CameraIntrinsics K = K2Small();
  const synth::Capture c = Render(m, K, synth::StepEdge(1.0, 1.5, 0.0, true, 0.1));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
  const DepthView& view = c.exposure[0];
  const int s = c.supersample;
  const double k = 4 * M_PI * m.tof.modulation_frequency_hz / kC;
  int checked = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      std::complex<double> sum = 0;
      double a_sum = 0, ar_sum = 0;
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) {
          const int U = s * u + i, V = s * v + j;
          const double r =
              view.depth[view.Index(U, V)] * Unproject(view.intrinsics, U, V, 1.0).norm();
          const double a =
              view.albedo[view.Index(U, V)] * std::cos(synth::IncidenceAngle(view, U, V)) / (r * r);
          sum += std::polar(a, k * r);
          a_sum += a;
          ar_sum += a * r;
        }
      double r = std::arg(sum) / k;  // wrapped range, then the wrap nearest the weighted mean
      const double half = kC / (2 * m.tof.modulation_frequency_hz);
      r += std::round((ar_sum / a_sum - r) / half) * half;
      const float z = out[static_cast<size_t>(v) * K.width + u];
      ASSERT_NEAR(z, r / RayNorm(K, u, v), 2e-5) << u << "," << v;
      checked += Flying(z, 1.0, 1.5) ? 1 : 0;
    }
  EXPECT_GT(checked, 0);
}

// ---- amplitude ----

TEST(Tof, LowAndSaturatedAmplitudeInvalidated) {
  const CameraIntrinsics K = K2Small();
  {  // Far: valid exactly where albedo cos(theta) / r^2 >= min_amplitude.
    SensorModel m = Bare();
    m.tof.min_amplitude = SensorPreset("kinect_v2").tof.min_amplitude;
    const synth::Capture c = Render(m, K, synth::FrontoPlane(7.6));
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
    int valid = 0, invalid = 0;
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        const double r = 7.6 * RayNorm(K, u, v);
        const double a = 0.6 * (7.6 / r) / (r * r);  // cos(theta) = z / r on a fronto plane
        if (std::abs(a - m.tof.min_amplitude) < 2e-4) continue;  // the 9 sub-pixels straddle it
        const bool ok = out[static_cast<size_t>(v) * K.width + u] > 0;
        EXPECT_EQ(ok, a > m.tof.min_amplitude) << u << "," << v << " a = " << a;
        (ok ? valid : invalid)++;
      }
    EXPECT_GT(valid, 100);
    EXPECT_GT(invalid, 100);
  }
  const SensorModel k2 = SensorPreset("kinect_v2");
  auto valid_at = [&](const SensorModel& m, double z, float albedo) {
    const synth::Capture c = Render(m, K, synth::FrontoPlane(z, albedo));
    return CountValid(SimulateDepth(m, K, c.Inputs(), 1));
  };
  EXPECT_EQ(valid_at(k2, 2.0, 0.02f), 0u) << "dark: a = 0.005";
  EXPECT_EQ(valid_at(k2, 2.0, 0.6f), 160u * 120u);
  SensorModel near = k2;
  near.tof.min_range_m = 0.1;
  EXPECT_EQ(valid_at(near, 0.28, 1.0f), 0u) << "saturated: a ~ 12 > 10";
  EXPECT_EQ(valid_at(near, 0.40, 1.0f), 160u * 120u);
}

// ---- range ----

TEST(Tof, RangeGatingAndPhaseWrap) {
  const CameraIntrinsics K = K2Small();
  auto valid_at = [&](const SensorModel& m, double z) {
    const synth::Capture c = Render(m, K, synth::FrontoPlane(z));
    return CountValid(SimulateDepth(m, K, c.Inputs(), 1));
  };
  const SensorModel k2 = SensorPreset("kinect_v2");
  EXPECT_EQ(valid_at(k2, 0.45), 0u);
  EXPECT_EQ(valid_at(k2, 0.55), 160u * 120u);
  EXPECT_EQ(valid_at(k2, 4.4), 160u * 120u);
  EXPECT_EQ(valid_at(k2, 4.6), 0u);
  const SensorModel az = SensorPreset("azure_kinect_nfov");
  EXPECT_EQ(valid_at(az, 3.8), 160u * 120u);
  EXPECT_EQ(valid_at(az, 3.95), 0u);

  // Beyond the unambiguous range c / (2 f_u) = 18.74 m the range wraps around.
  const SensorModel m = Bare();
  const double wrap = kC / (2 * m.tof.unwrap_frequency_hz);
  const synth::Capture c = Render(m, K, synth::FrontoPlane(20.0));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
  for (int v = 0; v < K.height; v += 7)
    for (int u = 0; u < K.width; u += 7) {
      const double n = RayNorm(K, u, v);
      EXPECT_NEAR(out[static_cast<size_t>(v) * K.width + u], (20.0 * n - wrap) / n, 1e-4);
    }
}

// ---- multipath ----

TEST(Tof, MultipathBiasPositiveInConcaveCornerZeroOnOpenPlane) {
  SensorModel m = SensorPreset("kinect_v2");
  m.tof.noise = false;
  m.tof.flying_pixel_filter = false;
  const CameraIntrinsics K = K2Small();
  {
    const synth::Capture c = Render(m, K, synth::FrontoPlane(1.5));
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u)
        ASSERT_NEAR(out[static_cast<size_t>(v) * K.width + u], TrueDepth(c, u, v), 1e-5);
  }
  const synth::Capture c = Render(m, K, synth::ConcaveCorner(1.5));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
  double near_sum = 0, near_max = 0;
  int near_n = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const double dist = std::abs(u - K.cx);  // the corner line is the column u = cx
      const double bias = out[static_cast<size_t>(v) * K.width + u] - TrueDepth(c, u, v);
      if (dist >= 2 && dist <= 10) {
        EXPECT_GT(bias, 0.0) << u << "," << v;
        near_sum += bias;
        near_max = std::max(near_max, bias);
        ++near_n;
      }
      if (dist > m.tof.multipath_window_px + 2) { EXPECT_NEAR(bias, 0.0, 1e-5) << u << "," << v; }
    }
  std::printf(
      "[ measured ] multipath 2-10 px from a 90 deg corner at 1.5 m: mean %.2f mm, max %.2f mm\n",
      1e3 * near_sum / near_n, 1e3 * near_max);
  EXPECT_GT(near_sum / near_n, 0.5e-3);
  EXPECT_LT(near_max, 0.05);
}

// ---- systematic error ----

TEST(Tof, SystematicOffsetAndScaleShiftTheRange) {
  SensorModel m = Bare();
  m.tof.systematic_offset_m = 0.011;
  m.tof.systematic_scale = 0.001;
  const CameraIntrinsics K = K2Small();
  const synth::Capture c = Render(m, K, synth::FrontoPlane(2.0));
  const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const double n = RayNorm(K, u, v), z = TrueDepth(c, u, v);
      // range r -> r (1 + scale) + offset, reported as z = range / |ray|
      ASSERT_NEAR(out[static_cast<size_t>(v) * K.width + u], (z * n * 1.001 + 0.011) / n, 5e-6);
    }
}

// ---- motion ----

TEST(Tof, MotionSmearsMovingEdges) {
  SensorModel m = Bare();
  m.tof.exposure_samples = 4;  // one view per phase bucket
  const CameraIntrinsics K = K2Small();
  auto flying_per_row = [&](double speed) {
    const synth::Capture c =
        Render(m, K, [speed](double t) { return synth::StepEdge(1.0, 1.5, speed * t, true); });
    const std::vector<float> out = SimulateDepth(m, K, c.Inputs(), 1);
    int n = 0;
    for (float z : out) n += Flying(z, 1.0, 1.5) ? 1 : 0;
    return static_cast<double>(n) / K.height;
  };
  const double moving = flying_per_row(0.5), still = flying_per_row(0);
  // The edge moves 0.5 m/s * 20 ms * 3/4 (first to last bucket) = 7.5 mm = 2.7 px at 1 m.
  std::printf("[ measured ] ToF motion: %.2f mixed pixels/row moving, %.2f still\n", moving, still);
  EXPECT_EQ(still, 0.0);
  EXPECT_GE(moving, 2.0);
}

}  // namespace
}  // namespace armsight::sim
