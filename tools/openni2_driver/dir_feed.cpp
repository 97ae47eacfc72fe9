#include "openni2_driver/dir_feed.hpp"

#include "sources/dir_frame_source.hpp"

#include <filesystem>
#include <stdexcept>

namespace armsight::openni2_driver {

namespace fs = std::filesystem;

std::vector<sources::SourceCamera> ReadRenderFolderCameras(const std::string& dir) {
  if (!fs::exists(fs::path(dir) / "cameras.yaml"))
    throw std::runtime_error("ARMSIGHT_SIM_DIR " + dir + ": not a render folder (no cameras.yaml)");
  return sources::OpenDirSource(dir)->Cameras();
}

DirFeed::DirFeed(const std::string& dir, const sources::SourceCamera& camera)
    : dir_(dir), camera_(camera) {}

std::optional<tracker::DepthFrame> DirFeed::Next() {
  if (!source_) source_ = sources::OpenDirSource((fs::path(dir_) / camera_.name).string());
  std::optional<tracker::FrameSet> set = source_->Next();
  if (!set) return std::nullopt;
  return std::move(set->frames.front());
}

}  // namespace armsight::openni2_driver
