#include "sources/camera_info.hpp"

#include "config/range.hpp"
#include "config/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <vector>

namespace armsight::sources {
namespace {

/// `root[key].data`: between min_n and max_n finite numbers.
std::vector<double> Data(const config::YamlReader& reader, const YAML::Node& root, const char* key,
                         size_t min_n, size_t max_n) {
  const YAML::Node section = root[key];
  const std::string path = std::string(key) + ".data";
  if (!section || !section.IsMap() || !section["data"] || !section["data"].IsSequence())
    reader.Fail(section ? section : root, path, "missing");
  const YAML::Node data = section["data"];
  if (data.size() < min_n || data.size() > max_n) {
    reader.Fail(data, path,
                "expected " + std::to_string(min_n) +
                    (min_n == max_n ? "" : " to " + std::to_string(max_n)) + " numbers, got " +
                    std::to_string(data.size()));
  }
  std::vector<double> v;
  for (const auto& x : data) v.push_back(reader.NumberAt(x, path));
  return v;
}

int Positive(const config::YamlReader& reader, const YAML::Node& root, const char* key) {
  const YAML::Node n = root[key];
  if (!n) reader.Fail(root, key, "missing");
  return reader.IntegerAt(n, key, config::Range::Above(0));
}

}  // namespace

CameraIntrinsics ReadCameraInfo(const std::string& path, std::string* camera_name) {
  // The config layer's reader: malformed YAML and duplicate keys are reported with their line,
  // values as every armsight config reports them ("KEY: expected ..., got ...").
  const YAML::Node root = config::YamlReader::LoadFile(path);
  const config::YamlReader reader(path);
  if (!root.IsMap())
    reader.Fail(root, "", "expected a camera_info map (image_width, camera_matrix, ...)");
  CameraIntrinsics K;
  K.width = Positive(reader, root, "image_width");
  K.height = Positive(reader, root, "image_height");
  const std::vector<double> m = Data(reader, root, "camera_matrix", 9, 9);
  K.fx = m[0];
  K.cx = m[2];
  K.fy = m[4];
  K.cy = m[5];
  const std::string model = root["distortion_model"]
                                ? reader.TextAt(root["distortion_model"], "distortion_model")
                                : "plumb_bob";
  if (root["distortion_coefficients"]) {
    if (model != "plumb_bob" && model != "rational_polynomial" && model != "none" &&
        !model.empty()) {
      reader.Fail(root["distortion_model"], "distortion_model",
                  "expected plumb_bob, got '" + model + "'");
    }
    std::vector<double> d = Data(reader, root, "distortion_coefficients", 0, 8);
    if (model == "rational_polynomial" && d.size() > 5 &&
        (d[5] != 0 || (d.size() > 6 && d[6] != 0) || (d.size() > 7 && d[7] != 0))) {
      reader.Fail(root["distortion_coefficients"], "distortion_coefficients",
                  "rational_polynomial terms k4..k6 are not supported");
    }
    d.resize(5, 0.0);
    K.distortion = Distortion{d[0], d[1], d[2], d[3], d[4]};
  }
  try {
    K.ValidateOrThrow();
  } catch (const std::invalid_argument& e) { throw std::runtime_error(path + ": " + e.what()); }
  if (camera_name)
    *camera_name = root["camera_name"] ? reader.TextAt(root["camera_name"], "camera_name") : "";
  return K;
}

}  // namespace armsight::sources
