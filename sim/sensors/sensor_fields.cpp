#include "sim/sensors/sensor_fields.hpp"

namespace armsight::sim {

using config::Range;

const std::vector<config::Field<StructuredLightParams>>& StructuredLightFields() {
  using P = StructuredLightParams;
  const Range any = Range::Finite(), non_negative = Range::AtLeast(0), positive = Range::Above(0);
  static const std::vector<config::Field<P>> fields = {
      config::Number("baseline_m", &P::baseline_m, positive),
      config::Number("focal_px", &P::focal_px, non_negative),
      config::Flag("noise", &P::noise),
      config::Number("noise_scale", &P::noise_scale, non_negative),
      config::Number("disparity_sigma_px", &P::disparity_sigma_px, non_negative),
      config::Number("nguyen_a_m", &P::nguyen_a_m, non_negative),
      config::Number("nguyen_b_per_m", &P::nguyen_b_per_m, non_negative),
      config::Number("nguyen_z0_m", &P::nguyen_z0_m, any),
      config::Number("nguyen_angle_m", &P::nguyen_angle_m, non_negative),
      config::Number("subpixel_step_px", &P::subpixel_step_px, non_negative),
      config::Flag("lateral_noise", &P::lateral_noise),
      config::Number("nguyen_lateral_px", &P::nguyen_lateral_px, non_negative),
      config::Number("nguyen_lateral_angle_px", &P::nguyen_lateral_angle_px, non_negative),
      config::Number("max_disparity_px", &P::max_disparity_px, non_negative),
      config::Number("min_range_m", &P::min_range_m, non_negative),
      config::Number("max_range_m", &P::max_range_m, non_negative),
      config::Flag("shadows", &P::shadows),
      config::Number("shadow_tolerance_m", &P::shadow_tolerance_m, positive),
      config::Flag("projector_wider_than_camera", &P::projector_wider_than_camera),
      config::Flag("edge_dropout", &P::edge_dropout),
      config::Integer("edge_window_px", &P::edge_window_px, Range::Closed(3, 255)),
      config::Number("edge_valid_fraction", &P::edge_valid_fraction, Range::OpenClosed(0, 1)),
      config::Number("edge_inlier_px", &P::edge_inlier_px, positive),
      config::Number("edge_distance_weight", &P::edge_distance_weight, positive),
      config::Flag("oblique_dropout", &P::oblique_dropout),
      config::Angle("oblique_start_deg", &P::oblique_start_rad, Range::Closed(0, 90)),
      config::Angle("oblique_full_deg", &P::oblique_full_rad, Range::Closed(0, 90)),
      config::Flag("albedo_dropout", &P::albedo_dropout),
      config::Number("albedo_full_drop", &P::albedo_full_drop, Range::Closed(0, 1)),
      config::Number("albedo_no_drop", &P::albedo_no_drop, Range::Closed(0, 1)),
      config::Flag("interference", &P::interference),
      config::Number("interference_drop_probability", &P::interference_drop_probability,
                     Range::Closed(0, 1)),
      config::Integer("exposure_samples", &P::exposure_samples, Range::Closed(1, 64)),
      config::Number("exposure_s", &P::exposure_s, non_negative),
      config::Number("motion_disparity_tolerance_px", &P::motion_disparity_tolerance_px,
                     non_negative),
  };
  return fields;
}

const std::vector<config::Field<TofParams>>& TofFields() {
  using P = TofParams;
  const Range any = Range::Finite(), non_negative = Range::AtLeast(0), positive = Range::Above(0);
  static const std::vector<config::Field<P>> fields = {
      config::Number("modulation_frequency_hz", &P::modulation_frequency_hz, positive),
      config::Number("unwrap_frequency_hz", &P::unwrap_frequency_hz, positive),
      config::Integer("supersample", &P::supersample, Range::Closed(1, 16)),
      config::Integer("exposure_samples", &P::exposure_samples, Range::Closed(1, 64)),
      config::Number("phase_capture_s", &P::phase_capture_s, non_negative),
      config::Number("min_amplitude", &P::min_amplitude, non_negative),
      config::Number("max_amplitude", &P::max_amplitude, non_negative),
      config::Flag("noise", &P::noise),
      config::Number("noise_scale", &P::noise_scale, non_negative),
      config::Number("axial_c0_m", &P::axial_c0_m, any),
      config::Number("axial_c1", &P::axial_c1, any),
      config::Number("axial_c2_per_m", &P::axial_c2_per_m, any),
      config::Number("axial_angle_c3", &P::axial_angle_c3, any),
      config::Number("noise_reference_albedo", &P::noise_reference_albedo, Range::OpenClosed(0, 1)),
      config::Number("amplitude_noise_exponent", &P::amplitude_noise_exponent, non_negative),
      config::Number("max_sigma_m", &P::max_sigma_m, non_negative),
      config::Flag("flying_pixel_filter", &P::flying_pixel_filter),
      config::Number("flying_close_m", &P::flying_close_m, non_negative),
      config::Number("flying_far_m", &P::flying_far_m, non_negative),
      config::Number("flying_max_m", &P::flying_max_m, non_negative),
      config::Number("multipath_gain", &P::multipath_gain, non_negative),
      config::Integer("multipath_window_px", &P::multipath_window_px, Range::Closed(1, 1024)),
      config::Integer("multipath_stride_px", &P::multipath_stride_px, Range::Closed(1, 1024)),
      config::Number("systematic_offset_m", &P::systematic_offset_m, any),
      config::Number("systematic_scale", &P::systematic_scale, Range::Above(-1)),
      config::Number("min_range_m", &P::min_range_m, non_negative),
      config::Number("max_range_m", &P::max_range_m, non_negative),
  };
  return fields;
}

const std::vector<config::Field<PhysicalParams>>& PhysicalFields() {
  using P = PhysicalParams;
  const Range any = Range::Finite(), non_negative = Range::AtLeast(0), positive = Range::Above(0);
  static const std::vector<config::Field<P>> fields = {
      config::Integer("dots", &P::dots, Range::Closed(1, 10000000)),
      config::Angle("emitter_hfov_deg", &P::emitter_hfov_rad, Range::Closed(1, 170)),
      config::Angle("emitter_vfov_deg", &P::emitter_vfov_rad, Range::Closed(1, 170)),
      config::Number("dot_sigma_mrad", &P::dot_sigma_rad, positive, 1e-3),
      config::Integer("pattern_seed", &P::pattern_seed, Range::Closed(0, 1000000000)),
      config::Number("emitter_e_per_ms", &P::emitter_e_per_ms, positive),
      config::Number("ambient_e_per_ms", &P::ambient_e_per_ms, non_negative),
      config::Number("speckle_shape", &P::speckle_shape, non_negative),
      config::Number("read_noise_e", &P::read_noise_e, non_negative),
      config::Number("full_well_e", &P::full_well_e, positive),
      config::Integer("bits", &P::bits, Range::Closed(8, 16)),
      config::Choice("matcher", &P::matcher,
                     std::vector<std::pair<std::string, PhysicalMatcher>>{
                         {"census", PhysicalMatcher::kCensus}, {"sgbm", PhysicalMatcher::kSgbm}}),
      config::Integer("census_window_px", &P::census_window_px, Range::Closed(3, 7)),
      config::Integer("aggregation_window_px", &P::aggregation_window_px, Range::Closed(3, 15)),
      config::Integer("disparities", &P::disparities, Range::Closed(16, 256)),
      config::Integer("min_disparity_px", &P::min_disparity_px, Range::Closed(-512, 512)),
      config::Number("uniqueness", &P::uniqueness, non_negative),
      config::Number("left_right_tolerance_px", &P::left_right_tolerance_px, any),
      config::Number("min_texture_sigmas", &P::min_texture_sigmas, non_negative),
      config::Number("reference_distance_m", &P::reference_distance_m, non_negative),
      config::Number("tof_modulation_contrast", &P::tof_modulation_contrast,
                     Range::OpenClosed(0, 1)),
      config::Number("tof_unwrap_max_sigmas", &P::tof_unwrap_max_sigmas, positive),
  };
  return fields;
}

}  // namespace armsight::sim
