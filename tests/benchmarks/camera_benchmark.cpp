// A whole simulated camera frame (every view the sensor model needs, then its noise model):
// frames/s per preset at native resolution, the paper's pose.
//   build/bin/armsight_benchmarks --benchmark_filter=SimulatedCamera
// And what `armsight run` does per frame set (harness::SimFrameSource::Next): every camera of a
// scenario's rig, moving, captured on 1 or 2 threads.
//   build/bin/armsight_benchmarks --benchmark_filter=SimulatedFrameSet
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

void SimulatedCamera(benchmark::State& state, const std::string& rig_file) {
  static const RobotModel robot = LoadRobot(std::string(ARMSIGHT_SOURCE_DIR) + "/robots/irb120");
  const Environment env;
  Scene scene = BuildScene(robot, env);
  const auto rig = LoadRig(std::string(ARMSIGHT_SOURCE_DIR) + "/scenarios/rigs/" + rig_file);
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
      CaptureFrame(renderer, scene, pose, rig[0], 0.0, FrameSeed(1, 0, frame++)).depth.data());
  for (auto _ : state) {
    const CapturedFrame f =
        CaptureFrame(renderer, scene, pose, rig[0], 0.0, FrameSeed(1, 0, frame++));
    benchmark::DoNotOptimize(f.depth.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(rig[0].sensor.preset + " " + std::to_string(rig[0].intrinsics.width) + "x" +
                 std::to_string(rig[0].intrinsics.height));
}

BENCHMARK_CAPTURE(SimulatedCamera, r200, std::string("paper_2xr200.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(SimulatedCamera, kinect_v2, std::string("tof_2x.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// frames_per_s: camera frames (a frame set of two cameras is two); sets_per_s: frame sets.
void SimulatedFrameSet(benchmark::State& state, const std::string& scenario) {
  const harness::Scenario s = harness::LoadScenario(
      std::string(ARMSIGHT_SOURCE_DIR) + "/scenarios/" + scenario, {"duration_s=1000"});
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
  state.SetLabel(scenario + ", " + std::to_string(state.range(0)) + " thread(s)");
}

BENCHMARK_CAPTURE(SimulatedFrameSet, paper_2xr200, std::string("paper_2xr200.yaml"))
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK_CAPTURE(SimulatedFrameSet, tof_2x, std::string("tof_2x.yaml"))
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace
}  // namespace armsight::sim
