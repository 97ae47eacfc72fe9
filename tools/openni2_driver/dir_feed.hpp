#pragma once
/// @file A camera of a folder written by `armsight render` as a CameraFeed: tracker's `dir:`
/// source (sources/dir_frame_source.hpp) on that camera's folder, so the device serves exactly
/// what `armsight track --source dir:` reads (16-bit mm PNGs, camera_info.yaml, timestamps.csv).

#include "openni2_driver/camera_feed.hpp"

#include <memory>
#include <string>
#include <vector>

namespace armsight::openni2_driver {

class DirFeed : public CameraFeed {
 public:
  DirFeed(const std::string& dir, const sources::SourceCamera& camera);
  const sources::SourceCamera& Camera() const override { return camera_; }
  std::string Uri() const override { return "armsight-sim://" + dir_ + "#" + camera_.name; }
  std::optional<tracker::DepthFrame> Next() override;

 private:
  std::string dir_;
  sources::SourceCamera camera_;
  std::unique_ptr<sources::FrameSource> source_;  // opened on first use (the device's thread)
};

/// The cameras of a render folder, in cameras.yaml order, with their frame counts. Throws
/// std::runtime_error naming the folder or file when it is not a render folder.
std::vector<sources::SourceCamera> ReadRenderFolderCameras(const std::string& dir);

}  // namespace armsight::openni2_driver
