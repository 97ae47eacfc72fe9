#pragma once
/// @file What one simulated OpenNI2 device serves: one camera's depth frames, produced on the
/// device's own thread (scenario_feed.hpp: rendered; dir_feed.hpp: read from a folder).

#include "sources/frame_source.hpp"

#include <optional>
#include <string>

namespace armsight::openni2_driver {

class CameraFeed {
 public:
  virtual ~CameraFeed() = default;
  /// The camera: name, intrinsics, rate.
  virtual const sources::SourceCamera& Camera() const = 0;
  /// The device's URI: armsight-sim://<scenario file or folder>#<camera>.
  virtual std::string Uri() const = 0;
  /// The next frame (depth in m, time in s of sim time); std::nullopt after the last one.
  /// Called on the device's thread only. Throws std::runtime_error when a frame cannot be made.
  virtual std::optional<tracker::DepthFrame> Next() = 0;
};

}  // namespace armsight::openni2_driver
