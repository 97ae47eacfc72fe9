#include "armsight/commands.hpp"
#include "armsight/bag_options.hpp"
#include "armsight/cli_checks.hpp"
#include "armsight/progress_line.hpp"

#include "harness/jobs/run_job.hpp"
#include "harness/scenario/scenario.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace armsight::cli {

// Long (over ~80 lines) on purpose: a flat list of the subcommand's flags and its one callback;
// split, its --help text would be scattered.
void AddRun(CLI::App& app) {
  struct Args {
    std::string scenario;
    std::string out;
    std::vector<std::string> set;
    bool quiet = false;
    int overlays = 3;
    bool force = false;
    BagArgs bag;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run a scenario: simulated cameras feed the tracker frame by frame, every estimate is scored "
      "against the simulator's truth. Writes frames.csv, joints_rad.csv, tcp_true.tum, "
      "tcp_est.tum, summary.json, timing.csv, report.md, "
      "plots/ and overlays/ into --out.");
  cmd->add_option("scenario", args->scenario, "scenario YAML (e.g. scenarios/paper_2xr200.yaml)")
      ->required()
      ->check(InputFile());
  cmd->add_option("--out", args->out, "output folder")->required();
  AddSetOption(cmd, args->set);
  cmd->add_option("--overlays", args->overlays, "overlay pictures (first, ..., last tracked frame)")
      ->capture_default_str()
      ->check(IntegerBetween(0, 100));
  cmd->add_flag("--quiet", args->quiet, "no progress line and no summary on stdout");
  AddBagOptions(cmd, args->bag,
                "every tracked frame set, the true joints (/joint_states) and the estimate "
                "(/armsight/estimate/joint_states)");
  AddForce(cmd, args->force);
  cmd->callback([args] {
    const harness::Scenario s = harness::LoadScenario(args->scenario, args->set);
    harness::RunOptions options;
    options.overlays = args->overlays;
    if (!args->quiet) {
      options.progress = [line = std::make_shared<ProgressLine>(), name = "run " + s.name](
                             int done, int total) {
        line->Show(CountProgress(name, "frame", done, total, line->ElapsedSeconds()),
                   done == total);
      };
    }
    harness::RunHealth health;
    options.health = &health;
    options.bag = BagOptions(args->bag, args->force);
    harness::OutputDir dir(args->out, args->force);
    const harness::RunSummary r = InOutputDir(
        dir, [&](const std::string& folder) { return harness::RunScenario(s, folder, options); });
    // Warnings go to stderr even with --quiet: a sweep's log keeps them.
    for (const auto& w : health.warnings)
      std::fprintf(stderr, "armsight run: warning: %s\n", w.c_str());
    const std::string report = (std::filesystem::path(args->out) / "report.md").string();
    if (!args->quiet) {
      std::printf(
          "%s (%s, %s): %d frames, %d tracked, %d dropped, %d lost event(s), %d unconfirmed, %d "
          "confidently "
          "wrong (> %.0f deg, no flag)\n",
          s.name.c_str(), s.tracker.config.method.c_str(),
          s.timing.realtime ? "realtime" : "lockstep", r.frames, r.frames_tracked, r.frames_dropped,
          r.lost_events, r.frames_unconfirmed, r.frames_wrong_unflagged, harness::kWrongDeg);
      if (!args->bag.path.empty()) std::printf("bag: %s\n", args->bag.path.c_str());
      std::printf("joint RMS deg:");
      for (double v : r.joint_rms_deg) std::printf(" %.3f", v);
      std::printf(
          "  (mean of scored joints %.3f)\nTCP RMS %.2f mm, max %.2f mm; tracker median %.2f ms, "
          "p95 %.2f ms\nreport: %s\n",
          r.joint_rms_deg_mean, r.tcp_rms_mm, r.tcp_max_mm, r.tracker_ms_median, r.tracker_ms_p95,
          report.c_str());
    }
    if (health.degraded()) {
      throw CLI::RuntimeError("degraded: " + std::to_string(health.warnings.size()) +
                                  " warning(s) above; summary.json has \"status\": \"degraded\" (" +
                                  report + ")",
                              harness::kDegradedExitCode);
    }
  });
}

}  // namespace armsight::cli
