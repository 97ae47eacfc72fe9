#pragma once
/// @file `dir:PATH`: a folder as `armsight render` writes it, read back as a frame source (or a
/// TUM RGB-D sequence, below).
///
///   PATH/cameras.yaml             optional: the cameras in order (name, rate_hz, and
///                                 T_world_camera {xyz, quaternion_wxyz} = the extrinsics)
///   PATH/CAMERA/camera_info.yaml  intrinsics (ROS camera_calibration format)
///   PATH/CAMERA/depth_NNNNNN.png  16-bit depth in millimetres, 0 = invalid, N from 000000
///   PATH/CAMERA/timestamps.csv    optional: `frame,t` (s); otherwise t = frame / rate_hz
///
/// Without cameras.yaml the cameras are the sub-folders holding a camera_info.yaml, by name;
/// PATH may also be one camera's folder itself. Set k holds frame k of every camera; the stream
/// has as many sets as every camera has consecutive frames from 0. SourceOptions::camera_info
/// replaces a camera's intrinsics (same size), start_frame skips the first frames. Frames are read
/// as fast as they are asked for (PeekTime is known, so a realtime emulation can pass over frames).

#include "sources/frame_source.hpp"
#include "sources/source_options.hpp"

#include <memory>
#include <string>

namespace armsight::sources {

/// `dir:PATH` where PATH holds a depth.txt is a TUM RGB-D benchmark sequence instead (one
/// camera, 16-bit PNGs at 5000 per metre, the time stamps of depth.txt, intrinsics from PATH's
/// camera_info.yaml or SourceOptions::camera_info): sources/tum_rgbd_source.hpp. Depth PNGs:
/// sources/depth_png.hpp.
///
/// Throws std::runtime_error naming the folder (or the file) for a missing folder, a folder
/// with no camera, or a malformed camera_info.yaml / cameras.yaml. Next() throws for a PNG that
/// is not 16-bit single-channel or not the camera's size.
std::unique_ptr<FrameSource> OpenDirSource(const std::string& path,
                                           const SourceOptions& options = {});

}  // namespace armsight::sources
