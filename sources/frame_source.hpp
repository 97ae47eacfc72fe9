#pragma once
/// @file Where a tracker's frames come from: the simulator (harness/pipeline/sim_frame_source.hpp),
/// an OpenNI2 camera or `.oni` recording (sources/openni2_frame_source.hpp), a folder as `armsight
/// render` writes it (sources/dir_frame_source.hpp). `armsight run` and `armsight track` share
/// everything after the source: the tracking loop, the records, scoring, writers.

#include "robots/camera.hpp"
#include "tracker/depth_frame.hpp"

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace armsight::sources {

// The frame types every source produces and the tracker consumes (tracker/depth_frame.hpp, the
// one tracker header a source may include).
using tracker::DepthFrame;
using tracker::DepthSampleToMetres;
using tracker::FrameSet;

/// What a source knows of one of its cameras before the first frame.
struct SourceCamera {
  std::string name;             ///< matched by name with a rig file's cameras
  CameraIntrinsics intrinsics;  ///< what the frames' DepthFrame::intrinsics will be
  double rate_hz = 0;           ///< nominal frame rate; 0 = unknown
  long frames = -1;             ///< how many frames the source will deliver; -1 = unknown (live)
  /// The source itself knows where the camera is (the simulator; a `dir:` recording's
  /// cameras.yaml). Real cameras do not: their extrinsics come from a rig file.
  bool has_extrinsics = false;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
};

/// A stream of FrameSets: the frames of every camera of the source for one instant, in
/// Cameras() order, each with its intrinsics, T_world_camera (identity until a rig sets it, see
/// ApplyExtrinsics) and time stamp.
///
/// Failures: opening a source that cannot work (no device, a bad URI, a missing folder) throws
/// std::runtime_error naming the source. A source that fails later (a device that stops
/// delivering frames, a truncated recording, a PNG of the wrong size) throws std::runtime_error
/// from Next()/Skip(); everything it delivered before stays valid.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// For messages: the URI it was opened with ("oni:rec.oni", "dir:out/render", "sim:...").
  virtual std::string Describe() const = 0;
  virtual const std::vector<SourceCamera>& Cameras() const = 0;
  /// The next frame set; std::nullopt at the end of the stream (a recording's last frame, the
  /// scenario's duration). FrameSet::index counts the sets the source produced (or skipped).
  virtual std::optional<FrameSet> Next() = 0;
  /// The time stamp of the set Next() would return, when the source knows it without producing
  /// it (the simulator; recordings played as fast as possible). A realtime emulation uses it to
  /// pass over frames that arrive while the tracker is busy; live cameras return nullopt.
  virtual std::optional<double> PeekTime() const { return std::nullopt; }
  /// Passes over the next set without producing it (not rendered, not decoded, where the source
  /// can avoid it); false at the end of the stream.
  virtual bool Skip() { return Next().has_value(); }
  /// What its user should know of how the source made its sets, one line each (a bag's frames
  /// passed over for want of a partner within the tolerance); empty: nothing to say.
  virtual std::vector<std::string> Notes() const { return {}; }
};

/// Where every camera of a source sits: T_world_camera for each camera name.
struct CameraExtrinsics {
  std::string name;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
};

/// Wraps `source` so that its frames carry the given extrinsics, matched by camera name. Throws
/// std::invalid_argument when a camera of the source is not in `rig` (naming both sides:
/// "rig FILE has no camera 'X' (the source's cameras: a, b; the rig's: c, d)"). `rig_name` is
/// the rig file for messages.
std::unique_ptr<FrameSource> ApplyExtrinsics(std::unique_ptr<FrameSource> source,
                                             const std::vector<CameraExtrinsics>& rig,
                                             const std::string& rig_name);

/// Several sources as one: each Next() takes one set from every source and joins their frames
/// (cameras in the order of the sources); the set's time is the first source's. Ends when any
/// source ends. Camera names must be unique across the sources (std::invalid_argument).
std::unique_ptr<FrameSource> CombineSources(std::vector<std::unique_ptr<FrameSource>> sources);

}  // namespace armsight::sources
