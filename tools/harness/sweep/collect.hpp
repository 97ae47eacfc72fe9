#pragma once
/// @file A sweep on someone else's scheduler (docs/sweeps.md, "On a cluster"): `sweep --list`
/// prints one self-contained `armsight run` command per run, so that GNU parallel, a Slurm
/// array or Snakemake can schedule and retry single runs; `sweep --collect` then builds
/// sweep.csv (grid order, as `armsight sweep` writes it) from the run folders they filled.

#include "harness/sweep/sweep_file.hpp"
#include "harness/sweep/sweep_csv.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace armsight::harness {

/// The argument list of one run: RUNNER run BASE --out OUT/runs/ID --set k=v ... --quiet.
std::vector<std::string> RunArguments(const SweepSpec& spec, const SweepRun& run,
                                      const std::string& runner, const std::string& out_dir);

/// One shell line per run of `shard`, in grid order: `env LP_NUM_THREADS=N 'RUNNER' run ...`,
/// every path absolute and every argument quoted for a POSIX shell.
std::vector<std::string> SweepCommands(const SweepSpec& spec, const std::string& runner,
                                       const std::string& out_dir, const Shard& shard,
                                       int render_threads);

/// One sweep.csv row: id, axis values, seed, `summary`'s cells for `summary_columns`, status.
std::vector<std::string> SweepRow(const SweepRun& run, const nlohmann::json& summary,
                                  const std::vector<std::string>& summary_columns,
                                  const std::string& status);

struct CollectResult {
  SweepTable table;
  std::vector<std::string> missing;  ///< grid ids with no run folder
  int failed = 0;                    ///< rows with a failed status
};

/// Reads OUT/runs/ID/summary.json of every grid run: a row with status "ok" or "degraded" (its
/// summary's status); a run with only OUT/runs/ID.failed, or a summary.json that cannot be read,
/// a row "failed"; a run with neither, no row (`missing`). Writes OUT/sweep.csv atomically.
CollectResult CollectSweep(const SweepSpec& spec, const std::string& out_dir);

}  // namespace armsight::harness
