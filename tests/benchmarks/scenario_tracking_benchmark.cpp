// The tracker on a scenario's own frames, as `armsight run` tracks them: the frame sets of the
// scenario's first second (SimFrameSource, captured once outside the timed loop), tracked in
// order from the scenario's start pose with the scenario's tracker settings.
// simulating:0 tracks them back to back, so the tracker's data stays in the caches.
// simulating:1 first simulates a frame set, untimed, before each update, as run does; its views
// evict part of the tracker's data from the caches. Its time per update (median_ms, the median
// of TrackResult::time_ms) is then what `run` writes as tracker_ms in timing.csv for the same
// frames, and the two can be compared in one session:
//   taskset -c 0 build/bin/armsight_benchmarks --benchmark_filter='ScenarioTracking.*threads:1'
//   taskset -c 0 build/bin/armsight run scenarios/paper_2xr200.yaml --set duration_s=1 --out M
// threads:2 gives the tracker two threads (tracker.articulated.threads; not pinned to a core):
//   build/bin/armsight_benchmarks --benchmark_filter='ScenarioTracking.*simulating:1'
//   build/bin/armsight run scenarios/paper_2xr200.yaml --set duration_s=1 --out M
//   (for threads:2 add --set tracker.articulated.threads=2)
#include "harness/scenario/scenario.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "tracker/tracker_factory.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace armsight::harness {
namespace {

void ScenarioTracking(benchmark::State& state, const std::string& scenario) {
  const Scenario s =
      LoadScenario(std::string(ARMSIGHT_SOURCE_DIR) + "/scenarios/" + scenario, {"duration_s=1"});
  std::vector<tracker::FrameSet> frames;
  Eigen::VectorXd q0;
  {
    SimFrameSource source(s);
    q0 = source.truth().q;
    while (std::optional<tracker::FrameSet> set = source.Next()) frames.push_back(std::move(*set));
  }
  tracker::TrackerConfig config = s.tracker.config;
  config.articulated.threads = static_cast<int>(state.range(1));
  const std::unique_ptr<tracker::Tracker> tracker = tracker::MakeTracker(s.tracker_robot, config);
  std::vector<double> ms;
  // With range(0) = 1, a second simulator of the scenario (which never runs out of frames)
  // captures a frame set before each update, untimed: its views pass through the caches, as in
  // run, and evict part of what the tracker keeps there.
  const Scenario endless = LoadScenario(std::string(ARMSIGHT_SOURCE_DIR) + "/scenarios/" + scenario,
                                        {"duration_s=100000"});
  const std::unique_ptr<SimFrameSource> simulator =
      state.range(0) > 0 ? std::make_unique<SimFrameSource>(endless) : nullptr;
  size_t k = 0;
  for (auto _ : state) {
    if (k % frames.size() == 0) {  // the run's start again: its start pose, a fresh filter
      state.PauseTiming();
      tracker->Reset(q0);
      state.ResumeTiming();
    }
    if (simulator) {  // what run does between two updates: the next frame set is simulated
      state.PauseTiming();
      benchmark::DoNotOptimize(simulator->Next());
      state.ResumeTiming();
    }
    const tracker::TrackResult r = tracker->Update(frames[k++ % frames.size()]);
    ms.push_back(r.time_ms);
    benchmark::DoNotOptimize(r.q.data());
  }
  std::nth_element(ms.begin(), ms.begin() + static_cast<long>(ms.size() / 2), ms.end());
  state.counters["median_ms"] = ms.empty() ? 0 : ms[ms.size() / 2];
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(scenario + ", first second, " + std::to_string(frames.size()) + " frame sets");
}

BENCHMARK_CAPTURE(ScenarioTracking, paper_2xr200, std::string("paper_2xr200.yaml"))
    ->ArgNames({"simulating", "threads"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace armsight::harness
