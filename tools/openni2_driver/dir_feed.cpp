#include "openni2_driver/dir_feed.hpp"

#include "tracker/camera_info.hpp"

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace armsight::openni2_driver {

namespace fs = std::filesystem;

std::vector<tracker::SourceCamera> ReadRenderFolderCameras(const std::string& dir) {
  const fs::path rig = fs::path(dir) / "cameras.yaml";
  if (!fs::exists(rig)) throw std::runtime_error("ARMSIGHT_SIM_DIR " + dir + ": not a render folder (no cameras.yaml)");
  YAML::Node root;
  try {
    root = YAML::LoadFile(rig.string());
  } catch (const std::exception& e) {
    throw std::runtime_error(rig.string() + ": " + e.what());
  }
  if (!root["cameras"] || !root["cameras"].IsSequence()) throw std::runtime_error(rig.string() + ": cameras: expected a list");
  std::vector<tracker::SourceCamera> cameras;
  for (const auto& c : root["cameras"]) {
    tracker::SourceCamera sc;
    try {
      sc.name = c["name"].as<std::string>();
      sc.rate_hz = c["rate_hz"].as<double>();
    } catch (const std::exception& e) {
      throw std::runtime_error(rig.string() + ": cameras: each needs name and rate_hz (" + e.what() + ")");
    }
    sc.intrinsics = tracker::ReadCameraInfo((fs::path(dir) / sc.name / "camera_info.yaml").string());
    cameras.push_back(sc);
  }
  if (cameras.empty()) throw std::runtime_error(rig.string() + ": no camera");
  return cameras;
}

DirFeed::DirFeed(const std::string& dir, const tracker::SourceCamera& camera) : dir_(dir), camera_(camera) {}

std::optional<tracker::DepthFrame> DirFeed::Next() {
  char name[64];
  std::snprintf(name, sizeof(name), "depth_%06ld.png", next_);
  const fs::path path = fs::path(dir_) / camera_.name / name;
  if (!fs::exists(path)) return std::nullopt;
  const cv::Mat png = cv::imread(path.string(), cv::IMREAD_ANYDEPTH);
  const CameraIntrinsics& K = camera_.intrinsics;
  if (png.empty() || png.type() != CV_16UC1) throw std::runtime_error(path.string() + ": not a 16-bit depth PNG");
  if (png.cols != K.width || png.rows != K.height) {
    throw std::runtime_error(path.string() + ": " + std::to_string(png.cols) + "x" + std::to_string(png.rows) +
                             ", camera_info says " + std::to_string(K.width) + "x" + std::to_string(K.height));
  }
  tracker::DepthFrame f;
  f.camera = camera_.name;
  f.intrinsics = K;
  f.time = next_ / camera_.rate_hz;
  f.depth.resize(static_cast<size_t>(K.width) * K.height);
  for (int v = 0; v < K.height; ++v) {
    const auto* row = png.ptr<std::uint16_t>(v);
    for (int u = 0; u < K.width; ++u) f.depth[static_cast<size_t>(v) * K.width + u] = row[u] * 1e-3f;
  }
  ++next_;
  return f;
}

}  // namespace armsight::openni2_driver
