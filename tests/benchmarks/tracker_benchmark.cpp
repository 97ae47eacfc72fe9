// The articulated tracker (tracker/articulated_tracker.hpp): Update rate on R200 frame pairs of
// the paper's rig (two 480x360 cameras at 90 deg), rendered once outside the timed loop; and the
// observation→model correspondence search on its own (distance field vs k-d tree).
//   taskset -c 0 build/bin/armsight_benchmarks --benchmark_filter=Articulated
// Counters: frames_per_s (rate), median_ms (of TrackResult::time_ms), iterations, points.
#include "benchmark_world.hpp"
#include "tracker/articulated_tracker.hpp"
#include "tracker/observation.hpp"
#include "tracker/tracker_factory.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace armsight::tracker {
namespace {

const Eigen::VectorXd& Pose() {
  static const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
  return q;
}
Eigen::VectorXd MovingQ(double t) {  // every joint at 90 deg/s, alternating directions
  static const Eigen::VectorXd dir = (Eigen::VectorXd(6) << 1, -1, 1, -1, 1, -1).finished();
  return Pose() + dir * (M_PI / 2 * t);
}

test::RenderedWorld& World() { return bench::PaperRigWorld(); }

// Ten R200 frame pairs at 30 Hz: the robot still (different noise), or moving at 90 deg/s.
const std::vector<FrameSet>& Frames(bool moving) {
  static const std::vector<FrameSet> still = [] {
    std::vector<FrameSet> f;
    for (int i = 0; i < 10; ++i) f.push_back(World().Render(Pose(), i / 30.0, 100 + i));
    return f;
  }();
  static const std::vector<FrameSet> move = [] {
    std::vector<FrameSet> f;
    for (int i = 0; i < 10; ++i) f.push_back(World().RenderMoving(MovingQ, i / 30.0, 200 + i));
    return f;
  }();
  return moving ? move : still;
}

enum Variant { kDefault = 0, kKdTree = 1, kObservationToModelOnly = 2 };

ArticulatedConfig ConfigOf(int variant) {
  ArticulatedConfig c;
  if (variant == kKdTree) c.search = CorrespondenceSearch::kKdTree;
  if (variant == kObservationToModelOnly) c.model_to_observation_weight = 0;
  return c;
}

void BM_ArticulatedTracker(benchmark::State& state, int variant, bool moving) {
  const std::vector<FrameSet>& frames = Frames(moving);
  ArticulatedTracker tracker(World().robot(), ConfigOf(variant));
  std::vector<double> ms;
  double points = 0, iterations = 0;
  size_t k = 0;
  for (auto _ : state) {
    if (k % frames.size() == 0) {  // back to the sequence's start: a known pose again
      state.PauseTiming();
      tracker.Reset(moving ? MovingQ(0) : Pose());
      state.ResumeTiming();
    }
    const TrackResult r = tracker.Update(frames[k++ % frames.size()]);
    ms.push_back(r.time_ms);
    points += r.points;
    iterations += r.iterations;
    benchmark::DoNotOptimize(r.q.data());
  }
  const double n = static_cast<double>(state.iterations());
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  state.counters["frames_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["median_ms"] = ms.empty() ? 0 : ms[ms.size() / 2];
  state.counters["points"] = points / n;
  state.counters["iterations"] = iterations / n;
}

BENCHMARK_CAPTURE(BM_ArticulatedTracker, still, kDefault, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_ArticulatedTracker, moving_90dps, kDefault, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_ArticulatedTracker, still_kdtree, kKdTree, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_ArticulatedTracker, still_obs_to_model_only, kObservationToModelOnly, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

/// Updates of the tracker `config` makes, over the ten frame pairs in turn, from the true pose.
void TrackFrames(benchmark::State& state, const TrackerConfig& config) {
  const std::vector<FrameSet>& frames = Frames(false);
  const std::unique_ptr<Tracker> tracker = MakeTracker(World().robot(), config);
  tracker->Reset(Pose());
  size_t k = 0;
  for (auto _ : state) {
    const TrackResult r = tracker->Update(frames[k++ % frames.size()]);
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Both trackers through the one interface (MakeTracker by name) on the same ten still R200 frame
// pairs, from the true pose: the ratio of the two frames_per_s is the speed-up of the
// articulated tracker over the paper's, measured in one run.
void BM_TrackerByName(benchmark::State& state, const char* method) {
  TrackerConfig config;
  config.method = method;
  TrackFrames(state, config);
}

BENCHMARK_CAPTURE(BM_TrackerByName, paper, "paper")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_TrackerByName, articulated, "articulated")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The articulated tracker as the bundled R200 scenarios configure it (paper_2xr200.yaml): the
// depth smoothed over each pixel's four neighbours (back_projection.smooth_depth). In the same
// run as the two above, its ratio to BM_TrackerByName/paper is the speed-up with that setting.
void BM_TrackerSmoothDepth(benchmark::State& state) {
  TrackerConfig config;
  config.method = "articulated";
  config.articulated.back_projection.smooth_depth = true;
  TrackFrames(state, config);
}
BENCHMARK(BM_TrackerSmoothDepth)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The articulated tracker on the same frames with `threads` threads for one update
// (ArticulatedConfig::threads; the same estimate for every count): against
// BM_TrackerByName/articulated (one thread), how an update scales. Not pinned to one core:
//   build/bin/armsight_benchmarks --benchmark_filter='TrackerByName/articulated|ArticulatedThreads'
void BM_ArticulatedThreads(benchmark::State& state) {
  TrackerConfig config;
  config.articulated.threads = static_cast<int>(state.range(0));
  TrackFrames(state, config);
}
BENCHMARK(BM_ArticulatedThreads)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The articulated tracker on the same frames without its confirmation probes and profile std
// (confirm_step_deg = 0): against BM_TrackerByName/articulated, what they cost.
void BM_ArticulatedWithoutProbes(benchmark::State& state) {
  TrackerConfig config;
  config.articulated.confirm_step_rad = 0;
  TrackFrames(state, config);
}
BENCHMARK(BM_ArticulatedWithoutProbes)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The articulated tracker on the same frames as it stopped and probed until 2026-12-17:
// the fit iterating down to the absolute step tolerance alone (step_tolerance_std = 0), the
// probes on every point (probe_observed_points = 0). Against BM_TrackerByName/articulated, what
// the two changes save.
void BM_ArticulatedAbsoluteStopsAllPointProbes(benchmark::State& state) {
  TrackerConfig config;
  config.articulated.step_tolerance_std = 0;
  config.articulated.probe_observed_points = 0;
  TrackFrames(state, config);
}
BENCHMARK(BM_ArticulatedAbsoluteStopsAllPointProbes)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The articulated tracker on the same frames with every residual's gradient at its nearest
// model point (ray_partner_max_shift_m = 0), as until 2026-12-17: against
// BM_TrackerByName/articulated, what the ray partner's extra lookup per observed point costs.
void BM_ArticulatedNearestPointGradient(benchmark::State& state) {
  TrackerConfig config;
  config.articulated.ray_partner_max_shift_m = 0;
  TrackFrames(state, config);
}
BENCHMARK(BM_ArticulatedNearestPointGradient)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// One observation→model association pass (every observed point against every link's search
// structure, posed at the true q), per search structure: the choice the tracker makes.
void BM_ArticulatedCorrespondences(benchmark::State& state, CorrespondenceSearch search) {
  ArticulatedConfig c;
  c.search = search;
  const RobotModel& robot = World().robot();
  const LinkModels models(robot, c);
  const Observation obs(Frames(false)[0], c);
  const LinkPoses T = ForwardKinematics(robot, Pose());
  std::vector<Eigen::Matrix3f> R;
  std::vector<Eigen::Vector3f> t;
  for (const LinkModel& m : models.models()) {
    R.push_back(T[m.link].linear().cast<float>());
    t.push_back(T[m.link].translation().cast<float>());
  }
  int found = 0;
  for (auto _ : state) {
    found = 0;
    for (const Eigen::Vector3f& p : obs.points()) {
      for (size_t m = 0; m < R.size(); ++m)
        found += models.Nearest(static_cast<int>(m), R[m].transpose() * (p - t[m])) >= 0;
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["points"] = static_cast<double>(obs.size());
  state.counters["us_per_pass"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(BM_ArticulatedCorrespondences, distance_field,
                  CorrespondenceSearch::kDistanceField)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ArticulatedCorrespondences, kdtree, CorrespondenceSearch::kKdTree)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
}  // namespace armsight::tracker
