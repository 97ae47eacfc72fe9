/// @file The physical path of AMCW time of flight (Kinect v2, Azure Kinect): the raw correlation
/// samples the device reads, and the depth it makes of them. Per output pixel:
///   1. the returned light of each sub-pixel sample (s x s per view): S_i = P t_c albedo
///      cos(theta) / r^2 electrons per capture (P = emitter_e_per_ms, t_c the capture time: the
///      phase capture time over 9 captures), arriving with phase phi_ik = 4 pi f_k r_i / c;
///   2. for each of the three frequencies f_k and phase steps theta_j = 0, 120, 240 deg (9
///      captures, in time order over the sub-views, so motion mixes them):
///          C_kj = sum_i S_i / s^2 + ambient + other cameras' light
///                 + m Re(Z_k exp(-i theta_j)),   Z_k = sum_i S_i exp(i phi_ik) / s^2        (1)
///      (m: demodulation contrast; sub-pixels straddling an edge mix their phasors: flying
///      pixels); single-bounce multipath turns Z_k by its phase (tof_multipath.cpp, at f_k);
///   3. shot and read noise on every sample, N(0, C_kj + read^2); a sample beyond the full
///      well saturates the pixel (invalid);
///   4. demodulation: sum_j C_kj exp(i theta_j) = (3/2) m Z_k, so phase phi_k and amplitude;
///      the phase noise sigma_phi_k = sqrt(mean_j C_kj + read^2) / (A_k sqrt(3/2));
///   5. unwrapping: each candidate wrap count of the lowest frequency, the other frequencies'
///      wraps rounded to the running estimate, the candidate with the least weighted spread
///      wins; a pixel whose frequencies then disagree by more than tof_unwrap_max_sigmas of
///      their noise is invalid. At low amplitude the noise picks a wrong count (a range error of
///      a wavelength) or the check rejects the pixel: the device's failures at range;
///   6. range = the frequencies' weighted mean (1 / sigma^2), + systematic error; amplitude gate
///      (TofParams::min_amplitude, relative to a white surface at 1 m), range gating on z;
///      the flying-pixel filter (tof_flying_pixel_filter.cpp).
/// Other ToF cameras' illumination reaches this one's pixels as light of another modulation (or
/// phase): it integrates to a constant in every sample, adding shot noise but no phase.

#include "sim/sensors/physical.hpp"
#include "sim/sensors/structured_light.hpp"
#include "sim/sensors/tof.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numeric>

namespace armsight::sim::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSteps = 3;  // phase steps per frequency
constexpr int kCaptures = 3 * kSteps;

/// One other ToF camera whose light reaches the scene.
struct OtherLight {
  const DepthView* view;
  Eigen::Isometry3d T_other_world;
  Eigen::Vector3d position_world;
  double power;  ///< electrons per capture at albedo 1, 1 m
};

/// What one view's s x s sub-pixels of an output pixel return: DC electrons and Z_k per frequency.
struct Return {
  double dc = 0, other_dc = 0;
  std::array<std::complex<double>, 3> z{};
  double a_sum = 0, acos_sum = 0;  ///< albedo cos / r^2 over the samples, and times cos theta
};

Return Gather(const DepthView& view, const PixelRays& rays, int U0, int V0, int s,
              const std::array<double, 3>& phase_per_m, double power,
              const std::vector<OtherLight>& others) {
  Return ret;
  const double share = 1.0 / (s * s);
  for (int j = 0; j < s; ++j)
    for (int i = 0; i < s; ++i) {
      const int U = U0 + i, V = V0 + j;
      const Sample x = Take(view, rays, U, V);
      if (!(x.a > 0)) continue;
      const double S = power * x.a * share;
      ret.dc += S;
      ret.a_sum += x.a * share;
      ret.acos_sum += x.a * share * x.cos_theta;
      for (int k = 0; k < 3; ++k) ret.z[k] += std::polar(S, phase_per_m[k] * x.r);
      if (others.empty()) continue;
      const size_t idx = view.Index(U, V);
      const Eigen::Vector3d p =
          view.T_world_camera * (rays.Ray(U, V) * static_cast<double>(view.depth[idx]));
      const Eigen::Vector3d n = view.T_world_camera.linear() * view.normal[idx].cast<double>();
      for (const OtherLight& o : others) {
        if (SeenFrom(*o.view, o.T_other_world * p, 0.01) != ProjectorSight::kLit) continue;
        const Eigen::Vector3d to = o.position_world - p;
        const double r2 = to.squaredNorm(), c = n.dot(to) / std::sqrt(r2);
        if (c > 0) ret.other_dc += o.power * view.albedo[idx] * c / r2 * share;
      }
    }
  return ret;
}

/// Greatest common divisor of the frequencies (to 1 kHz): the unambiguous range's frequency.
double CommonFrequency(const Eigen::Vector3d& f) {
  long g = 0;
  for (int k = 0; k < 3; ++k) g = std::gcd(g, std::lround(f[k] / 1e3));
  return std::max(1L, g) * 1e3;
}

struct Unwrapped {
  bool ok = false;
  double range = 0;
};

/// Step 5-6's unwrapping of the three wrapped ranges r_k (in [0, half wavelength h_k)) with
/// standard deviations sigma_k.
Unwrapped Unwrap(const std::array<double, 3>& r, const std::array<double, 3>& h,
                 const std::array<double, 3>& sigma, const std::array<int, 3>& order,
                 double unambiguous, double max_sigmas) {
  Unwrapped best;
  double best_chi2 = 1e300;
  const int k0 = order[0];
  const int wraps = static_cast<int>(std::ceil(unambiguous / h[k0] - 1e-9));
  for (int n0 = 0; n0 < wraps; ++n0) {
    std::array<double, 3> u{};
    u[k0] = r[k0] + n0 * h[k0];
    double wsum = 1 / (sigma[k0] * sigma[k0]), est = u[k0];
    double mean_num = est * wsum;
    for (int t = 1; t < 3; ++t) {
      const int k = order[t];
      u[k] = r[k] + std::round((est - r[k]) / h[k]) * h[k];
      const double w = 1 / (sigma[k] * sigma[k]);
      mean_num += w * u[k];
      wsum += w;
      est = mean_num / wsum;
    }
    double chi2 = 0;
    for (int k = 0; k < 3; ++k) chi2 += (u[k] - est) * (u[k] - est) / (sigma[k] * sigma[k]);
    if (chi2 < best_chi2) {
      best_chi2 = chi2;
      best.range = est;
      best.ok = true;
      for (int k = 0; k < 3; ++k)
        if (std::abs(u[k] - est) > max_sigmas * sigma[k]) best.ok = false;
    }
  }
  return best;
}

}  // namespace

// Long (over ~80 lines) on purpose: steps 1-6 per pixel share the pixel's samples; the pieces
// with their own meaning (gathering, unwrapping) are functions above.
SensorOutput SimulatePhysicalTof(const SensorModel& model, const CameraIntrinsics& K,
                                 const SensorInputs& in, std::uint64_t seed) {
  const TofParams& tp = model.tof;
  const PhysicalParams& p = model.physical;
  const int s = in.supersample;
  const size_t n_views = in.exposure.size();
  const DepthView& mid = *in.exposure[n_views / 2];
  const PixelRays sub_rays(mid.intrinsics), out_rays(K);
  const double capture_ms = tp.phase_capture_s * 1e3 / kCaptures;
  const double power = p.emitter_e_per_ms * capture_ms;
  const double ambient = p.ambient_e_per_ms * capture_ms;

  std::array<double, 3> phase_per_m{}, half_wave{};
  std::array<int, 3> order{0, 1, 2};
  for (int k = 0; k < 3; ++k) {
    phase_per_m[k] = 4 * kPi * p.tof_frequencies_hz[k] / kSpeedOfLight;
    half_wave[k] = kSpeedOfLight / (2 * p.tof_frequencies_hz[k]);
  }
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return p.tof_frequencies_hz[a] < p.tof_frequencies_hz[b]; });
  const double unambiguous = kSpeedOfLight / (2 * CommonFrequency(p.tof_frequencies_hz));
  // Multipath turns each frequency's phasor by its own phase: the bias at f_k, as a phase.
  std::array<std::vector<float>, 3> bias;
  if (tp.multipath_gain > 0)
    for (int k = 0; k < 3; ++k) {
      TofParams at_k = tp;
      at_k.modulation_frequency_hz = p.tof_frequencies_hz[k];
      bias[k] = MultipathBias(at_k, mid, s, K);
    }
  std::vector<OtherLight> others;
  for (const EmitterLight& e : in.emitters)
    if (e.type == SensorType::kTof && !e.own && e.view != nullptr && e.params != nullptr)
      others.push_back({e.view, e.view->T_world_camera.inverse(),
                        e.view->T_world_camera.translation(),
                        e.params->emitter_e_per_ms * capture_ms});
  // The view each capture reads: captures in time order over the sub-views.
  std::array<size_t, kCaptures> capture_view{};
  for (int c = 0; c < kCaptures; ++c)
    capture_view[c] = static_cast<size_t>(c) * n_views / kCaptures;

  const double read2 = p.read_noise_e * p.read_noise_e;
  const double m = p.tof_modulation_contrast;
  const double dn_per_e = (std::ldexp(1.0, p.bits) - 1) / p.full_well_e;
  const int middle = order[1];
  Rng noise(seed, Stream::kTofSamples);
  SensorOutput out;
  out.depth.assign(static_cast<size_t>(K.width) * K.height, 0.0f);
  out.ir.assign(out.depth.size(), 0);
  std::vector<Return> per_view(n_views);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const size_t i = static_cast<size_t>(v) * K.width + u;
      std::array<double, kCaptures> g;
      for (double& x : g) x = noise.Normal();  // drawn for every pixel: the stream stays put
      // Step 1: the returns of every view this pixel's captures read.
      bool any = false;
      for (size_t k = 0; k < n_views; ++k) {
        // A view that saw the same as the first here (nothing moved) returns the same.
        per_view[k] =
            k > 0 && SameBlock(*in.exposure[0], *in.exposure[k], s * u, s * v, s)
                ? per_view[0]
                : Gather(*in.exposure[k], sub_rays, s * u, s * v, s, phase_per_m, power, others);
        any = any || per_view[k].dc > 0;
      }
      if (!any) continue;
      // Steps 2-4.
      std::array<double, 3> wrapped{}, sigma{}, amplitude{};
      bool saturated = false;
      for (int k = 0; k < 3; ++k) {
        std::complex<double> sum = 0;
        double mean = 0;
        for (int j = 0; j < kSteps; ++j) {
          const int c = kSteps * k + j;
          const Return& ret = per_view[capture_view[c]];
          std::complex<double> z = ret.z[k];
          if (!bias[k].empty()) z *= std::polar(1.0, phase_per_m[k] * bias[k][i]);
          const double theta = 2 * kPi * j / kSteps;
          double C = ret.dc + ret.other_dc + ambient + m * std::real(z * std::polar(1.0, -theta));
          C += std::sqrt(std::max(0.0, C) + read2) * g[c];
          if (C > p.full_well_e) saturated = true;
          sum += C * std::polar(1.0, theta);
          mean += C / kSteps;
        }
        amplitude[k] = std::abs(sum) / 1.5;  // = m |Z_k| without noise
        double phi = std::arg(sum);
        if (phi < 0) phi += 2 * kPi;
        wrapped[k] = phi / phase_per_m[k];
        const double sigma_phi = std::sqrt(std::max(0.0, mean) + read2) /
                                 (std::max(amplitude[k], 1e-9) * std::sqrt(1.5));
        sigma[k] = sigma_phi / phase_per_m[k];
      }
      out.ir[i] = static_cast<std::uint16_t>(
          std::lround(std::clamp(amplitude[middle] * dn_per_e, 0.0, std::ldexp(1.0, p.bits) - 1)));
      if (saturated) continue;
      // Amplitude gate, relative to a white surface facing the camera at 1 m.
      if (amplitude[middle] / (m * power) < tp.min_amplitude) continue;
      // Steps 5-6.
      const Unwrapped uw =
          Unwrap(wrapped, half_wave, sigma, order, unambiguous, p.tof_unwrap_max_sigmas);
      if (!uw.ok) continue;
      double r = uw.range;
      r += tp.systematic_offset_m + tp.systematic_scale * r;
      const double z = r / out_rays.Ray(u, v).norm();
      if (!(z > 0) || z < tp.min_range_m || z > tp.max_range_m) continue;
      out.depth[i] = static_cast<float>(z);
    }
  if (tp.flying_pixel_filter) FlyingPixelFilter(out.depth, K.width, K.height, tp);
  return out;
}

}  // namespace armsight::sim::detail
