// The paper's tracker (per-link PCL ICP, Table IV): Update rate on R200 frame pairs of the
// paper's rig (two cameras at 90 deg), the robot still at a working pose, tracking from the true
// pose. The frames are rendered once, outside the timed loop.
//   build/bin/armsight_benchmarks --benchmark_filter=Paper
#include "benchmark_world.hpp"
#include "tracker/paper_icp_tracker.hpp"

#include <benchmark/benchmark.h>

#include <vector>

namespace armsight::tracker {
namespace {

const Eigen::VectorXd& Pose() {
  static const Eigen::VectorXd q =
      (Eigen::VectorXd(6) << 0.3, 0.25, -0.2, 0.4, 0.5, 0.3).finished();
  return q;
}

test::RenderedWorld& World() { return bench::PaperRigWorld(); }

// Eight R200 frame pairs of the still robot (different noise), rendered once.
const std::vector<FrameSet>& Frames() {
  static const std::vector<FrameSet> frames = [] {
    std::vector<FrameSet> f;
    for (int i = 0; i < 8; ++i) f.push_back(World().Render(Pose(), i / 30.0, 100 + i));
    return f;
  }();
  return frames;
}

void BM_PaperTracker(benchmark::State& state) {
  const std::vector<FrameSet>& frames = Frames();
  const Eigen::VectorXd& q = Pose();
  PaperIcpTracker tracker(World().robot());
  tracker.Reset(q);
  size_t k = 0;
  double points = 0, iterations = 0;
  for (auto _ : state) {
    const TrackResult r = tracker.Update(frames[k++ % frames.size()]);
    points += r.points;
    iterations += r.iterations;
    benchmark::DoNotOptimize(r.q.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["frames_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["points"] = points / n;
  state.counters["icp_iterations"] = iterations / n;
}

BENCHMARK(BM_PaperTracker)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The share of an Update spent before ICP: back-projection and the cloud filters of the config.
void BM_PaperTrackerPreprocessing(benchmark::State& state) {
  const std::vector<FrameSet>& frames = Frames();
  const PaperIcpConfig config;
  size_t k = 0;
  for (auto _ : state) {
    const FilteredCloud c = FilterCloud(
        BackProject(frames[k++ % frames.size()], config.back_projection), config.filter);
    benchmark::DoNotOptimize(c.points.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_PaperTrackerPreprocessing)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace
}  // namespace armsight::tracker
