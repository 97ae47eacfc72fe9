/// @file The physical path of active stereo (R200, D4xx: two imagers) and structured light
/// (Kinect v1: one imager and a stored reference image of the pattern):
///   1. the left infrared image: every dot projector's light on what the left imager sees, over
///      its sub-exposures (ir_image.cpp), read out with speckle, shot and read noise;
///   2. the right image likewise from the second imager's views; or, for structured light, the
///      reference image: the pattern on a plane facing the camera at reference_distance_m,
///      noise-free (the device stores an average);
///   3. matching (census or SGBM): disparity d, the right (reference) image's match at u - d;
///   4. depth: active stereo z = f B / d; structured light, where d is the shift from the
///      reference, z = f B / (d + f B / z_ref) (B = the emitter's x offset); the disparity is
///      quantised to the device's subpixel step first, and the range limits apply.

#include "sim/sensors/physical.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armsight::sim::detail {

namespace {

/// The reference image's light: a plane at z_ref facing the camera, albedo 1, lit by the own
/// emitter only (the device's calibration, made alone).
IrLight ReferenceLight(const PhysicalParams& p, const CameraIntrinsics& K, const DepthView& own,
                       double exposure_s, double z_ref) {
  DepthView plane;
  plane.Resize(K);
  plane.T_world_camera = own.T_world_camera * Eigen::Translation3d(-p.emitter_position_m);
  std::fill(plane.depth.begin(), plane.depth.end(), static_cast<float>(z_ref));
  std::fill(plane.normal.begin(), plane.normal.end(), Eigen::Vector3f(0, 0, -1));
  std::fill(plane.albedo.begin(), plane.albedo.end(), 1.0f);
  std::fill(plane.label.begin(), plane.label.end(), std::uint16_t{1});
  // The emitter's view of that plane: depth z_ref - z_emitter everywhere (same orientation).
  DepthView emitter_view;
  emitter_view.Resize(own.intrinsics);
  emitter_view.T_world_camera = own.T_world_camera;
  std::fill(emitter_view.depth.begin(), emitter_view.depth.end(),
            static_cast<float>(z_ref - p.emitter_position_m.z()));
  EmitterLight light{&emitter_view, &p, SensorType::kStructuredLight, true};
  return IrIrradiance({&plane}, {light}, p, exposure_s, 0.01);
}

}  // namespace

SensorOutput SimulatePhysicalStereo(const SensorModel& model, const CameraIntrinsics& K,
                                    const SensorInputs& in, std::uint64_t seed) {
  const PhysicalParams& p = model.physical;
  const StructuredLightParams& sl = model.structured_light;
  const double f = sl.focal_px > 0 ? sl.focal_px : K.fx;
  const bool reference = p.reference_distance_m > 0;

  SensorOutput out;
  Rng left_rng(seed, Stream::kIrLeft);
  out.ir = IrReadout(IrIrradiance(in.exposure, in.emitters, p, sl.exposure_s, sl.shadow_tolerance_m),
                     p, &left_rng);
  std::vector<std::uint16_t> right;
  if (reference) {
    const DepthView* own = nullptr;
    for (const EmitterLight& e : in.emitters)
      if (e.own) own = e.view;
    if (own == nullptr)
      throw std::invalid_argument(
          "SimulateSensor: inputs.emitters: expected the camera's own emitter view for "
          "physical.reference_distance_m > 0, got none");
    right = IrReadout(ReferenceLight(p, K, *own, sl.exposure_s, p.reference_distance_m), p,
                      nullptr);
  } else {
    Rng right_rng(seed, Stream::kIrRight);
    right = IrReadout(IrIrradiance(in.projector, in.emitters, p, sl.exposure_s, sl.shadow_tolerance_m),
                      p, &right_rng);
  }

  MatchOptions o;
  o.census_window = p.census_window_px;
  o.aggregation_window = p.aggregation_window_px;
  o.disparities = p.disparities;
  o.min_disparity = p.min_disparity_px;
  o.uniqueness = p.uniqueness;
  o.left_right_tolerance = reference ? -1.0 : p.left_right_tolerance_px;
  o.min_texture_sigmas = p.min_texture_sigmas;
  o.dn_per_e = (std::ldexp(1.0, p.bits) - 1) / p.full_well_e;
  o.read_noise_e = p.read_noise_e;
  const std::vector<float> d = p.matcher == PhysicalMatcher::kSgbm
                                   ? MatchSgbm(out.ir, right, K.width, K.height, o, p.bits)
                                   : MatchCensus(out.ir, right, K.width, K.height, o);

  const double B = reference ? p.emitter_position_m.x() : sl.baseline_m;
  const double fB = f * B;
  const double offset = reference ? fB / p.reference_distance_m : 0.0;
  out.depth.assign(d.size(), 0.0f);
  for (size_t i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i])) continue;
    double q = d[i];
    if (sl.subpixel_step_px > 0) q = std::round(q / sl.subpixel_step_px) * sl.subpixel_step_px;
    const double disparity = q + offset;  // f B / z
    if (!(disparity > 0)) continue;
    if (!reference && sl.max_disparity_px > 0 && disparity > sl.max_disparity_px) continue;
    const double z = fB / disparity;
    if (z < sl.min_range_m || z > sl.max_range_m) continue;
    out.depth[i] = static_cast<float>(z);
  }
  return out;
}

}  // namespace armsight::sim::detail
