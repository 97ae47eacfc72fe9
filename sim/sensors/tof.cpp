/// @file The AMCW time-of-flight pipeline. Per output pixel:
///   1. every sub-pixel sample i (s x s per view) returns amplitude a_i = albedo cos(theta) / r^2
///      at phase phi_i = 4 pi f r_i / c (no return where the view saw nothing);
///   2. four correlation buckets C_b = mean_i a_i cos(phi_i - b pi/2), b = 0..3, each taken from
///      the sub-views of its share of the capture time (time order), so a moving scene mixes
///      phases across buckets; I = (C_0 - C_2)/2, Q = (C_1 - C_3)/2. For a static scene this is
///      the amplitude-weighted phasor mean, so sub-pixels straddling an edge give mixed ("flying")
///      pixels, and only there. A pixel that is the same in every view is computed from one
///      view (identical buckets give exactly that phasor mean);
///   3. amplitude |I + iQ| below min_amplitude, or mean sub-pixel amplitude above max_amplitude
///      (saturation): invalid;
///   4. range = wrapped phase range + k c/(2f), with k chosen by the coarse, amplitude-weighted
///      mean range modulo the unambiguous range c/(2 f_u) (the low-frequency phases of a
///      multi-frequency camera; beyond it, ranges wrap around);
///   5. + multipath bias (tof_multipath.cpp), + systematic offset + scale * range;
///   6. axial noise TofSigma(z, theta, amplitude) (Fankhauser 2015 scaled by amplitude), depth
///      z = range / |ray|, range gating on z; 7. flying-pixel filter (tof_flying_pixel_filter.cpp).

#include "sim/sensors/tof.hpp"

#include "sim/sensors/sensor_noise_models.hpp"
#include "sim/sensors/sensor_noise_util.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace armsight::sim::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The exposure views feeding each correlation bucket: with n >= 4 views, view j goes to
/// bucket floor(4 j / n); with fewer, bucket b reads view floor(b n / 4).
std::array<std::vector<size_t>, 4> BucketViews(size_t n) {
  std::array<std::vector<size_t>, 4> buckets;
  if (n >= 4) {
    for (size_t j = 0; j < n; ++j) buckets[4 * j / n].push_back(j);
  } else {
    for (size_t b = 0; b < 4; ++b) buckets[b].push_back(b * n / 4);
  }
  return buckets;
}

/// What a pixel's samples add up to.
struct Phasor {
  double amplitude = 0;                        ///< |I + iQ|
  double r_wrapped = 0;                        ///< phase range in [0, c / 2f)
  double a_sum = 0, ar_sum = 0, acos_sum = 0;  ///< sums of a, a r, a cos(theta) over the samples
  int samples = 0;                             ///< samples taken, with or without a return
};

double WrappedRange(double I, double Q, double phase_per_m) {
  double phi = std::atan2(Q, I);
  if (phi < 0) phi += 2 * kPi;
  return phi / phase_per_m;
}

/// Below this spread of ranges in a static pixel the phasor mean's phase equals the amplitude-
/// weighted mean range to third order in k * spread (< 1 um here), so no trigonometry is needed.
constexpr double kFastSpreadM = 0.005;

/// The s x s sub-pixels (U0 + i, V0 + j) of one output pixel.
struct Block {
  int U0, V0, s;

  bool SameInAllViews(const std::vector<const DepthView*>& views) const {
    for (size_t k = 1; k < views.size(); ++k)
      if (!SameBlock(*views[0], *views[k], U0, V0, s)) return false;
    return true;
  }

  /// Static pixel: the amplitude-weighted phasor mean of one view's sub-pixels.
  Phasor Mean(const DepthView& view, const PixelRays& rays, double phase_per_m) const {
    Phasor ph;
    double lo = 1e300, hi = -1e300;
    for (int j = 0; j < s; ++j)
      for (int i = 0; i < s; ++i) {
        const Sample x = Take(view, rays, U0 + i, V0 + j);
        ++ph.samples;
        if (!(x.a > 0)) continue;
        ph.a_sum += x.a;
        ph.ar_sum += x.a * x.r;
        ph.acos_sum += x.a * x.cos_theta;
        lo = std::min(lo, x.r);
        hi = std::max(hi, x.r);
      }
    if (!(ph.a_sum > 0)) return ph;
    if (hi - lo < kFastSpreadM) {
      ph.amplitude = ph.a_sum / ph.samples;
      ph.r_wrapped = std::fmod(ph.ar_sum / ph.a_sum, 2 * kPi / phase_per_m);  // half wavelength
      return ph;
    }
    double I = 0, Q = 0;
    for (int j = 0; j < s; ++j)
      for (int i = 0; i < s; ++i) {
        const Sample x = Take(view, rays, U0 + i, V0 + j);
        if (!(x.a > 0)) continue;
        I += x.a * std::cos(phase_per_m * x.r);
        Q += x.a * std::sin(phase_per_m * x.r);
      }
    I /= ph.samples;
    Q /= ph.samples;
    ph.amplitude = std::hypot(I, Q);
    ph.r_wrapped = WrappedRange(I, Q, phase_per_m);
    return ph;
  }

  /// General case: C_b = mean a cos(phi - b pi/2) over bucket b's views; I = (C0 - C2)/2,
  /// Q = (C1 - C3)/2.
  Phasor Buckets(const std::vector<const DepthView*>& views,
                 const std::array<std::vector<size_t>, 4>& buckets, const PixelRays& rays,
                 double phase_per_m) const {
    Phasor ph;
    std::array<double, 4> C{};
    for (int b = 0; b < 4; ++b) {
      double sum = 0;
      int nb = 0;
      for (size_t k : buckets[b])
        for (int j = 0; j < s; ++j)
          for (int i = 0; i < s; ++i) {
            const Sample x = Take(*views[k], rays, U0 + i, V0 + j);
            ++nb;
            if (!(x.a > 0)) continue;
            const double phi = phase_per_m * x.r;
            // cos(phi - b pi/2) for b = 0..3: cos, sin, -cos, -sin.
            sum += x.a * (b == 0   ? std::cos(phi)
                          : b == 1 ? std::sin(phi)
                          : b == 2 ? -std::cos(phi)
                                   : -std::sin(phi));
            ph.a_sum += x.a;
            ph.ar_sum += x.a * x.r;
            ph.acos_sum += x.a * x.cos_theta;
          }
      C[b] = sum / nb;
      ph.samples += nb;
    }
    const double I = 0.5 * (C[0] - C[2]), Q = 0.5 * (C[1] - C[3]);
    ph.amplitude = std::hypot(I, Q);
    ph.r_wrapped = WrappedRange(I, Q, phase_per_m);
    return ph;
  }
};

/// Per output row, the output columns [x, y) whose sub-pixels may hold a hit in some view, from
/// the views' hit spans (DepthView::hit_span); outside them every view saw nothing, so no light
/// returns. Every column where a view has no hit spans.
std::vector<Eigen::Vector2i> ReachedColumns(const std::vector<const DepthView*>& views, int s,
                                            const CameraIntrinsics& K) {
  std::vector<Eigen::Vector2i> reach(static_cast<size_t>(K.height), Eigen::Vector2i(0, K.width));
  for (const DepthView* view : views)
    if (view->hit_span.size() != static_cast<size_t>(view->height()) ||
        view->height() != s * K.height)
      return reach;
  for (int v = 0; v < K.height; ++v) {
    int lo = K.width * s, hi = 0;  // sub-pixel columns
    for (const DepthView* view : views)
      for (int j = 0; j < s; ++j) {
        const Eigen::Vector2i& span = view->hit_span[static_cast<size_t>(s * v + j)];
        if (span.x() >= span.y()) continue;
        lo = std::min(lo, span.x());
        hi = std::max(hi, span.y());
      }
    // Output column u holds sub-columns s u .. s u + s - 1.
    reach[static_cast<size_t>(v)] =
        lo < hi ? Eigen::Vector2i(lo / s, (hi + s - 1) / s) : Eigen::Vector2i(0, 0);
  }
  return reach;
}

}  // namespace

std::vector<float> SimulateTof(const TofParams& p, const CameraIntrinsics& K,
                               const SensorInputs& in, std::uint64_t seed) {
  const int s = in.supersample;
  const DepthView& mid = *in.exposure[in.exposure.size() / 2];
  const PixelRays sub_rays(mid.intrinsics), out_rays(K);
  const double phase_per_m = 4 * kPi * p.modulation_frequency_hz / kSpeedOfLight;
  const double half_wavelength = kSpeedOfLight / (2 * p.modulation_frequency_hz);
  const double unambiguous = kSpeedOfLight / (2 * p.unwrap_frequency_hz);
  const std::array<std::vector<size_t>, 4> buckets = BucketViews(in.exposure.size());
  const std::vector<float> bias =
      p.multipath_gain > 0 ? MultipathBias(p, mid, s, K) : std::vector<float>{};

  const std::vector<Eigen::Vector2i> reach = ReachedColumns(in.exposure, s, K);

  Rng axial(seed, Stream::kTofAxial);
  std::vector<float> out(static_cast<size_t>(K.width) * K.height, 0.0f);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const size_t i = static_cast<size_t>(v) * K.width + u;
      const double g = axial.Normal();  // drawn for every pixel: the stream stays the same
      if (u < reach[static_cast<size_t>(v)].x() || u >= reach[static_cast<size_t>(v)].y())
        continue;  // no return
      const Block block{s * u, s * v, s};
      // Steps 1-2: the phasor. A pixel whose sub-pixels are the same in every view (static) is
      // the phasor mean of one view; the general case goes through the four buckets.
      const Phasor ph = block.SameInAllViews(in.exposure)
                            ? block.Mean(*in.exposure[0], sub_rays, phase_per_m)
                            : block.Buckets(in.exposure, buckets, sub_rays, phase_per_m);
      if (!(ph.a_sum > 0)) continue;
      // Step 3: amplitude gates.
      if (ph.amplitude < p.min_amplitude || ph.a_sum / ph.samples > p.max_amplitude) continue;
      // Step 4: phase -> range, unwrapped with the coarse range.
      const double r_coarse = std::fmod(ph.ar_sum / ph.a_sum, unambiguous);
      double r =
          ph.r_wrapped + std::round((r_coarse - ph.r_wrapped) / half_wavelength) * half_wavelength;
      // Step 5: multipath and systematic error.
      if (!bias.empty()) r += bias[i];
      r += p.systematic_offset_m + p.systematic_scale * r;
      // Step 6: noise (sigma_z is axial, so it is added to z), range gating.
      const double ray_norm = out_rays.Ray(u, v).norm();
      double z = r / ray_norm;
      if (p.noise) {
        const double theta = std::acos(std::min(1.0, ph.acos_sum / ph.a_sum));
        z += TofSigma(p, z, r, theta, ph.amplitude) * g;
      }
      if (!(z > 0) || z < p.min_range_m || z > p.max_range_m) continue;
      out[i] = static_cast<float>(z);
    }
  if (p.flying_pixel_filter) FlyingPixelFilter(out, K.width, K.height, p);
  return out;
}

}  // namespace armsight::sim::detail
