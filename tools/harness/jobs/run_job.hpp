#pragma once
/// @file `armsight run`: a scenario's cameras feed a tracker, frame by frame, and every estimate
/// is scored against the simulator's ground truth. The only place where sim and tracker meet.
///
/// Timing (docs/architecture.md): the frame clock is the first camera's rate; every camera
/// captures at each frame instant.
///  - lockstep: every frame is tracked and sim time waits for the tracker; deterministic.
///  - realtime: the tracker's measured compute time x slowdown decides when it is free again;
///    frames that arrive while it is busy are dropped (and not even rendered); at any frame the
///    estimate is the last one finished by then.

#include "harness/outputs/bag_export.hpp"
#include "harness/pipeline/run_health.hpp"
#include "harness/scenario/scenario.hpp"
#include "harness/pipeline/scoring.hpp"

#include <functional>
#include <string>
#include <vector>

namespace armsight::harness {

struct RunOptions {
  /// Frames of which an overlay picture (posed model over the captured depth) is written:
  /// the first, the middle and the last tracked frame by default.
  int overlays = 3;
  /// Called after every sim frame with (done, total).
  std::function<void(int, int)> progress;
  /// When given: whether the result can be trusted as a whole (also in summary.json `status`,
  /// `warnings` and report.md).
  RunHealth* health = nullptr;
  /// `--bag FILE.bag`: every tracked frame set, the truth and the estimate as a ROS 1 bag
  /// (harness/outputs/bag_export.hpp); committed when the run completes.
  BagExportOptions bag;
};

/// The simulator (SimFrameSource) -> the tracking loop -> records -> scoring -> writers, as
/// `armsight track` does with other sources. Writes into `out_dir`: frames.csv, joints_rad.csv,
/// tcp_true.tum, tcp_est.tum, summary.json, timing.csv, report.md, plots/*.png and overlays/*.png
/// (see docs/scenarios.md "armsight run"). In lockstep mode frames.csv and summary.json hold no
/// measured times (their tracker_ms fields are empty / null) so that the same scenario and seed
/// give byte-identical files, but for summary.json's `provenance` (the command line, host, commit);
/// timing.csv has the measured times in both modes. Throws for files it cannot write or a scenario
/// the tracker rejects.
RunSummary RunScenario(const Scenario& scenario, const std::string& out_dir,
                       const RunOptions& options = {});

}  // namespace armsight::harness
