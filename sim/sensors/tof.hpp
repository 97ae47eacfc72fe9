#pragma once
/// @file Internals of the time-of-flight model (the public entry is SimulateDepth in
/// sensor_model.hpp): the phasor pipeline, multipath, the flying-pixel filter.

#include "sim/sensors/sensor_model.hpp"
#include "sim/sensors/sensor_noise_util.hpp"

#include <cstdint>
#include <vector>

namespace armsight::sim::detail {

/// Speed of light, m/s.
constexpr double kSpeedOfLight = 299792458.0;

/// One sub-pixel sample of a ToF view: amplitude a = albedo cos(theta) / r^2 and range r along
/// the ray (a = 0: nothing hit, no return). Both ToF paths read their views through it.
struct Sample {
  double a = 0, r = 0, cos_theta = 0;
};

inline Sample Take(const DepthView& view, const PixelRays& rays, int U, int V) {
  const size_t idx = view.Index(U, V);
  const double z = view.depth[idx];
  if (!(z > 0)) return {};  // nothing hit: no light returns
  const Eigen::Vector3d ray = rays.Ray(U, V);
  const double ray_norm = ray.norm();
  const double r = z * ray_norm;
  const double cos_theta = IncidenceCos(view.normal[idx], ray, ray_norm);
  return {view.albedo[idx] * cos_theta / (r * r), r, cos_theta};
}

/// Whether views a and b saw the same at the s x s sub-pixels from (U0, V0): depth and albedo.
inline bool SameBlock(const DepthView& a, const DepthView& b, int U0, int V0, int s) {
  for (int j = 0; j < s; ++j)
    for (int i = 0; i < s; ++i) {
      const size_t idx = a.Index(U0 + i, V0 + j);
      if (a.depth[idx] != b.depth[idx] || a.albedo[idx] != b.albedo[idx]) return false;
    }
  return true;
}

/// The ToF pipeline (tof.cpp). Inputs already checked.
std::vector<float> SimulateTof(const TofParams& p, const CameraIntrinsics& K,
                               const SensorInputs& in, std::uint64_t seed);

/// Single-bounce multipath range bias per output pixel (m, >= 0 for small extra paths), from the
/// view's centre sub-pixels (tof_multipath.cpp).
std::vector<float> MultipathBias(const TofParams& p, const DepthView& view, int supersample,
                                 const CameraIntrinsics& K);

/// libfreenect2's edge-aware flying-pixel test on a depth image (0 = invalid), in place
/// (tof_flying_pixel_filter.cpp).
void FlyingPixelFilter(std::vector<float>& depth, int width, int height, const TofParams& p);

}  // namespace armsight::sim::detail
