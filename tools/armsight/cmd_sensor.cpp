#include "armsight/commands.hpp"
#include "armsight/cli_checks.hpp"
#include "armsight/progress_line.hpp"

#include "harness/jobs/sensor_job.hpp"
#include "harness/outputs/output_dir.hpp"
#include "sim/sensors/sensor_model.hpp"

#include <cstdio>

namespace armsight::cli {

void AddSensor(CLI::App& app) {
  struct Args {
    harness::SensorFiguresOptions options;
    std::string out;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "sensor",
      "Measure a sensor preset the way its real device's published figures were measured (a "
      "plane: depth RMS against distance, holes by angle and albedo, the error's correlation), "
      "on the parametric and on the physical path (sensor.physics: true) beside the published "
      "curve; fit the parametric model to the physical one. Writes sensor_figures.csv, fit.yaml, "
      "report.md and plots/ into --out. See docs/physical_sensors.md.");
  std::string presets;
  for (const std::string& n : sim::SensorPresetNames())
    if (n != "ideal") presets += (presets.empty() ? "" : ", ") + n;
  cmd->add_option("preset", args->options.preset, "sensor preset: " + presets)->required();
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--frames", args->options.frames, "seeds per measured point")
      ->capture_default_str()
      ->check(IntegerBetween(1, 100));
  AddForce(cmd, args->force);
  cmd->callback([args] {
    harness::OutputDir dir(args->out, args->force);
    ProgressLine line;
    harness::SensorFiguresOptions options = args->options;
    options.progress = [&line, what = "sensor " + options.preset](int done, int total) {
      line.Show(CountProgress(what, "point", done, total, line.ElapsedSeconds()), done == total);
    };
    InOutputDir(dir, [&](const std::string& folder) {
      return harness::WriteSensorFigures(options, folder);
    });
    std::printf("report: %s/report.md\n", args->out.c_str());
  });
}

}  // namespace armsight::cli
