// Fuzz entries for the frame sources' recorded data: `dir:` render folders (depth PNGs,
// camera_info.yaml, timestamps.csv, cameras.yaml) and `bag:` ROS 1 bags.
#include "fuzz_entries.hpp"
#include "scratch_dir.hpp"

#include "sources/bag_frame_source.hpp"
#include "sources/dir_frame_source.hpp"

namespace armsight::fuzz {

void DepthDir(const std::uint8_t* data, std::size_t size) {
  const auto parts = SplitInput(data, size, 4);
  RemoveScratch("depth");
  WriteScratch("depth/cam/camera_info.yaml", parts[0]);
  if (!parts[1].empty()) WriteScratch("depth/cam/timestamps.csv", parts[1]);
  if (!parts[2].empty()) WriteScratch("depth/cameras.yaml", parts[2]);
  if (!parts[3].empty()) {
    WriteScratch("depth/cam/depth_000000.png", parts[3]);
    WriteScratch("depth/cam/depth_000001.png", parts[3]);
  }
  const auto source = sources::OpenDirSource(ScratchDir() + "/depth");
  for (int k = 0; k < 3 && source->Next(); ++k) {}
}

void Bag(const std::uint8_t* data, std::size_t size) {
  RemoveScratch("bag");
  WriteScratch("bag/fuzz.bag", std::string(reinterpret_cast<const char*>(data), size));
  const auto source = sources::OpenBagSource(ScratchDir() + "/bag/fuzz.bag");
  for (int k = 0; k < 3 && source->Next(); ++k) {}
}

}  // namespace armsight::fuzz
