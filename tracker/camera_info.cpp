#include "tracker/camera_info.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace armsight::tracker {
namespace {

std::vector<double> Numbers(const YAML::Node& root, const std::string& path, const std::string& key, size_t n) {
  const YAML::Node data = root[key] ? root[key]["data"] : YAML::Node();
  if (!data) throw std::runtime_error(path + ": " + key + ".data: missing");
  if (!data.IsSequence() || data.size() != n) {
    throw std::runtime_error(path + ": " + key + ".data: expected " + std::to_string(n) + " numbers, got " +
                             (data.IsSequence() ? std::to_string(data.size()) : std::string("no list")));
  }
  std::vector<double> v;
  for (const auto& x : data) {
    try {
      v.push_back(x.as<double>());
    } catch (const YAML::Exception&) {
      throw std::runtime_error(path + ": " + key + ".data: expected numbers, got '" + x.Scalar() + "'");
    }
  }
  return v;
}

int Int(const YAML::Node& root, const std::string& path, const std::string& key) {
  if (!root[key]) throw std::runtime_error(path + ": " + key + ": missing");
  try {
    return root[key].as<int>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(path + ": " + key + ": expected an integer, got '" + root[key].Scalar() + "'");
  }
}

}  // namespace

CameraIntrinsics ReadCameraInfo(const std::string& path, std::string* camera_name) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": camera_info file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
  }
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a camera_info map");
  CameraIntrinsics K;
  K.width = Int(root, path, "image_width");
  K.height = Int(root, path, "image_height");
  const std::vector<double> m = Numbers(root, path, "camera_matrix", 9);
  K.fx = m[0];
  K.cx = m[2];
  K.fy = m[4];
  K.cy = m[5];
  if (root["distortion_coefficients"]) {
    const std::string model = root["distortion_model"] ? root["distortion_model"].as<std::string>() : "plumb_bob";
    if (model != "plumb_bob") {
      throw std::runtime_error(path + ": distortion_model: only plumb_bob is supported, got '" + model + "'");
    }
    const std::vector<double> d = Numbers(root, path, "distortion_coefficients", 5);
    K.distortion = {d[0], d[1], d[2], d[3], d[4]};
  }
  try {
    K.ValidateOrThrow();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (camera_name) *camera_name = root["camera_name"] ? root["camera_name"].as<std::string>() : std::string();
  return K;
}

}  // namespace armsight::tracker
