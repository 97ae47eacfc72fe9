// armsight: simulation-and-test harness for depth-based robot joint tracking.
#include "armsight/commands.hpp"
#include "harness/outputs/provenance.hpp"
#include "sim/render/frame_memory.hpp"

#include <csignal>
#include <iostream>
#include <new>

int main(int argc, char** argv) {
  armsight::harness::SetCommandLine(argc, argv);  // summary.json's provenance.command_line
  armsight::sim::KeepFrameMemory();  // every frame's views reused, not page-faulted in again
  CLI::App app{"armsight: simulate depth cameras watching a robot, track its joints, score it.",
               "armsight"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "armsight " + armsight::harness::ArmsightVersion());
  armsight::cli::AddFk(app);
  armsight::cli::AddDh(app);
  armsight::cli::AddModel(app);
  armsight::cli::AddRender(app);
  armsight::cli::AddRun(app);
  armsight::cli::AddRecord(app);
  armsight::cli::AddCalibrate(app);
  armsight::cli::AddSensor(app);
  armsight::cli::AddSweep(app);
  armsight::cli::AddTrack(app);
  // A file-size limit (ulimit -f) or a full disk is a write error with a message, not a signal.
  std::signal(SIGXFSZ, SIG_IGN);
  const auto command = [&app] {
    const auto subs = app.get_subcommands();
    return std::string("armsight") + (subs.empty() ? "" : " " + subs.front()->get_name());
  };
  try {
    app.parse(argc, argv);
  } catch (
      const CLI::RuntimeError& e) {  // a clean stop with its own exit code (track: Ctrl-C = 130)
    const auto subs = app.get_subcommands();
    std::cerr << "armsight" << (subs.empty() ? "" : " " + subs.front()->get_name()) << ": "
              << e.what() << "\n";
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // As every other error (docs/architecture.md): one line, the command named, exit code 1.
    std::cerr << command() << ": error: " << e.what() << " (see " << command() << " --help)\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << command()
              << ": error: out of memory (a size or count too large for this machine?)\n";
    return 1;
  } catch (const std::exception& e) {
    const auto subs = app.get_subcommands();
    std::cerr << "armsight" << (subs.empty() ? "" : " " + subs.front()->get_name())
              << ": error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
