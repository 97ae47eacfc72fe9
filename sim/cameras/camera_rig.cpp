#include "sim/cameras/camera_rig.hpp"

#include "config/yaml_fields.hpp"
#include "robots/camera_fields.hpp"
#include "sim/cameras/camera_preset.hpp"
#include "config/safe_name.hpp"
#include "sim/sensors/sensor_model_yaml.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

namespace armsight::sim {

void CameraConfig::ValidateOrThrow() const {
  if (!config::IsSafeName(name))
    throw std::invalid_argument("camera name: " + config::UnsafeNameMessage(name));
  intrinsics.ValidateOrThrow();
  try {
    sensor.ValidateOrThrow();
    CheckSensorFitsImage(sensor, intrinsics);
  } catch (const config::ConfigError& e) { throw e.Prefixed("sensor."); }
  const config::Check c;
  c.InRange("rate_hz", rate_hz, config::Range::Above(0));
  c.InRange("time_offset_s", time_offset_s, config::Range::Finite());
  if (!T_world_camera.matrix().allFinite())
    c.Fail("T_world_camera", "a finite pose", "non-finite values");
}

namespace {

void ApplyIntrinsics(const YAML::Node& n, const config::YamlReader& r, const std::string& path,
                     CameraIntrinsics& K) {
  config::ReadFields(n, r, path, IntrinsicsFields(), K, {"distortion"});
  if (n["distortion"]) {
    const Eigen::VectorXd d = r.Vector(n, "distortion", path, 5);
    K.distortion = Distortion{d[0], d[1], d[2], d[3], d[4]};
  }
}

}  // namespace

std::vector<CameraConfig> RigFromYaml(const YAML::Node& cameras, const config::YamlReader& r,
                                      const std::string& key_path) {
  if (!cameras || !cameras.IsSequence() || cameras.size() == 0) {
    r.Fail(cameras, key_path, "expected a non-empty list of cameras");
  }
  std::vector<CameraConfig> rig;
  std::set<std::string> names;
  for (size_t i = 0; i < cameras.size(); ++i) {
    const YAML::Node c = cameras[i];
    const std::string path = key_path + "[" + std::to_string(i) + "]";
    r.CheckKeys(c, path,
                {"name", "preset", "position", "look_at", "up", "xyz", "rpy_deg", "rate_hz",
                 "time_offset_s", "intrinsics", "sensor", "T_world_camera"});
    CameraConfig cam;
    cam.name = r.Text(c, "name", path, "camera_" + std::to_string(i));
    if (!config::IsSafeName(cam.name))
      r.Fail(c["name"], path + ".name", config::UnsafeNameMessage(cam.name));
    if (!names.insert(cam.name).second)
      r.Fail(c["name"], path + ".name", "duplicate camera name '" + cam.name + "'");
    cam.preset = r.Text(c, "preset", path);
    CameraPreset preset;
    try {
      preset = GetCameraPreset(cam.preset);
    } catch (const std::invalid_argument& e) { r.Fail(c["preset"], path + ".preset", e.what()); }
    cam.intrinsics = preset.intrinsics;
    cam.rate_hz = c["rate_hz"]
                      ? r.NumberAt(c["rate_hz"], path + ".rate_hz", config::Range::Above(0))
                      : preset.rate_hz;
    cam.time_offset_s = r.Number(c, "time_offset_s", path, 0.0);
    if (c["intrinsics"]) ApplyIntrinsics(c["intrinsics"], r, path + ".intrinsics", cam.intrinsics);
    cam.sensor = SensorPreset(preset.sensor_preset);
    if (c["sensor"] &&
        c["sensor"].IsScalar()) {  // a preset name, as cameras.yaml of `armsight render` records it
      try {
        cam.sensor = SensorPreset(c["sensor"].Scalar());
      } catch (const std::invalid_argument& e) { r.Fail(c["sensor"], path + ".sensor", e.what()); }
    } else if (c["sensor"]) {
      cam.sensor = SensorModelFromYaml(c["sensor"], r, path + ".sensor", cam.sensor);
    }

    const bool look = c["position"] || c["look_at"];
    const bool rpy = c["xyz"] || c["rpy_deg"];
    const bool matrix = static_cast<bool>(c["T_world_camera"]);
    if (look + rpy + matrix != 1) {
      r.Fail(c, path,
             "give the pose as one of position + look_at, xyz + rpy_deg, or T_world_camera {xyz, "
             "quaternion_wxyz}");
    }
    try {
      if (matrix) {
        const YAML::Node T = c["T_world_camera"];
        r.CheckKeys(T, path + ".T_world_camera", {"xyz", "quaternion_wxyz"});
        const Eigen::VectorXd q = r.Vector(T, "quaternion_wxyz", path + ".T_world_camera", 4);
        if (!(q.norm() > 1e-9))
          r.Fail(T["quaternion_wxyz"], path + ".T_world_camera.quaternion_wxyz",
                 "expected a non-zero quaternion");
        cam.T_world_camera = Eigen::Isometry3d::Identity();
        cam.T_world_camera.translation() = r.Vector3(T, "xyz", path + ".T_world_camera");
        cam.T_world_camera.linear() =
            Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      } else if (look) {
        const Eigen::Vector3d up = c["up"] ? r.Vector3(c, "up", path) : Eigen::Vector3d::UnitZ();
        cam.T_world_camera =
            LookAt(r.Vector3(c, "position", path), r.Vector3(c, "look_at", path), up);
      } else {
        cam.T_world_camera = CameraPoseFromXyzRpy(r.Vector3(c, "xyz", path),
                                                  r.Vector3(c, "rpy_deg", path) * M_PI / 180.0);
      }
    } catch (const std::invalid_argument& e) { r.Fail(c, path, e.what()); }
    config::ValidateAt(r, c, path, [&] { cam.ValidateOrThrow(); });
    rig.push_back(cam);
  }
  return rig;
}

std::vector<CameraConfig> LoadRig(const std::string& path) {
  const YAML::Node root = config::YamlReader::LoadFile(path);
  const config::YamlReader r(path);
  r.CheckKeys(root, "", {"cameras"});
  return RigFromYaml(root["cameras"], r, "cameras");
}

}  // namespace armsight::sim
