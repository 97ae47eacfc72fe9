#include "sources/source_uri.hpp"

#include "sources/bag_frame_source.hpp"
#include "sources/dir_frame_source.hpp"
#include "sources/openni2_frame_source.hpp"

#include <stdexcept>

namespace armsight::sources {

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& uri, const SourceOptions& options) {
  const size_t colon = uri.find(':');
  const std::string scheme = colon == std::string::npos ? "" : uri.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : uri.substr(colon + 1);
  if (scheme == "openni2") return OpenOpenNI2Source(rest, options);
  if (scheme == "oni") return OpenOniSource(rest, options);
  if (scheme == "dir") {
    if (rest.empty()) throw std::runtime_error("source 'dir:': expected dir:PATH");
    return OpenDirSource(rest, options);
  }
  if (scheme == "bag") {
    if (rest.empty()) throw std::runtime_error("source 'bag:': expected bag:FILE");
    return OpenBagSource(rest, options);
  }
  throw std::runtime_error(
      "source '" + uri +
      "': unknown kind; expected openni2:[URI|any], oni:FILE, dir:PATH or bag:FILE");
}

}  // namespace armsight::sources
