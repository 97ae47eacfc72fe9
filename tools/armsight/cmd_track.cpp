#include "armsight/commands.hpp"
#include "armsight/cli_checks.hpp"
#include "armsight/progress_line.hpp"

#include "harness/jobs/track_job.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace armsight::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnInterrupt(int) { g_stop = true; }

}  // namespace

// Long (over ~80 lines) on purpose: a flat list of the subcommand's flags and its one callback;
// split, its --help text would be scattered.
void AddTrack(CLI::App& app) {
  struct Args {
    harness::TrackOptions o;
    std::string speed = "1";
    std::string mode;
    std::vector<std::string> camera_info;
    double sync_ms = 0;
    std::string out;
    bool quiet = false;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("track",
                                     "Track a robot in frames from outside the simulator: OpenNI2 "
                                     "cameras, .oni recordings, ROS 1 bags, folders "
                                     "written by `armsight render`, or TUM RGB-D sequences. Writes "
                                     "estimates.csv (one row per frame, flushed as it goes), "
                                     "joints_rad.csv, tcp_est.tum, summary.json, report.md, plots/ "
                                     "and overlays/ into --out; a source with ground truth (a "
                                     "render's truth.csv, a bag's /joint_states) is also scored as "
                                     "`armsight run` scores (frames.csv, tcp_true.tum, error "
                                     "plots). Ctrl-C stops and writes everything so far.");
  cmd->add_option("--source", args->o.sources,
                  "frame source, repeatable (one camera set each): openni2: (first device), "
                  "openni2:any (all), "
                  "openni2:DEVICE_URI, oni:FILE.oni, dir:FOLDER (a render, or a TUM RGB-D "
                  "sequence: FOLDER/depth.txt), "
                  "bag:FILE.bag (a ROS 1 bag)")
      ->required()
      ->take_all();
  cmd->add_option("--robot", args->o.robot_path,
                  "robot folder or URDF (default: the bundled IRB 120)");
  cmd->add_option("--tool", args->o.tool_path,
                  "tool mounted on tool0: a folder/URDF, or 'gripper' (the bundled one)");
  cmd->add_option("--rig", args->o.rig_path,
                  "rig file with every camera's extrinsics, matched by name (the format `armsight "
                  "calibrate` writes, "
                  "or a render's cameras.yaml); default for dir: sources: their cameras.yaml")
      ->check(InputFile());
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--tracker", args->o.tracker_method, "articulated or paper")
      ->capture_default_str();
  cmd->add_option("--set", args->o.set,
                  "override a tracker or scoring setting, KEY=VALUE as YAML (--set "
                  "tracker.articulated.max_iterations=12 "
                  "--set 'scoring.joints=[1,2,3,4,5]'); repeatable")
      ->take_all();
  cmd->add_option("--start-q", args->o.start_q,
                  "start pose, degrees q1,...,qn (default: the ground truth's first frame when "
                  "there is one, else home)");
  cmd->add_option("--truth", args->o.truth_path,
                  "ground truth CSV (frame,camera,t,q_true_1..n in degrees; default: a dir: "
                  "source's truth.csv)")
      ->check(InputFile());
  cmd->add_option("--speed", args->speed,
                  "recordings and simulated devices: playback speed (1 = real time), or 'max' = "
                  "every frame, as fast as "
                  "the tracker takes them")
      ->capture_default_str();
  cmd->add_option("--start-frame", args->o.source.start_frame, "recordings: start at this frame")
      ->check(IntegerBetween(0, 1000000000));
  cmd->add_option("--depth-mode", args->mode,
                  "OpenNI2 devices: WIDTHxHEIGHT@FPS, e.g. 640x480@30 (default: the device's)");
  cmd->add_option(
         "--camera-info", args->camera_info,
         "CAMERA=FILE: intrinsics of that camera from a camera_info YAML instead of the device's "
         "field of view (a TUM "
         "RGB-D folder without a camera_info.yaml needs it; CAMERA: the folder's name); repeatable")
      ->take_all();
  cmd->add_option("--depth-topic", args->o.source.depth_topics,
                  "bags: a depth image topic to track (16UC1 mm or 32FC1 m), repeatable; default: "
                  "every depth topic, "
                  "each camera named by its topic's first name")
      ->take_all();
  cmd->add_option("--joint-topic", args->o.joint_topic,
                  "bags: the sensor_msgs/JointState topic of the true joints to score against ('' "
                  "= do not score)")
      ->capture_default_str();
  cmd->add_option("--sync-tolerance", args->sync_ms,
                  "bags with several cameras: a frame set takes each other camera's image nearest "
                  "to the first camera's "
                  "within this many ms (default: half the first camera's frame interval)")
      ->check(Between(0.001, 1e6));
  cmd->add_option("--timeout", args->o.source.timeout_s,
                  "a source that delivers no frame for this many seconds has failed")
      ->capture_default_str()
      ->check(Between(0.001, 86400));
  cmd->add_option("--overlays", args->o.overlays,
                  "overlay pictures: 1 = the first tracked frame, 2 = also the last")
      ->capture_default_str()
      ->check(IntegerBetween(0, 2));
  cmd->add_flag("--quiet", args->quiet, "no progress lines and no summary on stdout");
  AddForce(cmd, args->force);
  cmd->callback([args] {
    harness::TrackOptions& o = args->o;
    o.source.sync_tolerance_s = args->sync_ms * 1e-3;
    if (args->speed == "max") {
      o.source.speed = 0;
    } else {
      try {
        size_t used = 0;
        o.source.speed = std::stod(args->speed, &used);
        if (used != args->speed.size() || !(o.source.speed > 0) || !std::isfinite(o.source.speed))
          throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw std::invalid_argument("--speed: expected a number > 0 or 'max', got '" + args->speed +
                                    "'");
      }
    }
    if (!args->mode.empty()) {
      int w = 0, h = 0;
      double fps = 0;
      char x = 0, at = 0;
      if (std::sscanf(args->mode.c_str(), "%d%c%d%c%lf", &w, &x, &h, &at, &fps) != 5 || x != 'x' ||
          at != '@' || w <= 0 || h <= 0 || w > 16384 || h > 16384 || !(fps > 0) || fps > 10000) {
        throw std::invalid_argument(
            "--depth-mode: expected WIDTHxHEIGHT@FPS (e.g. 640x480@30), got '" + args->mode + "'");
      }
      o.source.width = w, o.source.height = h, o.source.fps = fps;
    }
    for (const auto& ci : args->camera_info) {
      const size_t eq = ci.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == ci.size()) {
        throw std::invalid_argument("--camera-info: expected CAMERA=FILE, got '" + ci + "'");
      }
      o.source.camera_info[ci.substr(0, eq)] = ci.substr(eq + 1);
    }
    if (!args->quiet) {
      o.progress = [line = std::make_shared<ProgressLine>()](const std::string& text, bool final) {
        line->Show(text, final);
      };
    }
    g_stop = false;
    std::signal(SIGINT, OnInterrupt);
    std::signal(SIGTERM, OnInterrupt);
    o.stop = [] { return g_stop.load(); };
    harness::OutputDir dir(args->out, args->force);
    // A source that fails part-way is a failed run (kept as <out>.failed); Ctrl-C is a complete
    // but interrupted one (committed, summary.json "status": "interrupted").
    const harness::TrackSummary t = InOutputDir(dir, [&](const std::string& folder) {
      harness::TrackSummary r = harness::TrackSources(o, folder);
      if (!r.error.empty()) {
        throw std::runtime_error(r.error + " (the " + std::to_string(r.scores.frames) +
                                 " frame(s) before are written to " + dir.failed_path() + ")");
      }
      return r;
    });
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    for (const auto& w : t.health.warnings)
      std::fprintf(stderr, "armsight track: warning: %s\n", w.c_str());
    if (!args->quiet) {
      const harness::RunSummary& s = t.scores;
      std::printf(
          "%d frames, %d tracked, %d without observation, %d lost event(s); tracker median %.2f "
          "ms\n",
          s.frames, s.frames_tracked, s.frames_no_observation, s.lost_events, s.tracker_ms_median);
      if (t.has_truth) {
        std::printf("joint RMS deg:");
        for (double v : s.joint_rms_deg) std::printf(" %.3f", v);
        std::printf("  (mean of scored joints %.3f)\nTCP RMS %.2f mm, max %.2f mm\n",
                    s.joint_rms_deg_mean, s.tcp_rms_mm, s.tcp_max_mm);
      }
      std::printf("report: %s\n", (std::filesystem::path(args->out) / "report.md").c_str());
    }
    if (t.stopped)
      throw CLI::RuntimeError("stopped (Ctrl-C); everything up to then is written to " + args->out,
                              130);
    if (t.health.degraded()) {
      throw CLI::RuntimeError("degraded: " + std::to_string(t.health.warnings.size()) +
                                  " warning(s) above; summary.json has \"status\": \"degraded\"",
                              harness::kDegradedExitCode);
    }
  });
}

}  // namespace armsight::cli
