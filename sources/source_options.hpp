#pragma once
/// @file How a source is opened: the settings every source reads its own of (playback speed, the
/// first frame, a device's mode, camera_info overrides, a bag's topics and sync). Each source's
/// header includes this; the URI parser (source_uri.hpp) includes the sources.

#include <map>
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

}  // namespace armsight::sources
