// End to end, no camera attached: `armsight track` on the simulated OpenNI2 device (openni2:),
// on its recording made with OpenNI2's Recorder (oni:), and on the scenario's render (dir:),
// against the direct `armsight run` of the same scenario. The three sources carry the same
// 16-bit millimetre depth, so they agree with each other to the time stamps' microsecond
// rounding; with the run (float depth) to the effect of the 1 mm quantisation.
#include "harness/jobs/render_job.hpp"
#include "harness/jobs/run_job.hpp"
#include "sim_env.hpp"
#include "sources/source_uri.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace armsight {
namespace {

/// Largest |a - b| over the joint columns [first, first + n) of two CSVs with the same rows.
double WorstDifference(const std::vector<std::vector<std::string>>& a,
                       const std::vector<std::vector<std::string>>& b, int first, int n) {
  double worst = 0;
  for (size_t k = 1; k < a.size() && k < b.size(); ++k) {
    for (int j = first; j < first + n; ++j)
      worst = std::max(worst, std::abs(std::stod(a[k][j]) - std::stod(b[k][j])));
  }
  return worst;
}

TEST(TrackEndToEnd, TheSimulatedDeviceItsRecordingAndTheRenderMatchTheRun) {
  test::UseSimDevice();
  test::TempDir tmp;
  const harness::Scenario s = test::LoadSimScenario();
  harness::RunOptions ro;
  ro.overlays = 0;
  harness::RunScenario(s, tmp / "run", ro);
  harness::RenderOptions render;
  render.frames = test::kSimFrames;
  harness::RenderScenario(s, render, tmp / "render");

  const std::string rig = test::SourceDir() + "/scenarios/rigs/paper_2xr200.yaml";
  // Intrinsics from the render's camera_info (the device's float field of view would round fx).
  const std::string info =
      " --camera-info r200_front=" + (tmp / "render/r200_front/camera_info.yaml") +
      " --camera-info r200_left=" + (tmp / "render/r200_left/camera_info.yaml");
  // Generous device timeouts: they bound a stall, not the speed, and the suite's heaviest tests
  // may share the cores (this test failed once in a full -j2 run, after 21 s, and not again).
  auto track = [&](const std::string& sources, const std::string& out) {
    const test::CommandResult r =
        test::RunCommand(test::SimEnvPrefix() + test::Armsight() + " track " + sources + " --rig " +
                         rig + " --speed max --timeout " + test::AllowanceArg(30) + info +
                         " --quiet --out " + (tmp / out));
    EXPECT_EQ(r.exit_code, 0) << out << ": " << r.err;
    return test::ReadCsv(tmp / (out + "/estimates.csv"));
  };
  const auto live = track("--source openni2:any", "live");
  const test::CommandResult rec = test::RunCommand(
      test::SimEnvPrefix() + test::Armsight() + " record --source openni2:any --out " +
      (tmp / "rec.oni") + " --speed max --timeout " + test::AllowanceArg(30));
  ASSERT_EQ(rec.exit_code, 0) << rec.err;
  const auto oni = track("--source oni:" + (tmp / "rec/r200_front.oni") +
                             " --source oni:" + (tmp / "rec/r200_left.oni"),
                         "oni");
  const auto dir = track("--source dir:" + (tmp / "render"), "dir");
  // The render again with its time stamps in whole microseconds, as OpenNI2 carries them.
  std::filesystem::copy(tmp / "render", tmp / "render_us",
                        std::filesystem::copy_options::recursive);
  for (const char* camera : {"r200_front", "r200_left"}) {
    const std::string file = tmp / ("render_us/" + std::string(camera) + "/timestamps.csv");
    std::ostringstream us;
    us << "frame,t\n" << std::setprecision(17);
    for (long k = 0; k < test::kSimFrames; ++k)
      us << k << "," << std::round(k / s.cameras[0].rate_hz * 1e6) * 1e-6 << "\n";
    test::WriteText(file, us.str());
  }
  const auto dir_us = track("--source dir:" + (tmp / "render_us"), "dir_us");
  const auto run = test::ReadCsv(tmp / "run/frames.csv");

  ASSERT_EQ(live.size(), static_cast<size_t>(test::kSimFrames + 1));
  ASSERT_EQ(oni.size(), live.size());
  ASSERT_EQ(dir.size(), live.size());
  ASSERT_EQ(run.size(), live.size());
  // estimates.csv: t, index, q_est_1..6, ...; frames.csv: t, q_true_1..6, q_est_1..6, ...
  // The recording replays the device bit for bit, and the render with the device's time stamps
  // is the device: every column but the measured tracker_ms.
  auto same = [](const std::vector<std::string>& row) {
    return std::vector<std::string>(row.begin(), row.end() - 1);
  };
  for (size_t k = 0; k < live.size(); ++k) {
    EXPECT_EQ(same(oni[k]), same(live[k])) << "oni: row " << k;
    EXPECT_EQ(same(dir_us[k]), same(live[k])) << "dir: (us time stamps) row " << k;
  }
  // The exact time stamps (1/60 s, not rounded to 1 us) move the estimates a little: the
  // tracker's result depends on its constant-velocity prediction's start.
  const double live_dir = WorstDifference(live, dir, 2, 6);
  std::vector<std::vector<std::string>> run_est;
  for (const auto& row : run)
    run_est.push_back({row[0], "", row[7], row[8], row[9], row[10], row[11], row[12]});
  const double arm = WorstDifference(live, run_est, 2, 3),
               wrist = WorstDifference(live, run_est, 5, 2);
  std::printf(
      "openni2: = oni: = dir: (us time stamps); openni2: vs dir: %.4f deg; vs run: joints 1-3 %.4f "
      "deg, joints 4-5 %.4f deg\n",
      live_dir, arm, wrist);
  EXPECT_LT(live_dir, 0.15);
  EXPECT_LT(arm, 0.15);
  EXPECT_LT(wrist, 1.0);
  for (size_t k = 1; k < live.size(); ++k)
    EXPECT_NEAR(std::stod(live[k][0]), std::stod(run[k][0]), 1e-6) << "time stamp " << k;
}

TEST(TrackEndToEnd, ADeviceThatStopsPartWayEndsTheRunWithEveryRowBeforeWritten) {
  test::UseSimDevice();
  test::TempDir tmp;
  const std::string rig = test::SourceDir() + "/scenarios/rigs/paper_2xr200.yaml";
  const test::CommandResult r =
      test::RunCommand("ARMSIGHT_SIM_FAIL_AFTER=3 " + test::SimEnvPrefix() + test::Armsight() +
                       " track --source openni2:any --rig " + rig + " --speed max --timeout " +
                       test::AllowanceArg(1) + " --quiet --out " + (tmp / "t"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight track: error: openni2:any: no frame for " + test::AllowanceArg(1) +
                       " s after frame 2 from camera 'r200_front' (the device stopped "
                       "delivering) (the 3 frame(s) before are written to " +
                       (tmp / "t.failed") + ")\n");
  EXPECT_FALSE(std::filesystem::exists(tmp / "t"));  // a failed run is kept aside, never at --out
  const auto rows = test::ReadCsv(tmp / "t.failed/estimates.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  EXPECT_TRUE(std::filesystem::exists(tmp / "t.failed/report.md"));
  EXPECT_NE(test::ReadText(tmp / "t.failed/summary.json").find("\"ended\": \"error\""),
            std::string::npos);
}

TEST(TrackEndToEnd, NoDeviceAndABadUriAreErrorsBeforeAnyOutput) {
  test::UseNoSimDevice();
  test::TempDir tmp;
  const std::string rig = test::SourceDir() + "/scenarios/rigs/paper_2xr200.yaml";
  test::CommandResult r =
      test::RunCommand("env -u ARMSIGHT_SIM_SCENARIO " + test::Armsight() +
                       " track --source openni2: --rig " + rig + " --out " + (tmp / "a"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("armsight track: error: openni2:: no OpenNI2 device connected"),
            std::string::npos)
      << r.err;
  r = test::RunCommand(test::Armsight() + " track --source oni:" + (tmp / "none.oni") + " --rig " +
                       rig + " --out " + (tmp / "b"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight track: error: oni:" + (tmp / "none.oni") +
                       ": recording not found: " + (tmp / "none.oni") + "\n");
  EXPECT_FALSE(std::filesystem::exists(tmp / "b/estimates.csv"));
}

}  // namespace
}  // namespace armsight

namespace armsight {
namespace {

// ARMSIGHT_SIM_DIR: the device serves a render folder; through openni2: it is the dir: source,
// frame for frame, and it ends where the render ends.
TEST(SimDeviceDir, ServesARenderExactlyAsTheDirSourceReadsIt) {
  test::UseNoSimDevice();
  test::TempDir tmp;
  const harness::Scenario s = test::LoadSimScenario();
  harness::RenderOptions render;
  render.frames = 4;
  harness::RenderScenario(s, render, tmp / "render");
  ::setenv("ARMSIGHT_SIM_DIR", (tmp / "render").c_str(), 1);
  sources::SourceOptions o;
  o.speed = 0;
  auto device = sources::OpenFrameSource("openni2:any", o);
  auto dir = sources::OpenFrameSource("dir:" + (tmp / "render"));
  ASSERT_EQ(device->Cameras().size(), 2u);
  EXPECT_EQ(device->Cameras()[0].frames, 4);
  for (int k = 0; k < 4; ++k) {
    const auto a = device->Next(), b = dir->Next();
    ASSERT_TRUE(a && b) << k;
    EXPECT_NEAR(a->time, b->time, 1e-6);
    for (size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(a->frames[i].camera, b->frames[i].camera);
      EXPECT_EQ(a->frames[i].depth, b->frames[i].depth) << "frame " << k << " camera " << i;
    }
  }
  EXPECT_FALSE(device->Next()) << "the device ends with the render";
}

}  // namespace
}  // namespace armsight
