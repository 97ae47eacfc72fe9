/// @file The infrared image an imager of an active-stereo or structured-light camera records:
/// the irradiance of every dot projector of the rig on the surfaces it sees (each projector with
/// its own shadows), plus ambient light, integrated over the exposure, then read out with laser
/// speckle, shot and read noise, saturation and quantisation.
///
/// Radiometry (Lambertian surfaces): a projector of intensity J_j(direction) lights a point at
/// distance r_j, incidence theta_j, with E_j = J_j cos(theta_j) / r_j^2; the imager pixel that sees
/// the point collects a share of its radiance rho E / pi proportional to the exposure time,
/// independent of the viewing angle (the pixel's footprint grows as its foreshortening
/// shrinks it). With J_j = P_j pattern_j (P_j = emitter_e_per_ms, the electrons a white surface
/// facing it at 1 m returns per ms at a dot's peak) the pixel collects
///     e = rho t (sum_j P_j pattern_j(x_j) cos(theta_j) / r_j^2 + A)                         (1)
/// with A = ambient_e_per_ms and t the exposure in ms.

#include "sim/sensors/physical.hpp"
#include "sim/sensors/structured_light.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::sim::detail {

namespace {

/// One structured-light emitter, ready for the inner loop.
struct Emitter {
  const DepthView* view;
  std::shared_ptr<const DotPattern> pattern;
  Eigen::Isometry3d T_emitter_world;
  Eigen::Vector3d position_world;
  double power;  ///< P_j t: electrons at a dot's peak, albedo 1, 1 m, over the whole exposure
};

/// (1) without rho and A: the dots' light on the point p (world) of normal n (world).
double Dots(const std::vector<Emitter>& emitters, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
            double tolerance) {
  double e = 0;
  for (const Emitter& em : emitters) {
    const Eigen::Vector3d q = em.T_emitter_world * p;  // emitter frame
    if (!(q.z() > 0)) continue;
    const CameraIntrinsics& K = em.pattern->K;
    const double x = K.fx * q.x() / q.z() + K.cx, y = K.fy * q.y() / q.z() + K.cy;
    const float w = em.pattern->At(x, y);
    if (!(w > 0)) continue;
    if (SeenFrom(*em.view, q, tolerance) != ProjectorSight::kLit) continue;  // its shadow
    const Eigen::Vector3d to_emitter = em.position_world - p;
    const double r2 = to_emitter.squaredNorm();
    const double cos_theta = n.dot(to_emitter) / std::sqrt(r2);
    if (!(cos_theta > 0)) continue;
    e += em.power * w * cos_theta / r2;
  }
  return e;
}

/// Whether pixel i is the same surface in every view (nothing moved there).
bool Static(const std::vector<const DepthView*>& views, size_t i) {
  for (size_t k = 1; k < views.size(); ++k)
    if (views[k]->depth[i] != views[0]->depth[i] || views[k]->label[i] != views[0]->label[i])
      return false;
  return true;
}

}  // namespace

IrLight IrIrradiance(const std::vector<const DepthView*>& views,
                     const std::vector<EmitterLight>& emitters, const PhysicalParams& imager,
                     double exposure_s, double shadow_tolerance_m) {
  const DepthView& first = *views[0];
  const size_t n = first.depth.size();
  const double t_ms = exposure_s * 1e3;
  std::vector<Emitter> dots;
  for (const EmitterLight& e : emitters) {
    if (e.type != SensorType::kStructuredLight || e.view == nullptr || e.params == nullptr)
      continue;
    dots.push_back({e.view, PatternFor(*e.params, e.view->intrinsics),
                    e.view->T_world_camera.inverse(), e.view->T_world_camera.translation(),
                    e.params->emitter_e_per_ms * t_ms});
  }
  IrLight light;
  light.emitted.assign(n, 0.0f);
  light.ambient.assign(n, 0.0f);
  const PixelRays rays(first.intrinsics);
  const double ambient = imager.ambient_e_per_ms * t_ms;
  const double share = 1.0 / static_cast<double>(views.size());
  const int W = first.width();
  for (size_t i = 0; i < n; ++i) {
    const int u = static_cast<int>(i % W), v = static_cast<int>(i / W);
    const bool still = Static(views, i);
    const size_t count = still ? 1 : views.size();
    double emitted = 0, amb = 0;
    for (size_t k = 0; k < count; ++k) {
      const DepthView& view = *views[k];
      const double z = view.depth[i];
      if (!(z > 0)) continue;  // nothing there: no light comes back (a far background is dark)
      const Eigen::Vector3d p = view.T_world_camera * (rays.Ray(u, v) * z);
      const Eigen::Vector3d normal = view.T_world_camera.linear() * view.normal[i].cast<double>();
      const double rho = view.albedo[i];
      emitted += rho * Dots(dots, p, normal, shadow_tolerance_m);
      amb += rho * ambient;
    }
    const double w = still ? 1.0 : share;  // sub-exposures share the exposure: motion blur
    light.emitted[i] = static_cast<float>(emitted * w);
    light.ambient[i] = static_cast<float>(amb * w);
  }
  return light;
}

std::vector<std::uint16_t> IrReadout(const IrLight& light, const PhysicalParams& p, Rng* rng) {
  const size_t n = light.emitted.size();
  const double max_code = std::ldexp(1.0, p.bits) - 1;
  const double full = p.full_well_e;
  const double gain = max_code / full;  // DN per electron
  const double read2 = p.read_noise_e * p.read_noise_e;
  const double k = p.speckle_shape;
  // Gamma(k, 1/k) by the Wilson-Hilferty cube of a normal: X/k with X ~ Gamma(k, 1) is
  // approximately (1 - 1/(9k) + z / sqrt(9k))^3 (within 1 % in its moments for k >= 1).
  const double a = k > 0 ? 1.0 - 1.0 / (9 * k) : 1.0, b = k > 0 ? 1.0 / std::sqrt(9 * k) : 0.0;
  const float* emitted = light.emitted.data();
  const float* ambient = light.ambient.data();
  std::vector<std::uint16_t> image(n);
  std::uint16_t* out = image.data();
  for (size_t i = 0; i < n; ++i) {
    if (rng == nullptr) {
      const double e = std::clamp<double>(emitted[i] + ambient[i], 0, full);
      out[i] = static_cast<std::uint16_t>(e * gain + 0.5);
      continue;
    }
    // Both drawn for every pixel (TableNormal: the fast table normal of the physical path).
    const double z_speckle = TableNormal::From(rng->Next()),
                 z_noise = TableNormal::From(rng->Next());
    double e = ambient[i];
    if (k > 0 && emitted[i] > 0) {
      const double c = std::max(0.0, a + b * z_speckle);
      e += emitted[i] * (c * c * c);
    } else {
      e += emitted[i];
    }
    e += std::sqrt(e + read2) * z_noise;  // shot (Poisson ~ Gaussian) and read noise
    e = std::clamp(e, 0.0, full);
    out[i] = static_cast<std::uint16_t>(e * gain + 0.5);  // e >= 0: rounds half up
  }
  return image;
}

}  // namespace armsight::sim::detail
