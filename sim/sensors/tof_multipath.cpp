/// @file Single-bounce multipath for ToF, in the spirit of reflective shadow maps (the camera and
/// its illumination are co-located, so the camera view is the light's view): every surface
/// patch Q the camera sees near a point P re-emits light towards P, which reaches the camera on a
/// longer path and biases P's phase. docs/sensors.md: "multipath: RSM single bounce (no
/// magnitude)" — the magnitude here follows from radiometry, scaled by multipath_gain.
///
/// Derivation (Lambertian surfaces, point source of intensity J at the camera):
///   direct irradiance at P        E_P = J cos(theta_P) / r_P^2
///   patch Q of area dA_Q, lit with E_Q = J cos(theta_Q) / r_Q^2, has radiance albedo_Q E_Q / pi
///   and adds at P                 dE = albedo_Q E_Q cos_Q' cos_P' dA_Q / (pi |PQ|^2),
///   where cos_P', cos_Q' are the angles between the normals and the segment PQ. The camera
///   pixel's solid angle Omega_Q covers dA_Q = Omega_Q r_Q^2 / cos(theta_Q), so relative to the
///   direct light:   w_Q = albedo_Q cos_P' cos_Q' Omega_Q r_P^2 / (pi |PQ|^2 cos(theta_P)).
///   Both paths then leave P towards the camera alike. The indirect path is longer by
///   r_Q + |PQ| - r_P (round trip compared with 2 r_P), i.e. it reads as range
///   r_P + (r_Q + |PQ| - r_P) / 2. The pixel sees the phasor sum
///       1 + gain * sum_Q w_Q exp(i 4 pi f (r_Q + |PQ| - r_P) / (2c)),
///   and the bias is its phase / (4 pi f / c): positive for extra paths below a quarter
///   wavelength. On an open plane no patch faces P (cos_P' = 0), so the bias is 0; in a concave
///   corner the facing wall adds a positive bias.
/// Occlusion between P and Q is ignored (as in RSM); Q runs over a window of the image
/// (multipath_window_px, every multipath_stride_px-th pixel, each standing for stride^2 pixels).

#include "sim/sensors/tof.hpp"

#include "sim/sensors/sensor_noise_util.hpp"

#include <cmath>
#include <complex>

namespace armsight::sim::detail {

std::vector<float> MultipathBias(const TofParams& p, const DepthView& view, int s,
                                 const CameraIntrinsics& K) {
  constexpr double kPi = 3.14159265358979323846;
  const int W = K.width, H = K.height;
  const size_t n = static_cast<size_t>(W) * H;
  const PixelRays sub_rays(view.intrinsics), out_rays(K);
  // Geometry of each output pixel (its centre sub-pixel), structure-of-arrays for the inner
  // loop: point P, normal N (0 where nothing was hit, so every pair test fails there),
  // c = N.P, albedo, range |P| and solid angle Omega.
  std::vector<float> px(n, 0), py(n, 0), pz(n, 0), nx(n, 0), ny(n, 0), nz(n, 0), c(n, 0);
  std::vector<float> albedo(n, 0), range(n, 0), omega(n, 0);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const int U = s * u + s / 2, V = s * v + s / 2;
      const size_t idx = view.Index(U, V);
      const double z = view.depth[idx];
      if (!(z > 0)) continue;
      const Eigen::Vector3d P = sub_rays.Ray(U, V) * z;
      const Eigen::Vector3f& N = view.normal[idx];
      px[i] = static_cast<float>(P.x()), py[i] = static_cast<float>(P.y()),
      pz[i] = static_cast<float>(P.z());
      nx[i] = N.x(), ny[i] = N.y(), nz[i] = N.z();
      c[i] = static_cast<float>(N.cast<double>().dot(P));
      albedo[i] = view.albedo[idx];
      range[i] = static_cast<float>(P.norm());
      const double ray_norm = out_rays.Ray(u, v).norm();  // 1 / cos(off-axis angle)
      omega[i] = static_cast<float>(
          1.0 / (K.fx * K.fy * ray_norm * ray_norm * ray_norm));  // cos^3 / (fx fy)
    }

  const double phase_per_m = 4 * kPi * p.modulation_frequency_hz / kSpeedOfLight;
  const int R = p.multipath_window_px, step = p.multipath_stride_px;
  const int steps = 2 * (R / step);  // dx, dy = -R' .. R' in steps, R' = step * floor(R / step)
  const int Rs = step * (R / step);
  const double patch = static_cast<double>(step) * step;
  std::vector<float> bias(n, 0.0f);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      if (!(range[i] > 0)) continue;
      const float Px = px[i], Py = py[i], Pz = pz[i], Nx = nx[i], Ny = ny[i], Nz = nz[i], ci = c[i];
      const double rp = range[i];
      const double cos_p = std::max(1e-3, -static_cast<double>(ci) / rp);
      // Window samples inside the image: k0..k1 with x = u - Rs + k step.
      const int kx0 = std::max(0, (Rs - u + step - 1) / step),
                kx1 = std::min(steps, (W - 1 - u + Rs) / step);
      const int ky0 = std::max(0, (Rs - v + step - 1) / step),
                ky1 = std::min(steps, (H - 1 - v + Rs) / step);
      std::complex<double> sum(1.0, 0.0);
      for (int ky = ky0; ky <= ky1; ++ky) {
        const size_t row = static_cast<size_t>(v - Rs + ky * step) * W;
        for (int kx = kx0; kx <= kx1; ++kx) {
          const size_t j = row + (u - Rs + kx * step);
          // Facing each other: N_P.(Q - P) > 0 and N_Q.(P - Q) > 0. Decided before any square
          // root: on planes and convex surfaces, the common case, every pair fails here.
          const float sp = Nx * px[j] + Ny * py[j] + Nz * pz[j] - ci;
          const float sq = nx[j] * Px + ny[j] * Py + nz[j] * Pz - c[j];
          if (!(sp > 0 && sq > 0) || j == i) continue;
          const double Dx = px[j] - Px, Dy = py[j] - Py, Dz = pz[j] - Pz;
          const double d2 = Dx * Dx + Dy * Dy + Dz * Dz;
          if (static_cast<double>(sp) * sp <= 1e-8 * d2 ||
              static_cast<double>(sq) * sq <= 1e-8 * d2)
            continue;  // cos <= 1e-4: float noise on a plane
          const double d = std::sqrt(d2);
          const double cp = sp / d, cq = sq / d;
          const double w = p.multipath_gain * albedo[j] * cp * cq * omega[j] * patch * rp * rp /
                           (kPi * d2 * cos_p);
          const double extra = 0.5 * (range[j] + d - rp);
          sum += std::polar(w, phase_per_m * extra);
        }
      }
      bias[i] = static_cast<float>(std::arg(sum) / phase_per_m);
    }
  return bias;
}

}  // namespace armsight::sim::detail
