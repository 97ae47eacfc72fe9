/// @file The structured-light / active-stereo pipeline. Per output pixel, in this order:
///   1. source sub-pixel: the centre sub-pixel, shifted by Nguyen lateral noise when enabled;
///   2. per exposure sub-view: its depth z_k, invalid where the projector (second imager) view of
///      the same sub-time cannot see the point (shadows); disparity d_k = f B / z_k;
///   3. motion: d = mean(d_k) when every sub-view is valid and max - min <= tolerance, else
///      invalid (the matcher cannot lock onto a pattern smeared across surfaces);
///   4. edge-window dropout on that (exact) disparity image (structured_light_dropout.cpp);
///   5. random dropout: oblique surfaces, dark surfaces, other projectors' interference;
///   6. axial noise in the disparity domain, then sub-pixel quantisation, then z = f B / d_q and
///      the disparity / range limits.
/// Each random effect draws from its own stream (sensor_noise_util.hpp), once per pixel whether
/// or not the pixel is still valid, so one effect's draws do not depend on another's settings.
/// The axial noise is independent per pixel (real block matching correlates it over the matching
/// window; not modelled).

#include "sim/sensors/structured_light.hpp"

#include "sim/sensors/sensor_noise_models.hpp"
#include "sim/sensors/sensor_noise_util.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armsight::sim::detail {

namespace {

/// The sub-pixel an output pixel reads from: its index in the exposure views and its column and
/// row (kept, so that its ray is looked up without dividing the index).
struct Source {
  size_t idx;
  int U, V;
};

/// Step 1: the sub-pixel each output pixel reads from (row-major in the exposure views).
std::vector<Source> SourceSubpixels(const StructuredLightParams& p, const CameraIntrinsics& K,
                                    const DepthView& mid, int s, const PixelRays& rays,
                                    std::uint64_t seed) {
  const int Ws = mid.width(), Hs = mid.height();
  Rng lateral(seed, Stream::kSlLateral);
  std::vector<Source> src(static_cast<size_t>(K.width) * K.height);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      int U = s * u + s / 2, V = s * v + s / 2;
      if (p.lateral_noise) {
        const double gu = lateral.Normal(), gv = lateral.Normal();
        const size_t c = mid.Index(U, V);
        const double theta =
            mid.depth[c] > 0 ? std::acos(IncidenceCos(mid.normal[c], rays.Ray(U, V))) : 0.0;
        const double sigma_px = NguyenLateralSigmaPx(p, theta) * p.noise_scale;  // output pixels
        U = std::clamp(U + static_cast<int>(std::lround(gu * sigma_px * s)), 0, Ws - 1);
        V = std::clamp(V + static_cast<int>(std::lround(gv * sigma_px * s)), 0, Hs - 1);
      }
      src[static_cast<size_t>(v) * K.width + u] = {mid.Index(U, V), U, V};
    }
  return src;
}

/// Steps 2-3: the exposure-combined disparity (0 = invalid).
std::vector<float> CombinedDisparity(const StructuredLightParams& p, const SensorInputs& in,
                                     const std::vector<Source>& src, const PixelRays& rays,
                                     double fB) {
  const size_t n = in.exposure.size();
  std::vector<Eigen::Isometry3d> T_projector_camera;
  if (p.shadows)
    for (size_t k = 0; k < n; ++k)
      T_projector_camera.push_back(in.projector[k]->T_world_camera.inverse() *
                                   in.exposure[k]->T_world_camera);

  std::vector<float> disparity(src.size(), 0.0f);
  for (size_t i = 0; i < src.size(); ++i) {
    const size_t idx = src[i].idx;
    const Eigen::Vector3d ray = rays.Ray(src[i].U, src[i].V);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
    bool ok = true;
    for (size_t k = 0; k < n && ok; ++k) {
      const double z = in.exposure[k]->depth[idx];
      if (!(z > 0)) {
        ok = false;
        break;
      }
      if (p.shadows) {
        const ProjectorSight sight =
            SeenFrom(*in.projector[k], T_projector_camera[k] * (ray * z), p.shadow_tolerance_m);
        ok = sight == ProjectorSight::kLit ||
             (sight == ProjectorSight::kOutside && p.projector_wider_than_camera);
      }
      const double d = fB / z;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      sum += d;
    }
    if (ok && hi - lo <= p.motion_disparity_tolerance_px)
      disparity[i] = static_cast<float>(sum / n);
  }
  return disparity;
}

/// How many of the other cameras' projectors light the world point.
int OtherProjectorsLighting(const std::vector<const DepthView*>& others,
                            const std::vector<Eigen::Isometry3d>& T_other_world,
                            const Eigen::Vector3d& p_world, double tolerance) {
  int n = 0;
  for (size_t j = 0; j < others.size(); ++j)
    if (SeenFrom(*others[j], T_other_world[j] * p_world, tolerance) == ProjectorSight::kLit) ++n;
  return n;
}

}  // namespace

std::vector<float> SimulateStructuredLight(const StructuredLightParams& p,
                                           const CameraIntrinsics& K, const SensorInputs& in,
                                           std::uint64_t seed) {
  const int s = in.supersample;
  const DepthView& mid = *in.exposure[in.exposure.size() / 2];
  const PixelRays rays(mid.intrinsics);
  const double f = p.focal_px > 0 ? p.focal_px : K.fx;
  const double fB = f * p.baseline_m;  // d = f B / z

  const std::vector<Source> src = SourceSubpixels(p, K, mid, s, rays, seed);
  std::vector<float> disparity = CombinedDisparity(p, in, src, rays, fB);
  if (p.edge_dropout) EdgeDropout(disparity, K.width, K.height, p);

  std::vector<Eigen::Isometry3d> T_other_world;
  for (const DepthView* o : in.other_projectors)
    T_other_world.push_back(o->T_world_camera.inverse());

  Rng oblique(seed, Stream::kSlOblique), dark(seed, Stream::kSlAlbedo),
      interference(seed, Stream::kSlInterference), axial(seed, Stream::kSlAxial);
  const double q2_12 = p.subpixel_step_px * p.subpixel_step_px / 12.0;  // quantisation variance
  std::vector<float> out(src.size(), 0.0f);
  for (size_t i = 0; i < src.size(); ++i) {
    const double u_oblique = oblique.Uniform(), u_dark = dark.Uniform(),
                 u_interference = interference.Uniform(), g = axial.Normal();
    if (!(disparity[i] > 0)) continue;
    const size_t idx = src[i].idx;
    const Eigen::Vector3d ray = rays.Ray(src[i].U, src[i].V);
    const double theta = std::acos(IncidenceCos(mid.normal[idx], ray));

    // Step 5: random dropout.
    if (p.oblique_dropout && u_oblique < ObliqueDropProbability(p, theta)) continue;
    if (p.albedo_dropout && u_dark < AlbedoDropProbability(p, mid.albedo[idx])) continue;
    if (p.interference && !in.other_projectors.empty()) {
      const Eigen::Vector3d p_world =
          mid.T_world_camera * (ray * static_cast<double>(mid.depth[idx]));
      const int lit = OtherProjectorsLighting(in.other_projectors, T_other_world, p_world,
                                              p.shadow_tolerance_m);
      if (lit > 0 && u_interference < 1.0 - std::pow(1.0 - p.interference_drop_probability, lit))
        continue;
    }

    // Step 6: noise in disparity, quantisation, limits.
    double d = disparity[i];
    if (p.noise) {
      const double z = fB / d;
      double sigma_d =
          p.noise_model == StructuredLightNoise::kDisparity
              ? p.disparity_sigma_px
              : NguyenAxialSigma(p, z, theta) * fB / (z * z);  // sigma_d = sigma_z fB / z^2
      sigma_d *= p.noise_scale;
      // The published sigma is that of the quantised output: add sigma^2 - q^2/12 before
      // quantising (Sheppard's correction), so the reported depth has the published sigma.
      const double var = sigma_d * sigma_d - q2_12;
      if (var > 0) d += std::sqrt(var) * g;
    }
    if (p.subpixel_step_px > 0) d = std::round(d / p.subpixel_step_px) * p.subpixel_step_px;
    if (!(d > 0)) continue;
    if (p.max_disparity_px > 0 && d > p.max_disparity_px) continue;
    const double z = fB / d;
    if (z < p.min_range_m || z > p.max_range_m) continue;
    out[i] = static_cast<float>(z);
  }
  return out;
}

}  // namespace armsight::sim::detail
