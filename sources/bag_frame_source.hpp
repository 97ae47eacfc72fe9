#pragma once
/// @file `bag:FILE`: the depth cameras of a ROS 1 bag as a frame source (bags/bag_reader.hpp).
///
/// Cameras. Every `sensor_msgs/Image` topic whose images are `16UC1` (millimetres) or `32FC1`
/// (metres) is a camera, unless SourceOptions::depth_topics names the topics to use. A camera is
/// named by its topic's first name (`/r200_front/depth/image_raw` -> `r200_front`; a topic of one
/// name: that name); two depth topics of one name are ambiguous: an error that lists them and
/// asks for `--depth-topic`. Its intrinsics are the first `sensor_msgs/CameraInfo` on the sibling
/// topic (`.../camera_info`), or SourceOptions::camera_info; neither is an error naming the
/// topic. Its extrinsics are the `/tf_static` chain from SourceOptions::world_frame to the
/// images' frame_id, when the bag has one; else they come from a rig file (has_extrinsics false).
///
/// Grouping. Real cameras are not triggered together, so a frame set is built around each
/// image of the first camera (the reference, in name order or depth_topics order): every other
/// camera gives its image nearest in time stamp to it, if within SourceOptions::sync_tolerance_s
/// (default: half the reference camera's median frame interval) and not used by an earlier set;
/// a reference image without a partner from every camera is passed over (counted in
/// Notes(), which track writes to summary.json source_notes). The set's time is the reference
/// image's stamp; each frame keeps its own. Images are ordered by header stamp, not by bag record
/// time.

#include "sources/frame_source.hpp"
#include "sources/source_options.hpp"

#include <memory>
#include <string>

namespace armsight::sources {

/// Throws std::runtime_error naming the bag (and the topic) for a missing or unreadable bag, a
/// bag without a depth topic, a depth topic without CameraInfo, an encoding it cannot read, an
/// ambiguous choice of topics, a named topic the bag lacks. Next() throws for an image whose
/// size differs from its CameraInfo or whose data is short.
std::unique_ptr<FrameSource> OpenBagSource(const std::string& path,
                                           const SourceOptions& options = {});

}  // namespace armsight::sources
