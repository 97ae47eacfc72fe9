#pragma once
/// @file The physical sensor path's parameters (`sensor: {physics: true, physical: {...}}`):
/// instead of laying statistics over the exact depth, render what the device's imagers see
/// (infrared images lit by every emitter of the rig, with shot, read and speckle noise) and match
/// them as the device does (active stereo, structured light), or form its correlation samples at
/// its modulation frequencies and unwrap them (ToF). docs/physical_sensors.md has the model, the
/// sources and the comparison with the real devices' published figures.
///
/// Light is counted in photo-electrons per pixel: a white (albedo 1) Lambertian surface facing
/// the emitter at 1 m, at the peak of a dot, collects emitter_e_per_ms electrons per millisecond
/// of exposure; the irradiance from an emitter at distance r and incidence theta_e scales as
/// cos(theta_e) / r^2, and the pixel's electrons as the albedo (the imager sees rho E / pi of a
/// Lambertian surface: the 1/pi and the optics are folded into the constants). Values marked ⚠
/// are a documented judgement, fitted so the path meets the published figures (the docs say
/// which and how close).

#include <Eigen/Core>

#include <cstdint>

namespace armsight::sim {

/// How the infrared images become disparity.
enum class PhysicalMatcher {
  /// Census transform (census_window_px square, up to 7x7 = 48 bits), Hamming cost aggregated
  /// over a box (aggregation_window_px), winner-takes-all over `disparities` values from
  /// min_disparity_px, parabola subpixel fit, uniqueness and left-right checks: the R200's
  /// matcher as Keselman et al. 2017 describe it.
  kCensus,
  /// OpenCV's StereoSGBM (MODE_SGBM, Hirschmüller's semi-global matching on a Birchfield-Tomasi
  /// cost): a D4xx-class semi-global matcher.
  kSgbm,
};

struct PhysicalParams {
  /** Use the physical path (YAML `sensor.physics`); false: the parametric fast path. */
  bool enabled{false};

  // ---- emitter (dot projector; ToF: its illumination, at the camera) ----
  /** Emitter position in the camera's optical frame, m. R200: between its imagers ⚠ (x = 35 mm);
      Kinect v1: the projector 75 mm along +x (BlenSor, simkinect). Must lie in the camera body
      (|x|, |y|, |z| <= 0.25 m). */
  Eigen::Vector3d emitter_position_m{0.035, 0, 0};
  /** Dots in the pattern over the emitter's field. R200 ⚠ 24000 (about a dot per 7 image pixels,
      SAPIEN's D415 pattern density); Kinect v1 ⚠ 60000. @pre >= 1 */
  int dots{24000};
  /** The emitter's field, full angles, rad. R200 ⚠ 70 x 56 deg (wider than its imagers' 59 x
      46 deg). @pre in (0, 170 deg) */
  double emitter_hfov_rad{70.0 * 3.14159265358979323846 / 180.0};
  double emitter_vfov_rad{56.0 * 3.14159265358979323846 / 180.0};
  /** A dot's Gaussian radius (1 sigma), rad. ⚠ 1.4 mrad (0.6 R200 pixels). @pre > 0 */
  double dot_sigma_rad{1.4e-3};
  /** Seed of the dot pattern (a device's pattern is fixed; two devices differ). */
  int pattern_seed{1};
  /** Electrons per ms of exposure at a dot's peak, albedo 1, facing the emitter at 1 m. ToF: the
      modulated signal's amplitude per capture. ⚠ fitted (docs/physical_sensors.md). @pre > 0 */
  double emitter_e_per_ms{400.0};

  // ---- ambient light and the imager ----
  /** Electrons per ms of exposure from ambient infrared on an albedo-1 surface. ⚠ indoor: 4
      (sunlight is thousands). @pre >= 0 */
  double ambient_e_per_ms{4.0};
  /** Laser speckle: the projected light of each pixel is multiplied by Gamma(k, 1/k) (mean 1,
      contrast 1/sqrt(k)); Landau et al. 2016 fitted k = 4.54 on a Kinect v1. 0 = none. @pre >= 0 */
  double speckle_shape{4.54};
  /** Read noise, electrons (1 sigma). ⚠ 5. @pre >= 0 */
  double read_noise_e{5.0};
  /** Full well: electrons at which a pixel saturates. ⚠ 10000. @pre > 0 */
  double full_well_e{10000.0};
  /** Output bits of the infrared image (10: the R200's and the Kinect v1's); the gain maps the
      full well to the largest code. @pre in [8, 16] */
  int bits{10};

  // ---- matcher (active stereo, structured light) ----
  PhysicalMatcher matcher{PhysicalMatcher::kCensus};
  /** Census window, px (odd, 3..7). R200: 7 (Keselman 2017). */
  int census_window_px{7};
  /** Cost aggregation (census) or SGBM block, px (odd, 3..15). R200: 7x7 box (Keselman 2017). */
  int aggregation_window_px{7};
  /** Disparities searched: min_disparity_px .. min_disparity_px + disparities - 1. R200: 64
      (Keselman 2017; depth from f B / 63). SGBM needs a multiple of 16. @pre in [16, 256] and
      below the image width */
  int disparities{64};
  /** Smallest disparity searched, px (structured light: relative to the reference plane, so
      negative for surfaces beyond it). */
  int min_disparity_px{0};
  /** A match stands when every disparity more than 1 px from the best costs at least
      (1 + uniqueness) times the best. ⚠ 0.05. @pre >= 0 */
  double uniqueness{0.05};
  /** Left-right check: the right image's best disparity must agree within this, px; < 0 = no
      check (structured light has no second image). R200: on, 1 px ⚠. */
  double left_right_tolerance_px{1.0};
  /** A window whose infrared standard deviation is below this many read-noise sigmas holds no
      pattern to match (dark, far, oblique): invalid. ⚠ 3. @pre >= 0 */
  double min_texture_sigmas{3.0};
  /** Structured light (one imager, Kinect v1): the distance of the stored reference image of the
      pattern, m; 0 = active stereo (a second imager at +structured_light.baseline_m). ⚠ 1 m.
      @pre >= 0 */
  double reference_distance_m{0};

  // ---- ToF ----
  /** Modulation frequencies, Hz: Kinect v2 about 16, 80 and 120 MHz (libfreenect2), each
      measured with three phase steps (0, 120, 240 deg). Their greatest common divisor sets the
      unambiguous range. @pre each > 0 */
  Eigen::Vector3d tof_frequencies_hz{16e6, 80e6, 120e6};
  /** Demodulation contrast: the share of the returned light that is modulated. ⚠ 0.8. @pre in
      (0, 1] */
  double tof_modulation_contrast{0.8};
  /** An unwrapping whose ranges disagree by more than this many standard deviations of their
      phase noise is rejected (libfreenect2 rejects ambiguous unwraps): invalid. ⚠ 4. @pre > 0 */
  double tof_unwrap_max_sigmas{4.0};

  /// Throws std::invalid_argument naming the key ("physical.dots: expected >= 1, got 0").
  void ValidateOrThrow() const;
};

}  // namespace armsight::sim
