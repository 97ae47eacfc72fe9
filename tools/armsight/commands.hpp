#pragma once
// Each subcommand registers its options and its callback on the app.
#include "harness/outputs/output_dir.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace armsight::cli {
void AddCalibrate(CLI::App& app);
void AddDh(CLI::App& app);
void AddFk(CLI::App& app);
void AddModel(CLI::App& app);
void AddRecord(CLI::App& app);
void AddRender(CLI::App& app);
void AddRun(CLI::App& app);
void AddSensor(CLI::App& app);
void AddSweep(CLI::App& app);
void AddTrack(CLI::App& app);

/// `--force` for a command that owns its --out (harness::OutputDir).
inline CLI::Option* AddForce(CLI::App* cmd, bool& force) {
  return cmd->add_flag(
      "--force", force,
      "replace a non-empty --out (the earlier result is replaced only when this run completes)");
}

/// Runs `job(folder)` with `folder` the fresh partial folder of `dir`: committed onto --out when
/// it returns, kept as `<out>.failed` (with FAILED holding the error) when it throws.
template <class Job>
auto InOutputDir(harness::OutputDir& dir, Job&& job) {
  try {
    auto result = job(dir.str());
    dir.Commit();
    return result;
  } catch (const std::exception& e) {
    dir.Fail(e.what());
    throw;
  }
}
}  // namespace armsight::cli
