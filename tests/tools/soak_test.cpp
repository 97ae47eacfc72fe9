// Soak guards (docs/soak.md): memory and the work per frame must not grow with the length of a
// run. Counter- and RSS-based, no timing: the same still, noise-free scene for 4N frames; the
// resident set may not grow by more than a few kB per frame after the first N (a leaked depth
// image is 691 kB per camera and frame, a leaked link cloud ~100 kB), and the tracker's points
// and iterations per frame late in the run may not exceed those early on.
#include "harness/outputs/resources_csv.hpp"
#include "harness/jobs/run_job.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "harness/pipeline/tracking_loop.hpp"
#include "test_util.hpp"
#include "tracker/tracker_factory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <numeric>

#if defined(__SANITIZE_ADDRESS__)
#define ARMSIGHT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARMSIGHT_ASAN 1
#endif
#endif
#ifdef ARMSIGHT_ASAN
// AddressSanitizer keeps freed blocks in a quarantine (256 MB by default) before reusing them,
// so the resident set grows by everything freed; this empties it and returns free memory to the
// system (tools/sanitize.sh), so that the RSS below is again what the process holds.
extern "C" void __sanitizer_purge_allocator();
#endif

namespace armsight {
namespace {

double ResidentMbNow() {
#ifdef ARMSIGHT_ASAN
  __sanitizer_purge_allocator();
#endif
  return harness::ResidentMb();
}

double Mean(const std::vector<int>& v, size_t from, size_t to) {
  return std::accumulate(v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(to),
                         0.0) /
         static_cast<double>(to - from);
}

TEST(Soak, MemoryAndWorkPerFrameDoNotGrowWithRunLength) {
  constexpr long kN = 50;  // warm-up; then 3N more frames (R200 preset: 60 Hz)
  const harness::Scenario s = harness::LoadScenario(
      test::SourceDir() + "/scenarios/paper_2xr200_static.yaml",
      {"sensor.preset=ideal", "duration_s=" + std::to_string((4 * kN - 1) / 60.0)});
  harness::SimFrameSource source(s);
  ASSERT_EQ(source.frames(), 4 * kN);
  std::unique_ptr<tracker::Tracker> tracker = tracker::MakeTracker(s.robot, s.tracker.config);
  const Eigen::VectorXd q0 = source.truth().q;
  tracker->Reset(q0);
  std::vector<double> rss_mb;
  std::vector<int> iterations, points;
  harness::LoopOptions loop;
  loop.on_record = [&](const harness::FrameRecord& r, const tracker::FrameSet*,
                       const tracker::TrackResult*) {
    rss_mb.push_back(ResidentMbNow());
    iterations.push_back(r.iterations);
    points.push_back(r.points);
  };
  const harness::LoopResult result = harness::RunTrackingLoop(source, *tracker, q0, loop);
  ASSERT_TRUE(result.error.empty()) << result.error;
  ASSERT_EQ(rss_mb.size(), static_cast<size_t>(4 * kN));
  const double growth_kb_per_frame = (rss_mb.back() - rss_mb[kN - 1]) * 1024.0 / (3 * kN);
  EXPECT_LT(growth_kb_per_frame, 4.0) << "RSS " << rss_mb[kN - 1] << " MB at frame " << kN - 1
                                      << ", " << rss_mb.back() << " MB at frame " << 4 * kN - 1;
  // The same scene every frame: the same points; iterations late no more than early.
  EXPECT_GT(points[kN], 1000);
  EXPECT_EQ(points.back(), points[kN]);
  EXPECT_LE(Mean(iterations, 3 * kN, 4 * kN), Mean(iterations, kN, 2 * kN) + 0.5);
}

TEST(Soak, TheSoakScenarioIsHalfAnHourOfRealtimeOnALoopingTrajectory) {
  const harness::Scenario s =
      harness::LoadScenario(test::SourceDir() + "/scenarios/soak_30min.yaml");
  EXPECT_EQ(s.duration_s, 1800.0);
  EXPECT_TRUE(s.timing.realtime);
  EXPECT_EQ(harness::SimFrameSource::FrameCount(s), 54001);  // 30 Hz
}

TEST(Soak, ResourcesCsvSamplesEverySecondAndTheSummaryKeysAreMeasuredOnlyInRealtime) {
  test::TempDir dir;
  const harness::Scenario s =
      harness::LoadScenario(test::SourceDir() + "/scenarios/paper_2xr200_static.yaml",
                            {"sensor.preset=ideal", "duration_s=1.5"});
  harness::RunOptions options;
  options.overlays = 0;
  harness::RunScenario(s, dir.path().string(), options);
  const auto rows = test::ReadCsv(dir / "resources.csv");
  ASSERT_EQ(rows.size(), 4u);  // header; records 1, 60 (t = 0.983 s) and the last (91, t = 1.5 s)
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"t", "frame", "rss_mb", "wall_ms_per_frame",
                                      "tracker_ms_mean", "iterations_mean", "points_mean"}));
  EXPECT_EQ(rows[1][0], "0.000");
  EXPECT_EQ(rows[2][0], "0.983");
  EXPECT_EQ(rows[2][1], "59");
  EXPECT_EQ(rows[3][0], "1.500");
  EXPECT_GT(std::stod(rows[3][2]), 10.0);  // MB resident
  const auto j = nlohmann::json::parse(test::ReadText(dir / "summary.json"));
  EXPECT_TRUE(j.at("rss_growth_mb").is_null());  // lockstep: summary.json stays byte-identical
  EXPECT_TRUE(j.at("frame_ms_slope_per_min").is_null());
  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_TRUE(j.at("warnings").empty());
}

}  // namespace
}  // namespace armsight
