#include "tracker/camera_info.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <vector>

namespace armsight::tracker {
namespace {

[[noreturn]] void Fail(const std::string& path, const YAML::Node& at, const std::string& what) {
  const int line = at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
  throw std::runtime_error(path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

std::vector<double> Data(const std::string& path, const YAML::Node& root, const char* key, size_t min_n, size_t max_n) {
  const YAML::Node section = root[key];
  if (!section || !section.IsMap() || !section["data"] || !section["data"].IsSequence()) {
    Fail(path, section ? section : root, std::string(key) + ".data: missing");
  }
  const YAML::Node data = section["data"];
  if (data.size() < min_n || data.size() > max_n) {
    Fail(path, data, std::string(key) + ".data: expected " + std::to_string(min_n) +
                         (min_n == max_n ? "" : " to " + std::to_string(max_n)) + " numbers, got " + std::to_string(data.size()));
  }
  std::vector<double> v;
  for (const auto& x : data) {
    try {
      v.push_back(x.as<double>());
    } catch (const YAML::Exception&) {
      Fail(path, x, std::string(key) + ".data: expected a number, got '" + x.Scalar() + "'");
    }
  }
  return v;
}

int Positive(const std::string& path, const YAML::Node& root, const char* key) {
  const YAML::Node n = root[key];
  if (!n) Fail(path, root, std::string(key) + ": missing");
  int v = 0;
  try {
    v = n.as<int>();
  } catch (const YAML::Exception&) {
    Fail(path, n, std::string(key) + ": expected a whole number, got '" + n.Scalar() + "'");
  }
  if (v <= 0) Fail(path, n, std::string(key) + ": expected > 0, got " + std::to_string(v));
  return v;
}

}  // namespace

CameraIntrinsics ReadCameraInfo(const std::string& path, std::string* camera_name) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read camera_info file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a camera_info map (image_width, camera_matrix, ...)");
  CameraIntrinsics K;
  K.width = Positive(path, root, "image_width");
  K.height = Positive(path, root, "image_height");
  const std::vector<double> m = Data(path, root, "camera_matrix", 9, 9);
  K.fx = m[0];
  K.cx = m[2];
  K.fy = m[4];
  K.cy = m[5];
  const std::string model = root["distortion_model"] ? root["distortion_model"].as<std::string>("") : "plumb_bob";
  if (root["distortion_coefficients"]) {
    if (model != "plumb_bob" && model != "rational_polynomial" && model != "none" && !model.empty()) {
      Fail(path, root["distortion_model"], "distortion_model: expected plumb_bob, got '" + model + "'");
    }
    std::vector<double> d = Data(path, root, "distortion_coefficients", 0, 8);
    if (model == "rational_polynomial" && d.size() > 5 && (d[5] != 0 || (d.size() > 6 && d[6] != 0) || (d.size() > 7 && d[7] != 0))) {
      Fail(path, root["distortion_coefficients"], "distortion_coefficients: rational_polynomial terms k4..k6 are not supported");
    }
    d.resize(5, 0.0);
    K.distortion = Distortion{d[0], d[1], d[2], d[3], d[4]};
  }
  try {
    K.ValidateOrThrow();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (camera_name) *camera_name = root["camera_name"] ? root["camera_name"].as<std::string>("") : "";
  return K;
}

}  // namespace armsight::tracker
