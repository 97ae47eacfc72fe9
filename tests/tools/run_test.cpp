// `armsight run` (tools/harness/run_job.hpp): a short piece of the paper scenario tracked and
// scored, byte-identical outputs in lockstep, dropped frames in realtime with a slowdown, both
// trackers by name, and the CLI's --set and errors.
#include "harness/run_job.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace armsight::harness {
namespace {

using test::ReadText;
using test::TempDir;

std::string Paper() { return test::SourceDir() + "/scenarios/paper_2xr200.yaml"; }

nlohmann::json Summary(const std::string& dir) { return nlohmann::json::parse(ReadText(dir + "/summary.json")); }

int CsvRows(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  int n = -1;  // the header
  while (std::getline(f, line)) ++n;
  return n;
}

TEST(Run, LockstepIsScoredAndByteIdenticalForTheSameSeed) {
  TempDir dir;
  const Scenario s = LoadScenario(Paper(), {"duration_s=0.25"});
  RunOptions o;
  o.overlays = 1;
  const RunSummary a = RunScenario(s, dir / "a", o);
  RunScenario(s, dir / "b", o);
  const Scenario other = LoadScenario(Paper(), {"duration_s=0.25", "seed=2"});
  RunScenario(other, dir / "c", o);
  // 60 Hz cameras, t = 0 .. 0.25 s.
  EXPECT_EQ(a.frames, 16);
  EXPECT_EQ(a.frames_tracked, 16);
  EXPECT_EQ(a.frames_dropped, 0);
  EXPECT_EQ(CsvRows(dir / "a/frames.csv"), 16);
  EXPECT_EQ(ReadText(dir / "a/frames.csv"), ReadText(dir / "b/frames.csv"));
  EXPECT_EQ(ReadText(dir / "a/summary.json"), ReadText(dir / "b/summary.json"));
  EXPECT_NE(ReadText(dir / "a/frames.csv"), ReadText(dir / "c/frames.csv"));  // other noise
  const nlohmann::json j = Summary(dir / "a");
  for (const char* key : {"frames", "frames_tracked", "frames_dropped", "joint_rms_deg", "joint_max_deg", "tcp_rms_mm",
                          "tcp_max_mm", "tracker_ms_median", "tracker_ms_p95", "lost_events"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["tracker_ms_median"].is_null());  // lockstep: no measured time in summary.json
  EXPECT_EQ(j["joint_rms_deg"].size(), 6u);
  // The Cramér–Rao bound, sampled on every frame set of so short a run: joints 1-5 seen (a
  // finite bound below a degree), the measured RMS above it; the bare flange's roll (joint 6,
  // not scored) has no ratio.
  const nlohmann::json& crb = j["cramer_rao"];
  EXPECT_EQ(crb["frame_sets_sampled"], 16);
  ASSERT_EQ(crb["per_frame_set_deg"].size(), 6u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_GT(crb["per_frame_set_deg"][k].get<double>(), 1e-4) << k;
    EXPECT_LT(crb["per_frame_set_deg"][k].get<double>(), 1.0) << k;
  }
  EXPECT_TRUE(crb["rms_over_bound"][5].is_null());
  EXPECT_NE(ReadText(dir / "a/report.md").find("| Cramér–Rao bound, one frame set [deg] | RMS / bound |"), std::string::npos);
  // The articulated tracker on R200 frames from the known start: joints 1-3 well inside 0.2 deg.
  for (int k = 0; k < 3; ++k) EXPECT_LT(a.joint_rms_deg[k], 0.2) << "joint " << k + 1;
  EXPECT_LT(a.tcp_rms_mm, 3.0);
  EXPECT_EQ(a.lost_events, 0);
  // The header is the contract's.
  const std::string csv = ReadText(dir / "a/frames.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,q_true_1,q_true_2,q_true_3,q_true_4,q_true_5,q_true_6,q_est_1,q_est_2,q_est_3,q_est_4,q_est_5,q_est_6,"
            "err_1,err_2,err_3,err_4,err_5,err_6,tcp_err_mm,tracker_ms,iterations,converged,dropped,lost,no_observation,"
            "unconfirmed,age_ms,err_stale_1,err_stale_2,err_stale_3,err_stale_4,err_stale_5,err_stale_6");
  // Lockstep without a latency: every estimate is used at its own frame's time, so the stale one
  // is the scored one.
  EXPECT_EQ(j["stale_estimate"]["age_ms_mean"], 0.0);
  EXPECT_EQ(j["stale_estimate"]["joint_rms_deg"], j["joint_rms_deg"]);
  for (const char* f : {"timing.csv", "report.md", "plots/joint_error.png", "plots/tcp_error.png",
                        "overlays/overlay_000000_r200_front.png", "overlays/overlay_000000_r200_left.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("a/") + f))) << f;
  }
}

/// The paper scenario for `duration_s`, in realtime mode with the tracker `slowdown` times
/// slower, and `more` overrides, into `out` (no overlays).
RunSummary RunRealtime(const std::filesystem::path& out, const std::string& duration_s, const std::string& slowdown,
                       std::vector<std::string> more = {}) {
  more.insert(more.begin(), {"duration_s=" + duration_s, "timing.mode=realtime", "timing.slowdown=" + slowdown});
  const Scenario s = LoadScenario(Paper(), more);
  RunOptions o;
  o.overlays = 0;
  return RunScenario(s, out, o);
}

TEST(Run, RealtimeWithASlowdownDropsFramesAndScoresTheStaleEstimate) {
  TempDir dir;
  // Slowed down 40x, each update (a few ms here) takes longer than a 60 Hz frame period.
  const RunSummary r = RunRealtime(dir / "rt", "0.5", "40");
  EXPECT_EQ(r.frames, 31);
  EXPECT_GT(r.frames_dropped, 0);
  EXPECT_EQ(r.frames_tracked + r.frames_dropped, r.frames);
  const nlohmann::json j = Summary(dir / "rt");
  EXPECT_TRUE(j["tracker_ms_median"].is_number());
  EXPECT_EQ(j["timing"], "realtime");
  // A dropped frame keeps the estimate of an earlier one while the robot moves on.
  EXPECT_GT(r.joint_rms_deg_mean, 0.0);
}

TEST(Run, RealtimeScoresTheEstimatePredictedToTheTimeItIsUsed) {
  TempDir dir;
  // 4x slower updates (some 100 ms here): each estimate is used several frames after its own,
  // scored predicted to that time; the stale one, as it finished, is further off while the
  // robot leaves home at 30 deg/s.
  const RunSummary r = RunRealtime(dir / "rt", "1", "4");
  const nlohmann::json j = Summary(dir / "rt");
  const nlohmann::json& stale = j["stale_estimate"];
  EXPECT_TRUE(stale["predicted"].get<bool>());
  EXPECT_GT(stale["age_ms_mean"].get<double>(), 1000.0 / 60);
  EXPECT_LT(r.joint_rms_deg_mean, stale["joint_rms_deg_mean"].get<double>());
  EXPECT_LT(r.tcp_rms_mm, stale["tcp_rms_mm"].get<double>());
  std::printf("realtime, 4x slowdown: predicted %.3f deg / %.2f mm, stale %.3f deg / %.2f mm, mean age %.1f ms\n",
              r.joint_rms_deg_mean, r.tcp_rms_mm, stale["joint_rms_deg_mean"].get<double>(), stale["tcp_rms_mm"].get<double>(),
              stale["age_ms_mean"].get<double>());
  // timing.predict: false scores the estimate as it finished: the stale figures are the scores.
  RunRealtime(dir / "rt_off", "1", "4", {"timing.predict=false"});
  const nlohmann::json k = Summary(dir / "rt_off");
  EXPECT_FALSE(k["stale_estimate"]["predicted"].get<bool>());
  EXPECT_EQ(k["stale_estimate"]["joint_rms_deg"], k["joint_rms_deg"]);
}

TEST(Run, ThePaperTrackerBySetOnTheCommandLine) {
  TempDir dir;
  const auto r = test::RunCommand(test::Armsight() + " run " + Paper() + " --out " + dir / "p" +
                                  " --set duration_s=0.1 --set tracker.method=paper --overlays 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("paper_2xr200 (paper, lockstep): 7 frames, 7 tracked, 0 dropped"), std::string::npos) << r.out;
  EXPECT_EQ(Summary(dir / "p")["tracker"], "paper");
  const auto bad = test::RunCommand(test::Armsight() + " run " + Paper() + " --out " + dir / "q" + " --set tracker.method=icp");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("tracker.method: expected articulated or paper, got 'icp'"), std::string::npos) << bad.err;
  const auto missing = test::RunCommand(test::Armsight() + " run " + dir / "none.yaml" + " --out " + dir / "q");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("armsight run: error: file not found: " + dir / "none.yaml"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace armsight::harness
