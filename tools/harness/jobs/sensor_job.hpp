#pragma once
/// @file `armsight sensor`: a sensor preset measured the way its real device's published figures
/// were measured (sim/sensors/sensor_figures.hpp), on the parametric and on the physical path:
/// plane depth RMS against distance beside the published curve, the error's correlation, holes by
/// angle and albedo; then the parametric model fitted to the physical path, and how close it is
/// after the fit.

#include <functional>
#include <string>

namespace armsight::harness {

struct SensorFiguresOptions {
  std::string preset = "realsense_r200";
  int frames = 2;  ///< seeds per point
  /// Called as (done, total) after each measured point.
  std::function<void(int, int)> progress;
};

/// Writes into out_dir: sensor_figures.csv (one row per measured point), fit.yaml (the
/// parametric overrides fitted to the physical path, as a scenario's `sensor:` block), report.md
/// and plots/{rms_vs_distance,fill_vs_angle,fill_vs_albedo}.png. Returns the report's path.
/// Throws std::invalid_argument for an unknown or ideal preset.
std::string WriteSensorFigures(const SensorFiguresOptions& options, const std::string& out_dir);

}  // namespace armsight::harness
