// A whole simulated camera frame (every view the sensor model needs, then its noise model):
// frames/s per preset at native resolution, the paper's pose.
//   build/bin/armsight_benchmarks --benchmark_filter=SimulatedCamera
// And what `armsight run` does per frame set (harness::SimFrameSource::Next): every camera of a
// scenario's rig, moving, captured on 1 or 2 threads.
//   build/bin/armsight_benchmarks --benchmark_filter=SimulatedFrameSet
// `_physical`: the same on the physical sensor path (sensor.physics: true).
#include "harness/scenario/scenario.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "robots/kinematics.hpp"
#include "robots/urdf_loader.hpp"
#include "sim/cameras/camera_capture.hpp"
#include "sim/cameras/camera_rig.hpp"
#include "sim/render/scene_builder.hpp"

#include <benchmark/benchmark.h>

namespace armsight::sim {
namespace {

// robot_folder: robots/irb120_cad (ABB's CAD, the default) or robots/irb120 (procedural).
void SimulatedCamera(benchmark::State& state, const std::string& rig_file, bool physics,
                     const std::string& robot_folder) {
  const RobotModel robot = LoadRobot(std::string(ARMSIGHT_SOURCE_DIR) + "/robots/" + robot_folder);
  const Environment env;
  Scene scene = BuildScene(robot, env);
  auto rig = LoadRig(std::string(ARMSIGHT_SOURCE_DIR) + "/scenarios/rigs/" + rig_file);
  for (CameraConfig& c : rig) c.sensor.physical.enabled = physics;
  std::vector<const CameraConfig*> all;
  for (const CameraConfig& c : rig) all.push_back(&c);
  Eigen::VectorXd q(6);
  q << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2;
  const ScenePoser pose = [&](Scene& s, double t) {
    PoseScene(s, robot, ForwardKinematics(robot, q), env, t);
  };
  Renderer renderer;
  std::int64_t frame = 0;
  // One frame untimed first, as `run`'s capture threads are warm: the renderer's contexts, its
  // display lists and the views it hands out again (Renderer::Recycle).
  benchmark::DoNotOptimize(
      CaptureFrame(renderer, scene, pose, rig[0], 0.0, FrameSeed(1, 0, frame++), all).depth.data());
  for (auto _ : state) {
    const CapturedFrame f =
        CaptureFrame(renderer, scene, pose, rig[0], 0.0, FrameSeed(1, 0, frame++), all);
    benchmark::DoNotOptimize(f.depth.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(robot_folder + " " + rig[0].sensor.preset + (physics ? " physical " : " ") +
                 std::to_string(rig[0].intrinsics.width) + "x" +
                 std::to_string(rig[0].intrinsics.height));
}

// Each preset on ABB's CAD (the default robot) and on the procedural model (robots/irb120, about
// 2k triangles against the CAD's 40k, the baseline: `_procedural`). `_physical`: the physical
// path (sensor.physics: true): infrared images rendered and matched, or ToF correlation samples
// unwrapped; the other camera of the rig lights the scene too.
const bool kSimulatedCameraRegistered = [] {
  for (const auto& [robot, suffix] : {std::pair<std::string, std::string>{"irb120_cad", ""},
                                      std::pair<std::string, std::string>{"irb120", "_procedural"}})
    for (const auto& [name, rig] :
         {std::pair<std::string, std::string>{"r200", "paper_2xr200.yaml"},
          std::pair<std::string, std::string>{"kinect_v2", "tof_2x.yaml"}})
      for (const bool physics : {false, true})
        benchmark::RegisterBenchmark(
            ("SimulatedCamera/" + name + (physics ? "_physical" : "") + suffix).c_str(),
            SimulatedCamera, rig, physics, robot)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
  return true;
}();

// frames_per_s: camera frames (a frame set of two cameras is two); sets_per_s: frame sets.
// procedural: the scenario with the procedural robots/irb120 instead of its CAD robot.
void SimulatedFrameSet(benchmark::State& state, const std::string& scenario, bool physics,
                       bool procedural = false) {
  std::vector<std::string> set{"duration_s=1000"};
  if (physics) set.push_back("sensor.physics=true");
  if (procedural) set.push_back("robot.path=../robots/irb120");
  const harness::Scenario s =
      harness::LoadScenario(std::string(ARMSIGHT_SOURCE_DIR) + "/scenarios/" + scenario, set);
  harness::SimFrameSource source(s);
  source.SetCaptureThreads(static_cast<int>(state.range(0)));
  size_t cameras = 0;
  for (auto _ : state) {
    const std::optional<tracker::FrameSet> set = source.Next();
    cameras += set ? set->frames.size() : 0;
    benchmark::DoNotOptimize(set);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(cameras), benchmark::Counter::kIsRate);
  state.counters["sets_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(scenario + (physics ? " physical" : "") + (procedural ? " procedural" : "") +
                 ", " + std::to_string(state.range(0)) + " thread(s)");
}

BENCHMARK_CAPTURE(SimulatedFrameSet, paper_2xr200, std::string("paper_2xr200.yaml"), false)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK_CAPTURE(SimulatedFrameSet, tof_2x, std::string("tof_2x.yaml"), false)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK_CAPTURE(SimulatedFrameSet, paper_2xr200_physical, std::string("paper_2xr200.yaml"), true)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK_CAPTURE(SimulatedFrameSet, paper_2xr200_procedural, std::string("paper_2xr200.yaml"),
                  false, true)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace
}  // namespace armsight::sim
