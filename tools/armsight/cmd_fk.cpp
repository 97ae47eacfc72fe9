#include "armsight/commands.hpp"

#include "harness/outputs/fk_json.hpp"
#include "harness/scenario/joint_args.hpp"
#include "harness/scenario/robot_args.hpp"

#include <iostream>

namespace armsight::cli {

void AddFk(CLI::App& app) {
  struct Args {
    std::string robot = harness::BundledRobotPath();
    std::string tool;
    std::string q;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "fk", "Forward kinematics: pose of every link frame (base frame) as JSON on stdout.");
  cmd->add_option("--robot", args->robot, "robot folder (holding one URDF) or URDF file")
      ->capture_default_str();
  cmd->add_option("--tool", args->tool, "tool to mount on tool0: a folder/URDF, or 'gripper'");
  cmd->add_option("--q", args->q,
                  "joint angles in degrees, comma-separated, in URDF order (default: all zero); "
                  "start negative lists with '=': --q=-10,20,0,0,0,0");
  cmd->callback([args] {
    const RobotModel model = harness::LoadRobotWithTool(args->robot, args->tool, false);
    const Eigen::VectorXd q = args->q.empty() ? Eigen::VectorXd::Zero(model.dof())
                                              : harness::ParseJointValues(args->q, model);
    for (const auto& w : harness::LimitWarnings(model, q)) std::cerr << "warning: " << w << "\n";
    std::cout << harness::FkJson(model, ForwardKinematics(model, q)).dump(2) << "\n";
  });
}

}  // namespace armsight::cli
