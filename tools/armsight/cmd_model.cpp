#include "armsight/commands.hpp"
#include "armsight/cli_checks.hpp"

#include "harness/scenario/joint_args.hpp"
#include "harness/jobs/model_job.hpp"
#include "harness/scenario/robot_args.hpp"

#include <filesystem>
#include <iostream>

namespace armsight::cli {

void AddModel(CLI::App& app) {
  struct Args {
    std::string robot = harness::BundledRobotPath();
    std::string tool;
    std::string q;
    std::string out;
    double resolution_mm = 4.0;
    int view_subdivisions = 1;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "model",
      "Load a robot, sample its link point-cloud models, and write a report with "
      "fk.json, PCD clouds and a preview picture.");
  cmd->add_option("--robot", args->robot, "robot folder (holding one URDF) or URDF file")
      ->capture_default_str();
  cmd->add_option("--tool", args->tool, "tool to mount on tool0: a folder/URDF, or 'gripper'");
  cmd->add_option("--q", args->q, "joint angles in degrees for the posed cloud (default: zero)");
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--resolution", args->resolution_mm, "link-cloud point spacing, mm")
      ->capture_default_str()
      ->check(Between(0.5, 100));
  cmd->add_option("--views", args->view_subdivisions,
                  "view-sphere subdivisions (0: 12 views, 1: 42, 2: 162)")
      ->capture_default_str()
      ->check(IntegerBetween(0, 4));
  AddForce(cmd, args->force);
  cmd->callback([args] {
    const RobotModel model = harness::LoadRobotWithTool(args->robot, args->tool, true);
    harness::ModelReportOptions options;
    options.cloud.resolution = args->resolution_mm * 1e-3;
    options.cloud.view_subdivisions = args->view_subdivisions;
    options.q = args->q.empty() ? Eigen::VectorXd::Zero(model.dof())
                                : harness::ParseJointValues(args->q, model);
    for (const auto& w : harness::LimitWarnings(model, options.q))
      std::cerr << "warning: " << w << "\n";
    harness::OutputDir dir(args->out, args->force);
    InOutputDir(dir, [&](const std::string& folder) {
      return harness::WriteModelReport(model, options, folder);
    });
    std::cout << "wrote " << (std::filesystem::path(args->out) / "report.md").string() << "\n";
  });
}

}  // namespace armsight::cli
