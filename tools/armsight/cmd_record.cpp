#include "armsight/commands.hpp"
#include "armsight/cli_checks.hpp"

#include "tracker/openni2_recorder.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace armsight::cli {

void AddRecord(CLI::App& app) {
  struct Args {
    std::string source;
    std::string out;
    long frames = 0;
    std::string speed = "1";
    double timeout_s = 5;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "record", "Record OpenNI2 devices' depth streams into .oni files (OpenNI2's lossless recorder); "
                "several devices: one file per device, OUT_STEM_<camera>.oni.");
  cmd->add_option("--source", args->source, "openni2:, openni2:any or openni2:DEVICE_URI")->required();
  cmd->add_option("--out", args->out, "the .oni file")->required();
  cmd->add_option("--frames", args->frames, "frame sets to record (0: until the devices stop delivering)")
      ->capture_default_str()
      ->check(IntegerBetween(0, 1000000000));
  cmd->add_option("--speed", args->speed,
                  "devices with a playback speed (the simulated device): 1 real time, S > 0, or max: every frame, "
                  "as fast as they are made")
      ->capture_default_str();
  cmd->add_option("--timeout", args->timeout_s, "s without a frame after which the devices have stopped")
      ->capture_default_str()
      ->check(Between(0.001, 86400));
  cmd->callback([args] {
    const std::string scheme = "openni2:";
    if (args->source.compare(0, scheme.size(), scheme) != 0) {
      throw std::invalid_argument("--source: expected openni2:[URI|any], got '" + args->source + "'");
    }
    tracker::RecordOptions o;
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
        throw std::invalid_argument("--speed: expected a number > 0 or max, got '" + args->speed + "'");
      }
      if (!(o.speed > 0) || !std::isfinite(o.speed)) throw std::invalid_argument("--speed: expected a number > 0 or max, got '" + args->speed + "'");
    }
    const bool tty = isatty(STDERR_FILENO);
    const tracker::RecordSummary s = tracker::RecordOni(o, [&](long n) {
      if (!tty) return;
      if (o.frames > 0) {
        std::fprintf(stderr, "\rrecord: %ld/%ld frame sets", n, o.frames);
      } else {
        std::fprintf(stderr, "\rrecord: %ld frame sets", n);
      }
    });
    if (tty) std::fprintf(stderr, "\n");
    std::printf("recorded %ld frame set(s) of %zu camera(s) in %.1f s (%.1f sets/s)\n", s.frames, s.cameras.size(), s.seconds,
                s.seconds > 0 ? s.frames / s.seconds : 0.0);
    for (size_t i = 0; i < s.files.size(); ++i) std::printf("  %s: %s\n", s.cameras[i].c_str(), s.files[i].c_str());
  });
}

}  // namespace armsight::cli
