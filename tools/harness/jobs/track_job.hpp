#pragma once
/// @file `armsight track`: a tracker on frames from outside the simulator (OpenNI2 cameras,
/// `.oni` recordings, `dir:` folders, ROS bags), through the same loop, records and writers as
/// `armsight run`. When the source carries ground truth (a `dir:` folder with `truth.csv`, a bag
/// with `/joint_states`), it is scored exactly as `run` scores against the simulator.

#include "harness/pipeline/run_health.hpp"
#include "harness/pipeline/scoring.hpp"
#include "sources/source_uri.hpp"

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace armsight::harness {

struct TrackOptions {
  std::vector<std::string> sources;  ///< URIs (sources/source_uri.hpp), one camera set each
  sources::SourceOptions source;
  std::string robot_path;  ///< folder or URDF (default: the bundled IRB 120)
  std::string tool_path;   ///< "" = none, "gripper" = the bundled gripper
  /// A rig file (the format `armsight calibrate` writes, or a render's cameras.yaml): the
  /// extrinsics of every source camera, matched by name. "" = the source's own (a `dir:` folder
  /// with cameras.yaml); an error when the source has none.
  std::string rig_path;
  std::string tracker_method = "articulated";
  /// `--set` overrides of tracker settings and scoring: "tracker.articulated.max_iterations=12",
  /// "scoring.joints=[1,2,3]" (harness/scenario/tracker_yaml.hpp).
  std::vector<std::string> set;
  /// The start pose, "q1,...,qn" in degrees (as `--start-q`); "" = the truth's first frame, else
  /// home.
  std::string start_q;
  std::string truth_path;  ///< ground truth CSV; "" = a `dir:` source's truth.csv, or a `bag:`
                           ///< source's joint_topic, when there is one
  /// A `bag:` source's sensor_msgs/JointState topic of the true joints (a real robot's
  /// encoders; harness/pipeline/bag_truth.hpp), scored against when the bag has it and no
  /// truth_path is given.
  std::string joint_topic = "/joint_states";
  int overlays = 2;  ///< overlay pictures: the first and the last tracked frame (0: none)
  std::function<void(const std::string& line, bool final)> progress;  ///< status lines
  std::function<bool()> stop;                                         ///< Ctrl-C
};

struct TrackSummary {
  RunSummary scores;
  bool has_truth = false;
  std::string truth_path;  ///< the ground truth scored against ("" = none)
  std::string start_from;  ///< where the start pose came from ("--start-q", "truth", "home")
  std::string error;       ///< what failed (the source, the tracker); "" = the source ended
  bool stopped = false;    ///< stopped on request (Ctrl-C)
  /// Cameras without a valid pixel, a tracker lost on every frame
  /// (harness/pipeline/run_health.hpp); summary.json `status` is "failed" (error), "interrupted"
  /// (stopped), else this one's.
  RunHealth health;
  std::string report_path;
};

/// Tracks, writing into `out_dir` (docs/track.md "armsight track"): estimates.csv (one row per
/// frame, each flushed when done), joints_rad.csv, tcp_est.tum, summary.json, report.md, plots/ and
/// overlays/; with ground truth also frames.csv, tcp_true.tum and the error plots. A source failing
/// part-way, or a stop, still writes everything (`error`/`stopped` say why it ended). Throws
/// std::runtime_error before the first frame for what cannot work at all: a source that cannot be
/// opened, a rig without one of the source's cameras, a bad setting.
TrackSummary TrackSources(const TrackOptions& options, const std::string& out_dir);

}  // namespace armsight::harness
