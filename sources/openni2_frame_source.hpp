#pragma once
/// @file OpenNI2 cameras and `.oni` recordings as FrameSources (source_uri.hpp: `openni2:` and
/// `oni:`). OpenNI2 is initialised once per process while any source lives; OpenNI.h stays in
/// the .cpp files.
///
/// Each device gives its depth stream, in the mode SourceOptions width/height/fps ask for (0:
/// the device's current mode; none matching: an error listing the device's modes), in metres
/// (PIXEL_FORMAT_DEPTH_1_MM or DEPTH_100_UM; any other pixel format is an error naming the
/// source and the format). Frame time = the device's time stamp (µs -> s); FrameSet::index = the
/// frame index (a recording's frame number, 0 = its first frame). Intrinsics: from the stream's
/// fields of view (fx = (w/2)/tan(hfov/2), cx = (w-1)/2, the same for y) unless
/// SourceOptions::camera_info names a camera_info YAML for the camera. Camera names: the
/// device's serial number, else its name, else its URI; a recording's: the file's stem, or NAME in
/// `oni:FILE#NAME`.
///
/// Several devices (`openni2:any`): each set holds one frame of every device, cameras in the
/// order OpenNI2 lists the devices. Sets are grouped by order of arrival: a set is complete when
/// every device has delivered a frame since the previous set; its time is the first camera's.
/// Live devices run free, so a camera that delivers faster than the reader takes its frames
/// shows only its latest frame (OpenNI2 keeps one per stream).
///
/// Speed (recordings, and devices with DEVICE_PROPERTY_PLAYBACK_SPEED such as the simulated
/// one): 1 = real time; 0 = every frame exactly once, as fast as the reader takes them (OpenNI2's
/// manual mode, speed -1: a frame per wait). Recordings play once (no repeat), start at
/// SourceOptions::start_frame (the frames before it are read and dropped:
/// Debian's OniFile crashes in PlaybackControl::seek, see the .cpp) and end (std::nullopt) after
/// their last frame.
///
/// A source that gets no frame for SourceOptions::timeout_s throws from Next():
/// "SOURCE: no frame for N s after frame K (the device stopped delivering)".

#include "sources/frame_source.hpp"
#include "sources/source_options.hpp"

#include <memory>
#include <string>

namespace armsight::sources {

/// `device`: "" = the first device; "any" = every connected device; otherwise an OpenNI2 device
/// URI. Throws std::runtime_error when no device is connected (naming the drivers folder
/// searched), when the URI is not connected (listing those that are), for a mode or pixel format
/// that does not fit.
std::unique_ptr<FrameSource> OpenOpenNI2Source(const std::string& device,
                                               const SourceOptions& options);

/// An `.oni` recording through OpenNI2's OniFile driver. Throws std::runtime_error for a missing
/// file, one OpenNI2 cannot open (truncated or corrupt), one without a depth stream.
std::unique_ptr<FrameSource> OpenOniSource(const std::string& file, const SourceOptions& options);

}  // namespace armsight::sources
