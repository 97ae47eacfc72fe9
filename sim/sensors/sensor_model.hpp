#pragma once
/// @file Depth sensor models: what a structured-light or time-of-flight camera reports for the
/// exact views the renderer produces (noise, quantisation, holes, mixed pixels, multipath, motion).
///
/// Every default below comes from a published measurement or a named simulator; the source is
/// given next to it (docs/sensors.md collects them). Values marked ⚠ were only seen second-hand or
/// are a documented judgement: they are parameters so a scenario can override them.
///
/// Data flow: RequiredViews(model) says which views to render (a projector view, super-sampled
/// views, sub-times across the exposure); the renderer fills a SensorInputs; SimulateDepth turns
/// it into the depth image the camera would report.

#include "robots/camera.hpp"
#include "sim/render/depth_view.hpp"
#include "sim/sensors/physical_params.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace armsight::sim {

enum class SensorType { kIdeal, kStructuredLight, kTof };

/// How a structured-light sensor's axial noise depends on depth.
enum class StructuredLightNoise {
  /// Constant disparity noise: sigma_z = z^2 sigma_d / (f B) (Keselman et al. 2017).
  kDisparity,
  /// Nguyen et al. 2012 Kinect v1 fit sigma_z(z, theta), converted to disparity.
  kNguyen,
};

/// Structured light / active stereo (projector or second imager at +baseline_m along the camera's
/// x axis). Defaults: Intel RealSense R200 (docs/sensors.md). Disparity d = f B / z, in output
/// pixels (f = focal_px, or the output intrinsics' fx when 0).
struct StructuredLightParams {
  // ---- geometry ----
  /** Projector / second-imager offset along +x of the optical frame, m. R200: 70 mm (Intel
      R200 datasheet); Kinect v1: 75 mm (BlenSor, simkinect). @pre > 0 */
  double baseline_m{0.070};
  /** Focal length used for disparity, px; 0 = the output intrinsics' fx. @pre >= 0 */
  double focal_px{0};

  // ---- axial noise (applied to the disparity, then quantised) ----
  /** Add axial noise at all. */
  bool noise{true};
  /** Multiplies the axial (and lateral) noise's sigma, for sweeps of noise: 0 = none, 1 = the
      published model, 2 = twice it. YAML also `sensor.noise_scale` (either kind). @pre >= 0 */
  double noise_scale{1.0};
  StructuredLightNoise noise_model{StructuredLightNoise::kDisparity};
  /** Total disparity noise for kDisparity, px (1 sigma of the reported, quantised output).
      R200/D4xx: ~0.08 px subpixel RMS (Intel, librealsense issue #3904). @pre >= 0 */
  double disparity_sigma_px{0.08};
  /** Nguyen 2012 axial fit: sigma_z = a + b (z - z0)^2 + c / sqrt(z) * theta^2 / (pi/2 - theta)^2,
      z in m, theta = incidence angle. a, m. @pre >= 0 */
  double nguyen_a_m{0.0012};
  /** b, 1/m. @pre >= 0 */
  double nguyen_b_per_m{0.0019};
  /** z0, m. */
  double nguyen_z0_m{0.4};
  /** c, m^1.5. @pre >= 0 */
  double nguyen_angle_m{0.0001};
  /** Sub-pixel disparity quantisation step, px; 0 = none. R200: 1/32 px (5 fractional bits ⚠,
      the "bumpy surfaces" of the paper); Kinect v1: 1/8 px (simkinect, BlenSor). The published
      noise is taken as the total of the quantised output, so the Gaussian added before
      quantisation has variance sigma^2 - step^2/12 (Sheppard's correction). @pre >= 0 */
  double subpixel_step_px{1.0 / 32.0};

  // ---- lateral noise (Nguyen 2012 lateral fit) ----
  /** Read each pixel's depth from a Gaussian-shifted position (edges become jagged). */
  bool lateral_noise{false};
  /** sigma_L = lateral_px + lateral_angle_px * theta / (pi/2 - theta), px. Nguyen 2012: 0.8 px,
      0.035 px. @pre >= 0 */
  double nguyen_lateral_px{0.8};
  double nguyen_lateral_angle_px{0.035};

  // ---- range ----
  /** Largest disparity the matcher searches, px; nearer points are invalid. R200: 63 px
      (docs/sensors.md), i.e. z_min = f B / 63. 0 = no limit. @pre >= 0 */
  double max_disparity_px{63};
  /** Reported depth outside [min_range_m, max_range_m] is invalid, m. R200: max 3.5 m (indoor
      range, Intel datasheet). @pre 0 <= min < max */
  double min_range_m{0};
  double max_range_m{3.5};

  // ---- occlusion shadows (BlenSor-style ray cast; stereo left-right check) ----
  /** Invalidate pixels the projector / second imager cannot see. Needs SensorInputs::projector. */
  bool shadows{true};
  /** A point is seen by the projector when some projector pixel around its projection is no
      nearer than the point minus this tolerance, m. 1 cm (docs/sensors.md). @pre > 0 */
  double shadow_tolerance_m{0.01};
  /** Points projecting outside the projector view's image count as lit (a projector wider than
      the camera, Kinect v1) rather than unseen (a second imager of the same field, R200). */
  bool projector_wider_than_camera{false};

  // ---- dropout at depth edges (simkinect filterDisp, Handa et al. 2014, dense dots) ----
  bool edge_dropout{true};
  /** Window side, px (odd). simkinect: 9. @pre odd, >= 3 */
  int edge_window_px{9};
  /** A pixel survives when more than this fraction of its window is valid, and more than this
      fraction are inliers: |d_i - mean| / w_i < edge_inlier_px with w_i = edge_distance_weight *
      r_i^2 (r_i in px, w = 1 at the centre). simkinect: 1/1.2, 0.1 px, 1.2^2. @pre in (0, 1] */
  double edge_valid_fraction{1.0 / 1.2};
  /** @pre > 0 */
  double edge_inlier_px{0.1};
  /** @pre > 0 */
  double edge_distance_weight{1.44};

  // ---- dropout on oblique surfaces: drop if U < p, p linear in cos(theta) ----
  /** p = clamp((cos t0 - cos theta) / (cos t0 - cos t1), 0, 1): 0 up to t0, 1 from t1. With
      t0 = 0, t1 = 90 deg this is the "drop if U > cos theta" rule of docs/sensors.md ⚠; the
      defaults (60, 85 deg) are a judgement that keeps holes to grazing surfaces. */
  bool oblique_dropout{true};
  /** t0, rad. @pre 0 <= t0 < t1 <= pi/2 */
  double oblique_start_rad{60.0 * 3.14159265358979323846 / 180.0};
  /** t1, rad. */
  double oblique_full_rad{85.0 * 3.14159265358979323846 / 180.0};

  // ---- dropout on dark surfaces (the projected dots are too faint) ----
  /** p = 1 at albedo <= albedo_full_drop, 0 at albedo >= albedo_no_drop, linear between.
      ⚠ judgement (no published threshold): 0.05 / 0.15. @pre 0 <= full <= no_drop <= 1 */
  bool albedo_dropout{true};
  double albedo_full_drop{0.05};
  double albedo_no_drop{0.15};

  // ---- interference from other cameras' projectors ----
  /** Drop with probability 1 - (1 - q)^n where n = other projectors lighting the point. Off for
      R200 (its patterns add constructively); on for Kinect v1. */
  bool interference{false};
  /** q: Maimone & Fuchs 2012 saw 16.6 % missing pixels with 6 overlapping Kinects; taking every
      pixel as lit by the 5 others, q = 1 - (1 - 0.166)^(1/5) = 0.0357. @pre in [0, 1] */
  double interference_drop_probability{0.0357};

  // ---- motion during the exposure ----
  /** Views rendered across the exposure (sub-times, see ExposureSubTimes). @pre >= 1 */
  int exposure_samples{3};
  /** Exposure time the sub-views span, s. ⚠ judgement: 10 ms (below the 16.7 ms frame period
      of R200's 60 Hz mode; auto-exposure varies). @pre >= 0 */
  double exposure_s{0.010};
  /** A pixel whose sub-view disparities spread more than this is invalid (the matcher sees a
      smeared pattern); otherwise the disparities are averaged, px. ⚠ judgement. @pre >= 0 */
  double motion_disparity_tolerance_px{0.5};

  /// Throws std::invalid_argument naming the field ("structured_light.baseline_m: expected > 0,
  /// got 0").
  void ValidateOrThrow() const;
};

/// Amplitude-modulated continuous-wave time of flight. Defaults: Kinect v2 (docs/sensors.md).
/// Amplitude a = albedo cos(theta) / r^2 (r in m; 1 = a white surface facing the camera at 1 m).
struct TofParams {
  // ---- phase measurement ----
  /** Modulation frequency of the phase measurement, Hz. Kinect v2: 80 MHz, the middle one of
      its 16/80/120 MHz ⚠ (libfreenect2). Mixed pixels average phasors exp(i 4 pi f r / c). @pre > 0
   */
  double modulation_frequency_hz{80e6};
  /** Frequency whose half wavelength is the unambiguous range c / (2 f_u), Hz (the common divisor
      of the modulation frequencies). Kinect v2: 8 MHz -> 18.74 m ⚠ (Lawin et al. 2016).
      Farther surfaces wrap around. @pre > 0, <= modulation_frequency_hz */
  double unwrap_frequency_hz{8e6};
  /** Render views at s x s sub-pixels per output pixel (mixed pixels at edges). @pre >= 1 */
  int supersample{3};
  /** Views across the phase captures; the 4 correlation buckets (0, 90, 180, 270 deg) are taken
      from them in time order, so motion mixes phases. @pre >= 1 */
  int exposure_samples{4};
  /** Time the phase captures span, s. Kinect v2: ⚠ judgement 20 ms (9 raw captures in a 33 ms
      frame); Azure NFOV: 12.8 ms exposure (Microsoft hardware spec). @pre >= 0 */
  double phase_capture_s{0.020};

  // ---- amplitude ----
  /** Mixed amplitude below this is invalid (dark or far surfaces). ⚠ judgement: 0.01 (albedo
      0.6 stays valid to 7.7 m, albedo 0.05 to 2.2 m). @pre >= 0 */
  double min_amplitude{0.01};
  /** Mean sub-pixel amplitude above this is invalid (saturation). ⚠ judgement: 10. @pre > min */
  double max_amplitude{10.0};

  // ---- axial noise: sigma = sigma_z(z, theta) * (a_ref / a)^gamma, at most max_sigma_m ----
  bool noise{true};
  /** Multiplies the axial sigma (after the max_sigma_m cap), for sweeps of noise: 0 = none,
      1 = the published model. YAML also `sensor.noise_scale`. @pre >= 0 */
  double noise_scale{1.0};
  /** Fankhauser et al. 2015, Kinect v2: sigma_z[mm] = 1.5 - 0.5 z + 0.3 z^2 + 0.1 z^1.5 theta^2 /
      (pi/2 - theta)^2, z in m. Here in m: c0 + c1 z + c2 z^2 + c3 z^1.5 theta^2/(pi/2-theta)^2. */
  double axial_c0_m{1.5e-3};
  double axial_c1{-0.5e-3};
  double axial_c2_per_m{0.3e-3};
  double axial_angle_c3{0.1e-3};
  /** Albedo at which the published sigma holds (Fankhauser's target albedo is not published;
      0.6 = the scene's default albedo). @pre in (0, 1] */
  double noise_reference_albedo{0.6};
  /** gamma: phase noise ~ 1/sqrt(amplitude) in the shot-noise limit (Lange & Seitz 2001). @pre >= 0
   */
  double amplitude_noise_exponent{0.5};
  /** Cap on sigma, m; 0 = none. Azure: random error <= 17 mm (Microsoft spec, confirmed by
      Tölgyessy et al. 2021). @pre >= 0 */
  double max_sigma_m{0};

  // ---- flying-pixel filter (libfreenect2 edge-aware filter, depth conditions) ----
  /** Invalidate a pixel more than close_m from the nearest and far_m from the farthest of its
      3x3 neighbours when the larger of the two exceeds max_m. libfreenect2: 50/30/100 mm (its
      IR-contrast and edge-count tests are not modelled). */
  bool flying_pixel_filter{true};
  double flying_close_m{0.05};
  double flying_far_m{0.03};
  double flying_max_m{0.10};

  // ---- multipath (single bounce, reflective-shadow-map style) ----
  /** Scales the single-bounce indirect light: neighbours Q in a window of the camera view that
      face the point P add phasors of relative weight albedo_Q cos_P cos_Q Omega_Q r_P^2 /
      (pi |PQ|^2 cos(theta_P)) at the extra path (|Q| + |PQ| - |P|) / 2 (derivation in
      tof_multipath.cpp). 1 = physical single bounce; 0 = off. @pre >= 0 */
  double multipath_gain{1.0};
  /** Window half-size in output pixels, and the sampling stride inside it (cost ~ (2 window /
      stride + 1)^2 per pixel: 169 samples, 0.07-0.13 s per 512x424 frame on one core). @pre >= 1 */
  int multipath_window_px{24};
  int multipath_stride_px{4};

  // ---- systematic error ----
  /** Range error added to every pixel of this camera: offset + scale * range, m and 1. Azure spec:
      |systematic| < 11 mm + 0.1 % of distance; set per camera (presets leave 0). */
  double systematic_offset_m{0};
  double systematic_scale{0};

  // ---- range gating (on the reported depth z) ----
  /** Kinect v2: 0.5-4.5 m (libfreenect2 min_depth/max_depth); Azure NFOV unbinned: 0.5-3.86 m
      (Microsoft spec). @pre 0 <= min < max */
  double min_range_m{0.5};
  double max_range_m{4.5};

  /// Throws std::invalid_argument naming the field ("tof.supersample: expected >= 1, got 0").
  void ValidateOrThrow() const;
};

struct SensorModel {
  SensorType type = SensorType::kIdeal;
  std::string preset = "ideal";
  StructuredLightParams structured_light;
  TofParams tof;
  /// The physical path (physical.enabled): rendered infrared images matched, or ToF correlation
  /// samples unwrapped, instead of statistics over the exact depth. Ignored by the ideal sensor.
  PhysicalParams physical;
  /// Validates the parameters of `type` (the other block is unused and not checked), and the
  /// physical block when it is enabled.
  void ValidateOrThrow() const;
};

/// The checks that need the camera's image: the physical matcher's disparity search (and its
/// window) narrower than the image. Throws std::invalid_argument naming the key.
void CheckSensorFitsImage(const SensorModel& model, const CameraIntrinsics& K);

/// Presets: "ideal", "realsense_r200" (the default structured-light preset), "kinect_v1",
/// "kinect_v2", "azure_kinect_nfov". Unknown name: std::invalid_argument listing the valid names.
SensorModel SensorPreset(const std::string& name);
/// The preset names, in the order above.
std::vector<std::string> SensorPresetNames();
/// The depth stream's native intrinsics for a preset (undistorted, principal point centred):
/// ideal 640x480 f 525; realsense_r200 480x360 f 424 ⚠ (59 deg HFOV); kinect_v1 640x480 f 580
/// (BlenSor, simkinect); kinect_v2 512x424 f 365.5 ⚠ (typical factory calibration);
/// azure_kinect_nfov 640x576 f 504 ⚠ (typical factory calibration).
CameraIntrinsics PresetIntrinsics(const std::string& name);

/// What views the renderer must provide for this model.
struct ViewRequest {
  bool projector_view = false;  ///< SL: render a view from the projector / second imager
  /// Its pose in the camera (optical) frame: +baseline along x.
  Eigen::Isometry3d T_camera_projector = Eigen::Isometry3d::Identity();
  int supersample = 1;       ///< ToF mixed pixels: views rendered at s x resolution
  int exposure_samples = 1;  ///< views at sub-times across the exposure / phase captures
  double exposure_s = 0;     ///< s, the time those sub-times span (centred on the frame time)
  /// Physical path: render the camera's own emitter's view at the frame time (which surfaces its
  /// dots reach: shadows), at physical.emitter_position_m with EmitterIntrinsics(physical, fx).
  bool emitter_view = false;
};
ViewRequest RequiredViews(const SensorModel& model);

/// Sub-time k of n across the exposure: t + exposure_s * ((k + 0.5) / n - 0.5), k = 0..n-1 (so
/// n = 1 gives the frame time, odd n has its middle sample at the frame time).
std::vector<double> ExposureSubTimes(const ViewRequest& request, double frame_time);

/// Intrinsics of the s-times super-sampled render of K: output pixel (u, v) is covered by the
/// s x s sub-pixels (s*u + i, s*v + j): fx' = s fx, cx' = s cx + (s - 1)/2, same distortion.
CameraIntrinsics SupersampledIntrinsics(const CameraIntrinsics& K, int s);

/// The pinhole the emitter's pattern is drawn in (and its shadow view rendered with): focal
/// `focal_px`, the emitter's field, principal point centred, undistorted.
CameraIntrinsics EmitterIntrinsics(const PhysicalParams& p, double focal_px);

/// One light source of the physical path: an emitter of the rig (this camera's own, or another
/// camera's, whose dots or modulated light also land in this camera's images), with the view
/// rendered from it (which surfaces it reaches).
struct EmitterLight {
  const DepthView* view = nullptr;         ///< rendered from the emitter (its pose, K_emitter)
  const PhysicalParams* params = nullptr;  ///< its pattern and power
  SensorType type = SensorType::kStructuredLight;  ///< a dot projector or a ToF illuminator
  bool own = false;                                ///< this camera's own emitter
};

struct SensorInputs {
  /// >= 1 views (exposure_samples of them, in time order), at SupersampledIntrinsics(output,
  /// supersample).
  std::vector<const DepthView*> exposure;
  /// SL only: the projector views at the same sub-times (same intrinsics as `exposure`); empty
  /// when not requested.
  std::vector<const DepthView*> projector;
  /// SL interference: other cameras' projector views (any intrinsics / poses) at the frame time.
  std::vector<const DepthView*> other_projectors;
  /// Physical path: every emitter lighting the scene (structured light: the own emitter first;
  /// ToF: other cameras' illuminators; its own is at the camera).
  std::vector<EmitterLight> emitters;
  int supersample = 1;
};

/// What the sensor reports: the depth, and (physical path) the image its depth came from.
struct SensorOutput {
  std::vector<float> depth;  ///< m, 0 = invalid, row-major, the output intrinsics' size
  /// Physical path: the (left) infrared image the matcher saw, or the ToF amplitude at the
  /// middle modulation frequency, in the imager's digital numbers (physical.bits); empty
  /// otherwise. Same size as `depth`.
  std::vector<std::uint16_t> ir;
};

/// Depth the sensor reports, row-major, output.width x output.height, metres, 0 = invalid.
/// Deterministic for a given seed (local generators only). The ideal model returns the
/// mid-exposure view (index n/2) at each output pixel's centre sub-pixel (s*u + s/2, s*v + s/2),
/// unchanged. Throws std::invalid_argument on bad parameters or inputs of the wrong size.
std::vector<float> SimulateDepth(const SensorModel& model, const CameraIntrinsics& output,
                                 const SensorInputs& in, std::uint64_t seed);
/// SimulateDepth, with the physical path's infrared image.
SensorOutput SimulateSensor(const SensorModel& model, const CameraIntrinsics& output,
                            const SensorInputs& in, std::uint64_t seed);

}  // namespace armsight::sim
