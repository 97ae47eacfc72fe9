#pragma once
/// @file `armsight run`'s report.md: what ran and what the tracker was told, the error against
/// the Cramér–Rao bounds (the model's and the one from the error as produced), the scores, the
/// plots, what the physical sensors saw (ir/), the overlays.

#include "harness/pipeline/run_health.hpp"
#include "harness/pipeline/scoring.hpp"
#include "harness/scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace armsight::harness {

/// Writes out/report.md from the run's results (`bound`: summary.json's "cramer_rao"; `stale`:
/// its "stale_estimate"; `closed_loop`: the closed loop's section, or ""). Pictures are linked
/// where their files exist under `out`. Throws std::runtime_error naming the file when it cannot
/// be written.
void WriteRunReport(const std::filesystem::path& out, const Scenario& s,
                    const std::vector<CameraBelief>& resolved, const RunSummary& sum,
                    const std::string& tracker, double rate,
                    const std::vector<std::string>& overlay_files, const RunHealth& health,
                    const nlohmann::ordered_json& bound, const nlohmann::ordered_json& stale,
                    const std::string& closed_loop, int tracker_threads);

}  // namespace armsight::harness
