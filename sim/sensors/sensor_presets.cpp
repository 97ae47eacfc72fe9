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
  // interference (R200 patterns add constructively).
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
  return m;
}

SensorModel KinectV2() {
  SensorModel m;
  m.type = SensorType::kTof;
  m.preset = "kinect_v2";
  // The TofParams defaults are the Kinect v2: Fankhauser 2015 noise, 0.5-4.5 m, libfreenect2
  // flying-pixel thresholds 50/30/100 mm, 80 MHz phase, 18.74 m unambiguous range.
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
  return {"ideal", "realsense_r200", "kinect_v1", "kinect_v2", "azure_kinect_nfov"};
}

SensorModel SensorPreset(const std::string& name) {
  if (name == "ideal") return SensorModel{};
  if (name == "realsense_r200") return RealSenseR200();
  if (name == "kinect_v1") return KinectV1();
  if (name == "kinect_v2") return KinectV2();
  if (name == "azure_kinect_nfov") return AzureKinectNfov();
  throw std::invalid_argument("sensor preset: expected one of " + NamesList() + ", got '" + name +
                              "'");
}

CameraIntrinsics PresetIntrinsics(const std::string& name) {
  if (name == "ideal") return CameraIntrinsics{};
  if (name == "realsense_r200") return Centred(480, 360, 424.0);  // 59 deg HFOV ⚠ (Intel datasheet)
  if (name == "kinect_v1") return Centred(640, 480, 580.0);       // f ~ 580 (BlenSor, simkinect)
  if (name == "kinect_v2") return Centred(512, 424, 365.5);       // ⚠ typical factory calibration
  if (name == "azure_kinect_nfov") return Centred(640, 576, 504.0);  // ⚠ typical calibration
  throw std::invalid_argument("sensor preset: expected one of " + NamesList() + ", got '" + name +
                              "'");
}

}  // namespace armsight::sim
