#pragma once
/// @file A folder written by `armsight render` as a FrameSource (`dir:PATH`).
/// STUB in the openni2 branch: replaced by main's implementation at the merge.

#include "tracker/source_uri.hpp"

#include <memory>
#include <string>

namespace armsight::tracker {

std::unique_ptr<FrameSource> OpenDirSource(const std::string& dir, const SourceOptions& options);

}  // namespace armsight::tracker
