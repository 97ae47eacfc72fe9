#include "sim/cameras/camera_preset.hpp"

#include "sim/sensors/sensor_model.hpp"

#include <stdexcept>

namespace armsight::sim {

std::vector<std::string> CameraPresetNames() {
  return {"realsense_r200", "realsense_d435", "kinect_v1", "kinect_v2", "azure_kinect_nfov", "ideal_vga"};
}

CameraPreset GetCameraPreset(const std::string& name) {
  // Intrinsics: the depth stream's native ones (PresetIntrinsics, with their sources). Rates:
  // R200's 480x360 @ 60 Hz preset (docs/sensors.md); Kinect v1/v2 and Azure Kinect: 30 Hz.
  if (name == "realsense_r200")
    return {name, PresetIntrinsics("realsense_r200"), 60.0, "realsense_r200"};
  if (name == "realsense_d435")  // 848x480 @ 30 Hz (Intel D400 datasheet)
    return {name, PresetIntrinsics("realsense_d435"), 30.0, "realsense_d435"};
  if (name == "kinect_v1") return {name, PresetIntrinsics("kinect_v1"), 30.0, "kinect_v1"};
  if (name == "kinect_v2") return {name, PresetIntrinsics("kinect_v2"), 30.0, "kinect_v2"};
  if (name == "azure_kinect_nfov")
    return {name, PresetIntrinsics("azure_kinect_nfov"), 30.0, "azure_kinect_nfov"};
  if (name == "ideal_vga") return {name, PresetIntrinsics("ideal"), 30.0, "ideal"};
  std::string list;
  for (const auto& n : CameraPresetNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("camera preset: expected one of " + list + ", got '" + name + "'");
}

}  // namespace armsight::sim
