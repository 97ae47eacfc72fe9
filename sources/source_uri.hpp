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
#include "sources/source_options.hpp"

#include <memory>
#include <string>

namespace armsight::sources {

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& uri,
                                             const SourceOptions& options = {});

}  // namespace armsight::sources
