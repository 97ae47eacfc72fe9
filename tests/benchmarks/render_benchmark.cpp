// Rendering speed: frames/s at 640x480 with the bundled IRB 120 on a table: ABB's CAD
// (robots/irb120_cad, the default robot, about 40k triangles) and the procedural model
// (robots/irb120, about 2k), measured in the same run.
//   build/bin/armsight_benchmarks --benchmark_filter=Render
#include "robots/kinematics.hpp"
#include "robots/primitives.hpp"
#include "robots/urdf_loader.hpp"
#include "sim/render/renderer.hpp"

#include "sim/render/frame_memory.hpp"

#include <benchmark/benchmark.h>

namespace armsight::sim {
namespace {

struct Fixture {
  RobotModel robot;
  Scene scene;
  explicit Fixture(const std::string& robot_folder)
      : robot(LoadRobot(std::string(ARMSIGHT_SOURCE_DIR) + "/robots/" + robot_folder)) {
    scene.AddRobot(robot);
    Eigen::VectorXd q(6);
    q << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2;
    scene.SetRobotPoses(robot, ForwardKinematics(robot, q));
    SceneObject table;
    table.name = "table";
    table.label = kTableLabel;
    table.mesh = std::make_shared<const Mesh>(MakeBox({1.2, 0.8, 0.05}));
    table.T_world_object = Eigen::Translation3d(0.1, 0, -0.025) * Eigen::Isometry3d::Identity();
    scene.objects.push_back(table);
  }
};

void Render640x480(benchmark::State& state, const std::string& robot_folder, bool distorted) {
  const Fixture f(robot_folder);
  Renderer renderer;
  CameraIntrinsics K;  // 640x480, f = 525 px
  if (distorted) K.distortion = Distortion{-0.1, 0.02, 0, 0, 0};
  // The paper's layout: 1.5 m away, 0.65 m above the base, looking at the robot.
  const Eigen::Isometry3d T_world_camera = LookAt({1.06, -1.06, 0.65}, {0.1, 0, 0.35});
  size_t valid = 0;
  for (auto _ : state) {
    const DepthView v = renderer.Render(f.scene, K, T_world_camera);
    valid = 0;
    for (float d : v.depth) valid += d > 0;
    benchmark::DoNotOptimize(valid);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["valid_px"] = static_cast<double>(valid);
  state.counters["triangles"] = static_cast<double>(f.scene.TriangleCount());
}

BENCHMARK_CAPTURE(Render640x480, cad_pinhole, std::string("irb120_cad"), false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Render640x480, cad_brown_conrady, std::string("irb120_cad"), true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Render640x480, procedural_pinhole, std::string("irb120"), false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Render640x480, procedural_brown_conrady, std::string("irb120"), true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace armsight::sim

// As armsight's main(): the allocator setting every frame-simulating program makes.
int main(int argc, char** argv) {
  armsight::sim::KeepFrameMemory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
