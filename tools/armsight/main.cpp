// armsight: simulation-and-test harness for depth-based robot joint tracking.
#include "armsight/commands.hpp"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"armsight: simulate depth cameras watching a robot, track its joints, score it.",
               "armsight"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "armsight 0.1.0");
  armsight::cli::AddFk(app);
  armsight::cli::AddDh(app);
  armsight::cli::AddModel(app);
  armsight::cli::AddRender(app);
  armsight::cli::AddRun(app);
  armsight::cli::AddRecord(app);
  armsight::cli::AddCalibrate(app);
  armsight::cli::AddSweep(app);
  armsight::cli::AddTrack(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a clean stop with its own exit code (track: Ctrl-C = 130)
    const auto subs = app.get_subcommands();
    std::cerr << "armsight" << (subs.empty() ? "" : " " + subs.front()->get_name()) << ": " << e.what() << "\n";
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    const auto subs = app.get_subcommands();
    std::cerr << "armsight" << (subs.empty() ? "" : " " + subs.front()->get_name())
              << ": error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
