#pragma once
/// @file The sweep engine: runs a sweep's grid (or one shard of it) as child processes
/// (`RUNNER run SCENARIO --out DIR/runs/ID --set k=v ... --quiet`, N at once), appending one row
/// per finished run to DIR/sweep.csv (one write() and fdatasync() per row on an O_APPEND
/// descriptor, cut back to its old length when the write fails (a full disk, a file size limit);
/// or a temporary file, fsync() and rename() when the header changes; so a kill -9 or a full disk
/// never leaves a partial or duplicated row); `resume` skips the runs that already have a row and
/// drops a cut-short last line (SweepOutcome::notes says so). A failed run is a row too (status
/// "failed (exit N)", "failed (signal 9)"), so a resumed sweep does not redo it; a run that exits
/// with 4 (`armsight run`: degraded) is a row with its summary and status "degraded".
/// Each run writes into DIR/runs/ID (it owns that folder, harness/outputs/output_dir.hpp); its
/// output goes to DIR/runs/ID.log while it runs and to DIR/runs/ID/log.txt when it ends; a failed
/// run's DIR/runs/ID.failed becomes DIR/runs/ID. Whatever an earlier attempt left of a run (the
/// folder, ID.partial-*, ID.failed, ID.log) is removed before it is redone. SIGINT/SIGTERM stop it
/// cleanly (children killed and waited for, no row for them). At the end sweep.csv is rewritten
/// in grid order, so an interrupted and resumed sweep ends byte-identical to an uninterrupted one
/// when the runs are deterministic.
///
/// sweep.csv columns: id, the axes (by name), seed, the summary columns (SummaryColumns() of the
/// first successful run; later runs fill those columns), status.

#include "harness/sweep/sweep_file.hpp"
#include "harness/sweep/sweep_csv.hpp"

#include <functional>
#include <string>
#include <vector>

namespace armsight::harness {

struct SweepProgress {
  int done = 0;   ///< runs of this shard with a row (including those found on resume)
  int total = 0;  ///< runs of this shard
  int running = 0;
  int failed = 0;
  double eta_s = -1;  ///< estimated seconds left (< 0: not known yet)
};

struct SweepOptions {
  std::string out_dir;
  std::string
      runner;    ///< the executable that understands `run SCENARIO --out DIR --set ... --quiet`
  int jobs = 1;  ///< child processes at once, @pre >= 1
  Shard shard;
  bool resume = false;
  /// Replace a non-empty out_dir (without resume): the earlier folder is renamed to
  /// `<out>.old-<pid>` and deleted when this sweep completes.
  bool force = false;
  /// Called when a run starts or ends and about once a second (may be empty).
  std::function<void(const SweepProgress&)> progress;
};

struct SweepOutcome {
  int grid_runs = 0;   ///< the whole grid
  int shard_runs = 0;  ///< this shard's part
  int skipped = 0;     ///< already had a row (resume)
  int ok = 0;          ///< finished now, successfully
  int failed = 0;      ///< finished now, failed
  int degraded = 0;    ///< of `ok`: finished with a degraded result (status "degraded")
  std::vector<std::string> degraded_ids;
  bool interrupted = false;  ///< stopped by SIGINT/SIGTERM; sweep.csv holds the finished runs
  std::vector<std::string> failed_ids;
  std::string csv_path;
  /// What resume found and mended, one line each (e.g. "DIR/sweep.csv:7: a cut-short last line
  /// was dropped (a sweep killed while writing it?); its run is redone").
  std::vector<std::string> notes;
};

/// Runs the sweep. Throws std::runtime_error for a non-empty out_dir without `resume` or
/// `force` ("--out 'X' is not empty (it holds N files); pass --resume to continue the sweep in it,
/// or --force to replace it"), a sweep.csv of another sweep or with a corrupt row (file:line),
/// a row that cannot be written (the sweep stops; sweep.csv keeps its whole rows), or a runner
/// that cannot be started.
SweepOutcome RunSweep(const SweepSpec& spec, const SweepOptions& options);

}  // namespace armsight::harness
