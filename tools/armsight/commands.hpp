#pragma once
// Each subcommand registers its options and its callback on the app.
#include <CLI/CLI.hpp>

namespace armsight::cli {
void AddCalibrate(CLI::App& app);
void AddDh(CLI::App& app);
void AddFk(CLI::App& app);
void AddModel(CLI::App& app);
void AddRecord(CLI::App& app);
void AddRender(CLI::App& app);
void AddRun(CLI::App& app);
void AddSweep(CLI::App& app);
void AddTrack(CLI::App& app);
}  // namespace armsight::cli
