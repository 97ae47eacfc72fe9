#pragma once
/// @file The tracking loop shared by `armsight run` and `armsight track`: sets from a FrameSource
/// into a Tracker, one FrameRecord per set.
///
/// Timing (docs/architecture.md, "Timing modes"):
///  - lockstep: every set is tracked.
///  - realtime: the tracker's measured compute time x slowdown decides when it is free again;
///    sets that arrive while it is busy are passed over (FrameSource::Skip, not even rendered or
///    decoded) and recorded as dropped; at each set the estimate is the last one finished by
///    then, predicted to the set's time (LoopOptions::predict). Only sources that know their
///    next time stamp (PeekTime) can be emulated so; a live camera is tracked as it delivers
///    (its own frame drops are real).

#include "harness/pipeline/frame_record.hpp"
#include "sources/frame_source.hpp"
#include "tracker/tracker.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace armsight::harness {

struct LoopOptions {
  bool realtime = false;
  double slowdown = 1.0;
  /// Realtime: an estimate is used this long after its update finished (a frame latency
  /// between capture and delivery; lockstep scores it against the truth that much later instead).
  double latency_s = 0;
  /// Publish (and score) each estimate predicted to the time it is used, by the tracker's
  /// motion model (tracker/estimate_prediction.hpp), its std grown accordingly; FrameRecord
  /// keeps the estimate as it finished (q_stale). Realtime: used at the set's time stamp;
  /// lockstep: `use_delay_s` after it.
  bool predict = true;
  double use_delay_s = 0;
  Eigen::VectorXd lower, upper;  ///< rad, the joint limits a prediction stays within (empty: none)
  /// The ground truth of the set just produced or passed over (nullopt: none).
  std::function<std::optional<Eigen::VectorXd>(long index, double t)> truth;
  /// A prior for the update (simulated encoders), given the set's truth; nullopt: none.
  std::function<std::optional<tracker::Prior>(const std::optional<Eigen::VectorXd>& q_true)> prior;
  /// Called with every record as soon as it is complete; `set` and `result` when the tracker
  /// ran on it (nullptr when dropped). Writers that stream rows hook in here.
  std::function<void(const FrameRecord&, const tracker::FrameSet* set,
                     const tracker::TrackResult* result)>
      on_record;
  /// Polled before every set: true stops the loop (Ctrl-C).
  std::function<bool()> stop;
};

struct LoopResult {
  std::vector<FrameRecord> records;
  /// Empty when the source ended normally; else what failed (the source or the tracker), with
  /// every record before the failure kept.
  std::string error;
  bool stopped = false;  ///< LoopOptions::stop asked to stop
};

/// Runs `tracker` (already Reset to the start pose `q0`) over `source` to its end.
LoopResult RunTrackingLoop(sources::FrameSource& source, tracker::Tracker& tracker,
                           const Eigen::VectorXd& q0, const LoopOptions& options);

}  // namespace armsight::harness
