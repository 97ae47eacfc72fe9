#pragma once
/// @file Opening a frame source by URI, as `armsight track --source URI` does:
///
///   openni2:            the first OpenNI2 device
///   openni2:any         every connected OpenNI2 device, one camera each
///   openni2:DEVICE_URI  one device by its OpenNI2 URI (as OpenNI2 lists it)
///   oni:FILE[#NAME]     an OpenNI2 recording, played through OpenNI2's OniFile driver; its
///                       camera is named NAME, else by the file's stem
///   dir:PATH            a folder as `armsight render` writes it, or a TUM RGB-D sequence
///                       (PATH/depth.txt)
///   bag:FILE            the depth topics of a ROS 1 bag (sources/bag_frame_source.hpp)
///
/// Throws std::runtime_error naming the URI for an unknown scheme or a source that cannot be
/// opened.

#include "sources/frame_source.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace armsight::sources {

struct SourceOptions {
  /// Recordings and devices that support playback speed (`.oni`, the simulated device): 1 =
  /// real time; 0 = as fast as the reader takes them, every frame delivered (`--speed max`).
  double speed = 1.0;
  /// Recordings: start at this frame (seek).
  long start_frame = 0;
  /// OpenNI2 devices: the depth mode; 0 = the device's current mode.
  int width = 0, height = 0;
  double fps = 0;
  /// Camera name -> a camera_info YAML (ROS format) whose intrinsics replace the source's own
  /// (an OpenNI2 device's field of view; a render's camera_info.yaml).
  std::map<std::string, std::string> camera_info;
  /// A device or recording that delivers no frame for this long has failed.
  double timeout_s = 10;
  /// Bags: the depth image topics to use, in this order (empty: every 16UC1 / 32FC1 image topic).
  std::vector<std::string> depth_topics;
  /// Bags: the largest difference of time stamps of one set's frames; <= 0: half the first
  /// camera's median frame interval.
  double sync_tolerance_s = 0;
  /// Bags: the frame of /tf_static that is the world (the robot's base frame).
  std::string world_frame = "base_link";
};

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& uri,
                                             const SourceOptions& options = {});

}  // namespace armsight::sources
