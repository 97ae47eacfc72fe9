#include "tracker/source_uri.hpp"

#include "tracker/dir_frame_source.hpp"
#include "tracker/openni2_frame_source.hpp"

#include <stdexcept>

namespace armsight::tracker {

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& uri, const SourceOptions& options) {
  const size_t colon = uri.find(':');
  const std::string scheme = colon == std::string::npos ? std::string() : uri.substr(0, colon);
  const std::string rest = colon == std::string::npos ? uri : uri.substr(colon + 1);
  if (scheme == "openni2") return OpenOpenNI2Source(rest, options);
  if (scheme == "oni") return OpenOniSource(rest, options);
  // ---- dir: (main's tracker/dir_frame_source.hpp) ----
  if (scheme == "dir") return OpenDirSource(rest, options);
  // ---- end dir: ----
  throw std::runtime_error("source '" + uri + "': unknown scheme" + (scheme.empty() ? std::string() : " '" + scheme + ":'") +
                           " (valid: openni2:, oni:, dir:)");
}

}  // namespace armsight::tracker
