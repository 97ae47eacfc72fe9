#pragma once
/// @file A camera of a folder written by `armsight render` as a CameraFeed: the 16-bit mm PNGs
/// <dir>/<camera>/depth_NNNNNN.png in order until the first missing one, the intrinsics from
/// <dir>/<camera>/camera_info.yaml, the rate from <dir>/cameras.yaml (rate_hz). Frame k's time is
/// k / rate. (A stand-in until tracker::OpenDirSource is merged.)

#include "openni2_driver/camera_feed.hpp"

#include <string>
#include <vector>

namespace armsight::openni2_driver {

class DirFeed : public CameraFeed {
 public:
  DirFeed(const std::string& dir, const tracker::SourceCamera& camera);
  const tracker::SourceCamera& Camera() const override { return camera_; }
  std::string Uri() const override { return "armsight-sim://" + dir_ + "#" + camera_.name; }
  std::optional<tracker::DepthFrame> Next() override;

 private:
  std::string dir_;
  tracker::SourceCamera camera_;
  long next_ = 0;
};

/// The cameras of a render folder, in cameras.yaml order. Throws std::runtime_error naming the
/// folder or file when it is not a render folder.
std::vector<tracker::SourceCamera> ReadRenderFolderCameras(const std::string& dir);

}  // namespace armsight::openni2_driver
