#pragma once
/// @file Internals of the physical sensor path (the public entry is SimulateSensor in
/// sensor_model.hpp; parameters in physical_params.hpp): the dot pattern, the infrared images,
/// the matchers, the two pipelines.

#include "sim/sensors/sensor_model.hpp"
#include "sim/sensors/sensor_noise_util.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace armsight::sim::detail {

/// An emitter's dot pattern, drawn in its pinhole K (EmitterIntrinsics): `dots` Gaussian dots of
/// peak 1 at positions uniform over the image (ir_pattern.cpp).
struct DotPattern {
  CameraIntrinsics K;
  std::vector<float> image;  ///< row-major, K.width x K.height
  /// Bilinear sample at image coordinates (x, y); 0 outside.
  float At(double x, double y) const;
};
/// The pattern of `p` in K, built once per (pattern, K) and shared (thread-safe).
std::shared_ptr<const DotPattern> PatternFor(const PhysicalParams& p, const CameraIntrinsics& K);

/// The light one imager collects over its exposure, in electrons per pixel (ir_image.cpp):
/// from the emitters' dots, and from ambient light.
struct IrLight {
  std::vector<float> emitted, ambient;
};

/// Irradiance from every structured-light emitter of `emitters` at each pixel of the views (the
/// imager's sub-exposures, in time order, averaged: motion blur), times albedo: E = sum_j
/// P_j pattern_j cos(theta_j) / r_j^2 where emitter j's view sees the point (its shadows), plus
/// ambient. `exposure_s` of the whole exposure.
IrLight IrIrradiance(const std::vector<const DepthView*>& views,
                     const std::vector<EmitterLight>& emitters, const PhysicalParams& imager,
                     double exposure_s, double shadow_tolerance_m);

/// The image the imager reads out (ir_image.cpp): the emitted light times laser speckle
/// Gamma(k, 1/k), plus ambient, plus shot and read noise (Gaussian, variance e + read^2),
/// clipped at the full well, times the gain 2^bits - 1 per full well, rounded. `rng` null: no
/// speckle and no noise (a stored reference image, averaged over many frames).
std::vector<std::uint16_t> IrReadout(const IrLight& light, const PhysicalParams& p, Rng* rng);

/// What the matcher needs beyond the images (physical_params.hpp's matcher block).
struct MatchOptions {
  int census_window = 7, aggregation_window = 7, disparities = 64, min_disparity = 0;
  double uniqueness = 0.05, left_right_tolerance = 1.0;
  /// Texture gate: the window's standard deviation over its shot and read noise, in DN.
  double min_texture_sigmas = 3.0, dn_per_e = 1.0, read_noise_e = 5.0;
};

/// Disparity d of each left pixel (the right image's match at u - d), px; NaN = no match
/// (census_matcher.cpp / sgbm_matcher.cpp).
std::vector<float> MatchCensus(const std::vector<std::uint16_t>& left,
                               const std::vector<std::uint16_t>& right, int width, int height,
                               const MatchOptions& o);
std::vector<float> MatchSgbm(const std::vector<std::uint16_t>& left,
                             const std::vector<std::uint16_t>& right, int width, int height,
                             const MatchOptions& o, int bits);

/// The two pipelines (physical_stereo.cpp, physical_tof.cpp). Inputs already checked.
SensorOutput SimulatePhysicalStereo(const SensorModel& model, const CameraIntrinsics& K,
                                    const SensorInputs& in, std::uint64_t seed);
SensorOutput SimulatePhysicalTof(const SensorModel& model, const CameraIntrinsics& K,
                                 const SensorInputs& in, std::uint64_t seed);

}  // namespace armsight::sim::detail
