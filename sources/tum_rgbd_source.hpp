#pragma once
/// @file A TUM RGB-D benchmark sequence as a frame source (`dir:PATH` when PATH holds a
/// depth.txt; https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats):
///
///   PATH/depth.txt          `timestamp filename` per line (s, a path relative to PATH, e.g.
///                           `1305031102.160407 depth/1305031102.160407.png`); `#` lines and
///                           empty lines are skipped; the frames in this order
///   PATH/depth/*.png        16-bit depth, 5000 per metre (kTumMetresPerUnit), 0 = invalid
///   PATH/camera_info.yaml   optional: the intrinsics (ROS camera_calibration format); else
///                           SourceOptions::camera_info[NAME] (`--camera-info NAME=FILE`); else
///                           an error (the sequences' intrinsics differ: freiburg1, 2, 3)
///
/// rgb.txt, the colour images and groundtruth.txt (the camera's trajectory) are not read. One
/// camera, named by the folder (characters other than letters, digits, '_', '-', '.' replaced
/// by '_'), without extrinsics (a real camera: `--rig`). A frame's time is its depth.txt time
/// stamp as it is (absolute, Unix seconds), so that estimates.csv lines up with the sequence's
/// other files; set k is line k of the frames (start_frame skips the first ones).

#include "sources/frame_source.hpp"
#include "sources/source_options.hpp"

#include <memory>
#include <string>
#include <vector>

namespace armsight::sources {

/// TUM RGB-D depth PNGs: 5000 samples per metre.
constexpr double kTumMetresPerUnit = 1.0 / 5000.0;

/// One frame of depth.txt.
struct TumDepthEntry {
  double time = 0;   ///< s, as written
  std::string file;  ///< the PNG, PATH joined with the line's file name
  int line = 0;      ///< its line in depth.txt (1-based), for messages
};

/// Reads PATH/depth.txt. Throws std::runtime_error naming the file and line for a line that is
/// not `timestamp filename`, a time stamp that is not a number or not after the one before, a
/// PNG that does not exist, or a file without frames.
std::vector<TumDepthEntry> ReadTumDepthList(const std::string& folder);

/// Throws std::runtime_error naming the file (and line) for bad input as ReadTumDepthList, no
/// intrinsics, or a malformed camera_info; Next() for a PNG that is not 16-bit single-channel
/// or not the intrinsics' size (naming depth.txt's line and the PNG).
std::unique_ptr<FrameSource> OpenTumRgbdSource(const std::string& folder,
                                               const SourceOptions& options = {});

/// Whether `folder` is laid out as a TUM RGB-D sequence (it holds a depth.txt).
bool IsTumRgbdFolder(const std::string& folder);

}  // namespace armsight::sources
