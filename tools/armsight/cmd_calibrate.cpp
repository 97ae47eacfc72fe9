#include "armsight/commands.hpp"
#include "armsight/cli_checks.hpp"
#include "armsight/progress_line.hpp"

#include "harness/jobs/calibrate_job.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace armsight::cli {

void AddCalibrate(CLI::App& app) {
  struct Args {
    std::string scenario;
    std::string out;
    harness::CalibrateOptions options;
    bool force = false;
    std::vector<std::string> set;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Estimate every camera's extrinsics from rendered frames with the paper's table-plane "
      "method (roll, pitch, height only) and with the robot as target (all six), and print "
      "them against the simulator's truth.");
  cmd->add_option("scenario", args->scenario, "scenario YAML (its rig and sensor noise are used)")
      ->required()
      ->check(InputFile());
  cmd->add_option("--out", args->out,
                  "folder for calibrated_rig.yaml (the estimate, in the rig format)");
  cmd->add_option("--poses", args->options.robot_poses,
                  "robot poses (trajectory samples) per camera")
      ->capture_default_str()
      ->check(IntegerBetween(1, 10));
  cmd->add_option("--perturb-mm", args->options.perturb_mm,
                  "start this far from the true position, mm")
      ->capture_default_str()
      ->check(Between(0, 1000));
  cmd->add_option("--perturb-deg", args->options.perturb_deg,
                  "start this far from the true orientation, deg")
      ->capture_default_str()
      ->check(Between(0, 180));
  AddSetOption(cmd, args->set);
  AddForce(cmd, args->force);
  cmd->callback([args] {
    const harness::Scenario s = harness::LoadScenario(args->scenario, args->set);
    std::optional<harness::OutputDir> dir;  // checked before the work, not after
    if (!args->out.empty()) dir.emplace(args->out, args->force);
    ProgressLine line;
    harness::CalibrateOptions options = args->options;
    options.progress = [&line, what = "calibrate " + s.name](int done, int total) {
      line.Show(CountProgress(what, "step", done, total, line.ElapsedSeconds()), done == total);
    };
    const auto result = harness::CalibrateScenario(s, options);
    std::printf("%-12s %-14s %9s %9s  %-26s %s\n", "camera", "method", "error mm", "error deg",
                "dof determined", "");
    for (const auto& r : result) {
      std::printf("%-12s %-14s %9.2f %9.3f  %-26s\n", r.camera.c_str(), "start (guess)",
                  r.nominal_error.translation_mm(), r.nominal_error.rotation_deg(), "");
      std::printf("%-12s %-14s %9.2f %9.3f  %-26s %s\n", r.camera.c_str(), "table plane",
                  r.plane_error.translation_mm(), r.plane_error.rotation_deg(),
                  r.plane_dofs.c_str(), r.plane_converged ? "" : "(did not converge)");
      std::printf("%-12s %-14s %9.2f %9.3f  %-26s %s\n", r.camera.c_str(), "robot target",
                  r.robot_error.translation_mm(), r.robot_error.rotation_deg(),
                  "x y z roll pitch yaw", r.robot_converged ? "" : "(did not converge)");
      if (!r.reason.empty()) std::printf("  %s\n", r.reason.c_str());
    }
    std::printf(
        "(a plane fixes only roll, pitch and height: x, y and yaw stay at the starting guess)\n");
    if (dir) {
      InOutputDir(*dir, [&](const std::string& folder) {
        harness::WriteCalibratedRig(
            (std::filesystem::path(folder) / "calibrated_rig.yaml").string(), s, result);
        return 0;
      });
      std::printf("wrote %s\n", (std::filesystem::path(args->out) / "calibrated_rig.yaml").c_str());
    }
  });
}

}  // namespace armsight::cli
