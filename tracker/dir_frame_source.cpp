// STUB in the openni2 branch: replaced by main's implementation at the merge.
#include "tracker/dir_frame_source.hpp"

#include <stdexcept>

namespace armsight::tracker {

std::unique_ptr<FrameSource> OpenDirSource(const std::string& dir, const SourceOptions& /*options*/) {
  throw std::runtime_error("dir:" + dir + ": dir: not built in this branch");
}

}  // namespace armsight::tracker
