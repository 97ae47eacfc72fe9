#include "armsight/commands.hpp"
#include "armsight/cli_checks.hpp"

#include "harness/scenario/robot_args.hpp"
#include "robots/dh_check.hpp"
#include "robots/robot_checks.hpp"
#include "robots/urdf_loader.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace armsight::cli {

void AddDh(CLI::App& app) {
  struct Args {
    std::string robot = harness::BundledRobotPath();
    std::string table;
    int samples = 1000;
    double tol_mm = 1e-6;
    double tol_deg = 1e-6;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "dh",
      "Check a Denavit-Hartenberg table against a URDF over random configurations. "
      "Exit code 0: they agree; 3: they do not.");
  cmd->add_option("--robot", args->robot, "robot folder (holding one URDF) or URDF file")
      ->capture_default_str();
  cmd->add_option("--table", args->table, "DH YAML (default: dh.yaml beside the robot's URDF)")
      ->check(InputFile());
  cmd->add_option("--samples", args->samples, "random configurations")
      ->capture_default_str()
      ->check(IntegerBetween(1, 1000000));
  cmd->add_option("--tol-mm", args->tol_mm, "position tolerance, mm")
      ->capture_default_str()
      ->check(Positive());
  cmd->add_option("--tol-deg", args->tol_deg, "rotation tolerance, degrees")
      ->capture_default_str()
      ->check(Positive());
  cmd->callback([args] {
    UrdfLoadOptions o;
    o.load_geometry = false;
    const RobotModel model = LoadRobot(args->robot, o);
    CheckTrackable(model);
    const std::string table_path =
        args->table.empty()
            ? (std::filesystem::path(FindUrdf(args->robot)).parent_path() / "dh.yaml").string()
            : args->table;
    const DhCheckResult r = CheckDhAgainstModel(LoadDhTable(table_path), model, args->samples);
    const double deg = 180.0 / M_PI;
    std::printf("DH table %s\nvs URDF %s, %d random configurations within the limits\n\n",
                table_path.c_str(), model.source.c_str(), r.samples);
    std::printf("row  frame drift on its link     joint axis vs URDF\n");
    std::printf("     position mm  rotation deg   offset mm  angle deg\n");
    for (size_t i = 0; i < r.attachment_position_error.size(); ++i) {
      std::printf("%3zu  %11.3g  %12.3g   %9.3g  %9.3g\n", i + 1,
                  r.attachment_position_error[i] * 1e3, r.attachment_rotation_error[i] * deg,
                  r.axis_offset_error[i] * 1e3, r.axis_angle_error[i] * deg);
    }
    if (!std::isnan(r.tool_position_error)) {
      std::printf("tool frame: %.3g mm, %.3g deg\n", r.tool_position_error * 1e3,
                  r.tool_rotation_error * deg);
    }
    const bool ok = r.Agrees(args->tol_mm * 1e-3, args->tol_deg / deg);
    std::printf("\nworst: %.3g mm, %.3g deg -> %s\n", r.max_position_error * 1e3,
                r.max_rotation_error * deg, ok ? "AGREES" : "DOES NOT AGREE");
    if (!ok) throw CLI::RuntimeError(3);
  });
}

}  // namespace armsight::cli
