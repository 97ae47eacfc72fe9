#include "armsight/commands.hpp"
#include "armsight/cli_checks.hpp"
#include "armsight/progress_line.hpp"

#include "sources/openni2_recorder.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace armsight::cli {
namespace {

struct Args {
  std::string source;
  std::string out;
  long frames = 0;
  std::string speed = "1";
  double timeout_s = 5;
  std::string progress_name;  // set by the parent for a child process (one device of several)
};

// "record[ CAMERA]: N[/TOTAL] frames" as a ProgressLine. A child of a several-device recording
// (named) prints plain lines: several children share the terminal.
std::function<void(long)> RecordProgress(const std::string& name, long total) {
  auto line = std::make_shared<ProgressLine>(name.empty() && isatty(STDERR_FILENO));
  const std::string who = name.empty() ? "record" : "record " + name;
  return [line, who, total](long n) {
    line->Show(
        who + ": " + std::to_string(n) + (total > 0 ? "/" + std::to_string(total) : "") + " frames",
        n == total);
  };
}

// One child process: `armsight record` of one device, its stdout read through a pipe.
struct Child {
  sources::RecordTarget target;
  pid_t pid = -1;
  FILE* out = nullptr;
};

Child StartChild(const sources::RecordTarget& t, const Args& a) {
  std::vector<std::string> args = {
      "/proc/self/exe",  "record", "--source",  "openni2:" + t.uri,
      "--out",           t.file,   "--frames",  std::to_string(a.frames),
      "--speed",         a.speed,  "--timeout", std::to_string(a.timeout_s),
      "--progress-name", t.camera};
  int fds[2];
  if (::pipe(fds) != 0)
    throw std::runtime_error("record: cannot make a pipe for the process of '" + t.camera + "'");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("record: cannot start the process of '" + t.camera + "'");
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "armsight record: cannot run %s\n", argv[0]);
    ::_exit(127);
  }
  ::close(fds[1]);
  return {t, pid, ::fdopen(fds[0], "r")};
}

// Several devices: one process each (sources/openni2_recorder.hpp says why), in parallel.
sources::RecordSummary RecordInProcesses(const std::vector<sources::RecordTarget>& targets,
                                         const Args& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::filesystem::path dir = std::filesystem::path(targets.front().file).parent_path();
  std::filesystem::create_directories(dir);
  std::vector<Child> children;
  for (const auto& t : targets) children.push_back(StartChild(t, a));
  sources::RecordSummary sum;
  sum.frames = -1;
  std::string failed;
  for (Child& c : children) {
    std::string text;
    char buf[4096];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof(buf), c.out)) > 0) text.append(buf, n);
    std::fclose(c.out);
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    long frames = -1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
      std::sscanf(text.c_str(), "recorded %ld", &frames);
    if (frames < 0) {
      failed += (failed.empty() ? "'" : ", '") + c.target.camera + "'";
      continue;
    }
    sum.frames = sum.frames < 0 ? frames : std::min(sum.frames, frames);
    sum.cameras.push_back(c.target.camera);
    sum.files.push_back(c.target.file);
  }
  if (!failed.empty()) {
    throw std::runtime_error(a.source + ": the recording of " + failed +
                             " failed (its error above); the other cameras' files are complete");
  }
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace

void AddRecord(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "record",
      "Record OpenNI2 devices' depth streams into .oni files (OpenNI2's lossless recorder); "
      "several devices: one file per device, OUT_STEM/<camera>.oni, each recorded by a process of "
      "its own.");
  cmd->add_option("--source", args->source, "openni2:, openni2:any or openni2:DEVICE_URI")
      ->required();
  cmd->add_option("--out", args->out, "the .oni file")->required();
  cmd->add_option("--frames", args->frames,
                  "frames per device to record (0: until the devices stop delivering)")
      ->capture_default_str()
      ->check(IntegerBetween(0, 1000000000));
  cmd->add_option("--speed", args->speed,
                  "devices with a playback speed (the simulated device): 1 real time, S > 0, or "
                  "max: every frame, "
                  "as fast as they are made")
      ->capture_default_str();
  cmd->add_option("--timeout", args->timeout_s,
                  "s without a frame after which the devices have stopped")
      ->capture_default_str()
      ->check(Between(0.001, 86400));
  cmd->add_option("--progress-name", args->progress_name)
      ->group("");  // a child of a several-device recording
  cmd->callback([args] {
    const std::string scheme = "openni2:";
    if (args->source.compare(0, scheme.size(), scheme) != 0) {
      throw std::invalid_argument("--source: expected openni2:[URI|any], got '" + args->source +
                                  "'");
    }
    sources::RecordOptions o;
    o.device = args->source.substr(scheme.size());
    o.out = args->out;
    o.frames = args->frames;
    o.timeout_s = args->timeout_s;
    if (args->speed == "max") {
      o.speed = 0;
    } else {
      try {
        o.speed = std::stod(args->speed);
      } catch (const std::exception&) {
        throw std::invalid_argument("--speed: expected a number > 0 or max, got '" + args->speed +
                                    "'");
      }
      if (!(o.speed > 0) || !std::isfinite(o.speed))
        throw std::invalid_argument("--speed: expected a number > 0 or max, got '" + args->speed +
                                    "'");
    }
    sources::RecordSummary s;
    if (args->progress_name.empty()) {
      const std::vector<sources::RecordTarget> targets = sources::PlanRecording(o);
      if (targets.size() > 1) {
        s = RecordInProcesses(targets, *args);
      } else {
        o.device = targets.front().uri;
        s = sources::RecordOni(o, RecordProgress("", o.frames));
      }
    } else {
      s = sources::RecordOni(o, RecordProgress(args->progress_name, o.frames));
    }
    std::printf("recorded %ld frame set(s) of %zu camera(s) in %.1f s (%.1f sets/s)\n", s.frames,
                s.cameras.size(), s.seconds, s.seconds > 0 ? s.frames / s.seconds : 0.0);
    for (size_t i = 0; i < s.files.size(); ++i)
      std::printf("  %s: %s\n", s.cameras[i].c_str(), s.files[i].c_str());
  });
}

}  // namespace armsight::cli
