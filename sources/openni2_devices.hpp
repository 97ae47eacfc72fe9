#pragma once
/// @file Internal to tracker/ (openni2_frame_source.cpp, openni2_recorder.cpp): opening OpenNI2
/// devices and their depth streams. The only tracker header that includes OpenNI.h; no header
/// outside tracker/ includes it.

#include "sources/source_options.hpp"

#include <OpenNI.h>

#include <memory>
#include <string>
#include <vector>

namespace armsight::sources::openni2 {

/// One opened device (or recording) with its depth stream, created, in its mode, not started.
struct DepthDevice {
  std::string uri;
  std::string camera;  ///< serial number, else name, else URI (a recording: the file's stem)
  std::unique_ptr<openni::Device> device;
  std::unique_ptr<openni::VideoStream> depth;
  openni::VideoMode mode;
  ~DepthDevice();  // stops and destroys the stream, then closes the device
};

/// The URIs `device` selects ("" first, "any" all, otherwise that URI). Throws
/// std::runtime_error naming `source`: no device connected (with the drivers folder searched and
/// tools/openni2-env.sh), an unknown URI (listing the connected ones).
std::vector<std::string> SelectDevices(const std::string& device, const std::string& source);

/// Opens the device at `uri` and creates its depth stream in the mode `options` asks for.
std::unique_ptr<DepthDevice> OpenDepthDevice(const std::string& uri, const SourceOptions& options,
                                             const std::string& source);

/// Metres per depth unit of a depth pixel format; throws std::runtime_error naming `source`,
/// `camera` and the format for any other.
double MetresPerUnit(openni::PixelFormat format, const std::string& source,
                     const std::string& camera);

/// "DEPTH_1_MM", "SHIFT_9_2", ...
std::string PixelFormatName(openni::PixelFormat format);

/// Sets the playback speed of a device that has one (recordings, the simulated device): speed 0
/// -> manual (-1). Returns false when the device has none.
bool SetPlaybackSpeed(openni::Device& device, double speed, const std::string& source);

/// OpenNI2's last error, for messages.
std::string LastError();

}  // namespace armsight::sources::openni2
