// The obstacle detector (control/obstacle_detector.hpp): Detect and Separate on an R200 frame
// pair of the paper's rig with a ball beside the robot (rendered once, outside the timed loop),
// default config (pixel_stride 2); and, as the baseline in the same run, the back-projection
// alone (tracker::BackProject with the same stride and workspace) that Detect starts from.
//   taskset -c 0 build/bin/armsight_benchmarks --benchmark_filter='Obstacle|BackProject'
// Counters: observed (workspace points), clusters, points (kept voxels), distance_m.
#include "benchmark_world.hpp"
#include "control/obstacle_detector.hpp"
#include "tracker/back_projection.hpp"

#include <benchmark/benchmark.h>

namespace armsight::control {
namespace {

const Eigen::VectorXd& Pose() {
  static const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
  return q;
}

tracker::test::RenderedWorld& World() { return tracker::bench::PaperRigWorld(); }

/// The frame pair with an 8 cm ball 35 cm in +x of the forearm's origin (towards the front
/// camera, seen by both; its surface about 5 cm from the wrist); the shared world is left as it
/// was.
const tracker::FrameSet& Frames() {
  static const tracker::FrameSet frames = [] {
    tracker::test::RenderedWorld& w = World();
    const LinkPoses T = ForwardKinematics(w.robot(), Pose());
    const Eigen::Vector3d from = T[w.robot().LinkIndex("link_4")].translation();
    sim::Obstacle ball;
    ball.name = "ball";
    ball.shape = sim::Shape::Sphere(0.08);
    ball.T_world_object =
        Eigen::Translation3d(from + Eigen::Vector3d(0.35, 0, 0)) * Eigen::Isometry3d::Identity();
    w.environment().obstacles = {ball};
    w.RebuildScene();
    tracker::FrameSet f = w.Render(Pose(), 0, 7);
    w.environment().obstacles.clear();
    w.RebuildScene();
    return f;
  }();
  return frames;
}

KnownObject Table() {
  KnownObject t;
  t.name = "table";
  t.T_base_object = World().environment().table.T_world_table();
  t.size = World().environment().table.size;
  return t;
}

void BM_ObstacleDetectAndSeparate(benchmark::State& state) {
  const tracker::FrameSet& frames = Frames();
  const ObstacleDetector detector(World().robot(), {Table()}, ObstacleConfig{});
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  ObstacleCloud cloud;
  Separation s;
  for (auto _ : state) {
    cloud = detector.Detect(frames, Pose());
    s = detector.Separate(cloud, Pose(), qd);
    benchmark::DoNotOptimize(s.distance_m);
  }
  state.counters["observed"] = static_cast<double>(cloud.observed);
  state.counters["clusters"] = cloud.clusters;
  state.counters["points"] = static_cast<double>(cloud.points.size());
  state.counters["distance_m"] = s.distance_m;
}

void BM_BackProjectOnly(benchmark::State& state) {
  const tracker::FrameSet& frames = Frames();
  const ObstacleConfig c;
  tracker::BackProjectionConfig bp;  // as ObstacleDetector::Detect sets it
  bp.pixel_stride = c.pixel_stride;
  bp.workspace = c.workspace;
  bp.table_clearance_m = -1;
  size_t n = 0;
  for (auto _ : state) {
    const tracker::WorldCloud cloud = tracker::BackProject(frames, bp);
    n = cloud.size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["observed"] = static_cast<double>(n);
}

BENCHMARK(BM_ObstacleDetectAndSeparate)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BackProjectOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace armsight::control
