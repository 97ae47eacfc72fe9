/// @file The named sensor presets. Each starts from the struct defaults (R200 for structured
/// light, Kinect v2 for ToF) and changes only what the other device does differently; sources
/// are in the comments here and on the fields in sensor_model.hpp.

#include "sim/sensors/sensor_model.hpp"

#include <stdexcept>

namespace armsight::sim {

namespace {

SensorModel RealSenseR200() {
  SensorModel m;
  m.type = SensorType::kStructuredLight;
  m.preset = "realsense_r200";
  // The StructuredLightParams defaults are the R200: B = 70 mm, sigma_d = 0.08 px, 1/32 px
  // sub-pixel steps, disparity <= 63 px, max 3.5 m, second imager of the same field, no
  // interference (R200 patterns add constructively). Physical path: the PhysicalParams
  // defaults are the R200 (census 7x7, 7x7 box, 64 disparities, left-right check).
  return m;
}

SensorModel RealSenseD435() {
  SensorModel m;
  m.type = SensorType::kStructuredLight;
  m.preset = "realsense_d435";
  StructuredLightParams& p = m.structured_light;
  p.baseline_m = 0.050;        // D435: 50 mm (Intel D400 datasheet)
  p.max_disparity_px = 95;     // ⚠ the 96 disparities searched here (the ASIC offers up to 256)
  p.min_range_m = 0.0;         // the disparity limit bounds it: f B / 95 ~ 0.23 m
  p.max_range_m = 6.0;         // ⚠ indoor range quoted by Intel for D435 ("up to 10 m" outdoors)
  p.exposure_s = 0.0085;       // ⚠ a typical D435 auto-exposure indoors
  // D4xx: no cross-talk between cameras (docs/sensors.md), sigma_d 0.08 px, 1/32 px steps kept.
  PhysicalParams& q = m.physical;
  q.emitter_position_m = {0.025, 0, 0};     // between the imagers ⚠
  q.emitter_hfov_rad = 94.0 * 3.14159265358979323846 / 180.0;   // ⚠ D435 projector ~94 x 65 deg
  q.emitter_vfov_rad = 65.0 * 3.14159265358979323846 / 180.0;
  q.dots = 60000;   // ⚠ about a dot per 7 image pixels at 848 x 480, as the R200 here
  q.pattern_seed = 435;
  q.matcher = PhysicalMatcher::kSgbm;
  q.aggregation_window_px = 7;  // ⚠ SGBM block (BlenderProc: 5; 7 as the R200)
  q.disparities = 96;
  q.uniqueness = 0.10;          // ⚠ 10 % (SAPIEN, BlenderProc: 15)
  return m;
}

SensorModel KinectV1() {
  SensorModel m;
  m.type = SensorType::kStructuredLight;
  m.preset = "kinect_v1";
  StructuredLightParams& p = m.structured_light;
  p.baseline_m = 0.075;                           // BlenSor, simkinect
  p.noise_model = StructuredLightNoise::kNguyen;  // Nguyen et al. 2012
  p.subpixel_step_px = 1.0 / 8.0;                 // simkinect, BlenSor
  p.lateral_noise = true;                         // Nguyen et al. 2012
  p.max_disparity_px = 0;                         // the range limits below bound it instead
  p.min_range_m = 0.5;  // ⚠ OpenNI / libfreenect report from ~0.5 m (Microsoft SDK default 0.8 m)
  p.max_range_m = 4.0;  // ⚠ Microsoft Kinect for Windows SDK default range 0.8-4 m
  p.projector_wider_than_camera = true;  // its projector covers more than the IR camera's field
  p.interference = true;                 // Maimone & Fuchs 2012
  // Physical path: one IR camera and the stored reference image of the pattern (Landau et al.
  // 2016: 9x9 correlation against the reference; here a 7x7 census on a 9x9 box: census is
  // insensitive to the reference's different brightness), 1/8 px steps as above.
  PhysicalParams& q = m.physical;
  q.emitter_position_m = {0.075, 0, 0};  // the projector, 75 mm along +x (BlenSor, simkinect)
  q.emitter_hfov_rad = 64.0 * 3.14159265358979323846 / 180.0;  // ⚠ wider than the 58 deg camera
  q.emitter_vfov_rad = 50.0 * 3.14159265358979323846 / 180.0;
  q.dots = 60000;  // ⚠ (the device's ~3 x 3 blocks of speckle are finer than 640 x 480 resolves)
  q.dot_sigma_rad = 1.2e-3;
  q.pattern_seed = 360;
  q.reference_distance_m = 1.0;   // ⚠
  q.aggregation_window_px = 9;    // Landau et al. 2016: 9x9
  q.min_disparity_px = -36;       // z = 4 m is 43.5 / 4 - 43.5 = -32.6 px from the reference
  q.disparities = 80;             // up to +43.5 px at 0.5 m
  return m;
}

/// The physical ToF defaults (Kinect v2 and Azure alike): the illumination at the camera, three
/// frequencies 16/80/120 MHz (libfreenect2), the signal fitted to Fankhauser et al. 2015 at 1-2 m
/// (docs/physical_sensors.md).
void SetTofPhysics(PhysicalParams& q) {
  q.emitter_position_m = {0, 0, 0};
  q.emitter_e_per_ms = 18000;  // ⚠ fitted: sigma_z ~ 1.3 mm at 1 m on albedo 0.6
  q.ambient_e_per_ms = 100;    // ⚠ indoor
  q.speckle_shape = 0;         // diffuse illumination: no speckle
  q.read_noise_e = 20;         // ⚠
  q.full_well_e = 200000;      // ⚠ (Kinect v2 takes several exposures for its dynamic range)
  q.bits = 16;
}

SensorModel KinectV2() {
  SensorModel m;
  m.type = SensorType::kTof;
  m.preset = "kinect_v2";
  // The TofParams defaults are the Kinect v2: Fankhauser 2015 noise, 0.5-4.5 m, libfreenect2
  // flying-pixel thresholds 50/30/100 mm, 80 MHz phase, 18.74 m unambiguous range.
  SetTofPhysics(m.physical);
  return m;
}

SensorModel AzureKinectNfov() {
  SensorModel m;
  m.type = SensorType::kTof;
  m.preset = "azure_kinect_nfov";
  TofParams& p = m.tof;
  p.phase_capture_s = 0.0128;  // NFOV unbinned exposure 12.8 ms (Microsoft hardware spec)
  p.min_range_m = 0.5;         // NFOV unbinned operating range 0.5-3.86 m (Microsoft spec)
  p.max_range_m = 3.86;
  p.max_sigma_m = 0.017;  // random error <= 17 mm (spec; Tölgyessy et al. 2021)
  // Noise curve: Kinect v2's (Fankhauser 2015) ⚠ — Bioniks 2022 (Sensors 22:2469) found the two
  // comparable below 2.5 m and the Azure better beyond; no published Azure curve at hand.
  // Modulation frequencies: Kinect v2's kept ⚠ (Azure's are not in our sources).
  SetTofPhysics(m.physical);
  return m;
}

CameraIntrinsics Centred(int w, int h, double f) {
  CameraIntrinsics K;
  K.width = w;
  K.height = h;
  K.fx = K.fy = f;
  K.cx = (w - 1) / 2.0;
  K.cy = (h - 1) / 2.0;
  return K;
}

std::string NamesList() {
  std::string s;
  for (const std::string& n : SensorPresetNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::vector<std::string> SensorPresetNames() {
  return {"ideal", "realsense_r200", "realsense_d435", "kinect_v1", "kinect_v2",
          "azure_kinect_nfov"};
}

SensorModel SensorPreset(const std::string& name) {
  if (name == "ideal") return SensorModel{};
  if (name == "realsense_r200") return RealSenseR200();
  if (name == "realsense_d435") return RealSenseD435();
  if (name == "kinect_v1") return KinectV1();
  if (name == "kinect_v2") return KinectV2();
  if (name == "azure_kinect_nfov") return AzureKinectNfov();
  throw std::invalid_argument("sensor preset: expected one of " + NamesList() + ", got '" + name +
                              "'");
}

CameraIntrinsics PresetIntrinsics(const std::string& name) {
  if (name == "ideal") return CameraIntrinsics{};
  if (name == "realsense_r200") return Centred(480, 360, 424.0);  // 59 deg HFOV ⚠ (Intel datasheet)
  if (name == "realsense_d435") return Centred(848, 480, 447.0);  // 87 deg HFOV (Intel D400 datasheet)
  if (name == "kinect_v1") return Centred(640, 480, 580.0);       // f ~ 580 (BlenSor, simkinect)
  if (name == "kinect_v2") return Centred(512, 424, 365.5);       // ⚠ typical factory calibration
  if (name == "azure_kinect_nfov") return Centred(640, 576, 504.0);  // ⚠ typical calibration
  throw std::invalid_argument("sensor preset: expected one of " + NamesList() + ", got '" + name +
                              "'");
}

}  // namespace armsight::sim
