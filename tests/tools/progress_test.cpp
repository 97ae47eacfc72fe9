// Progress lines on stderr (tools/armsight/progress_line.hpp): on a terminal rewritten in place,
// otherwise plain lines at most every interval and always the last; and every long command
// (run, render, track, calibrate, sweep) writing them to a log (stderr not a terminal).
#include "armsight/progress_line.hpp"

#include "sweep_test_util.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

namespace armsight {
namespace {
using cli::CountProgress;
using cli::ProgressLine;
using test::Armsight;
using test::RunCommand;

/// Everything written to `f` (a tmpfile) so far.
std::string Contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

/// A clock the test moves by hand.
struct FakeClock {
  ProgressLine::Clock::time_point now{};
  std::function<ProgressLine::Clock::time_point()> Fn() {
    return [this] { return now; };
  }
};

TEST(ProgressLine, InALogAPlainLineAtMostEveryIntervalAndAlwaysTheLast) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  FakeClock clock;
  {
    ProgressLine line(false, std::chrono::seconds(5), f, clock.Fn());
    line.Show("a");  // the first: shown
    clock.now += std::chrono::seconds(4);
    line.Show("b");  // 4 s after: not yet
    clock.now += std::chrono::seconds(1);
    line.Show("c");  // 5 s after "a": shown
    EXPECT_DOUBLE_EQ(line.ElapsedSeconds(), 5.0);
    clock.now += std::chrono::milliseconds(10);
    line.Show("d");        // too soon
    line.Show("e", true);  // the last: always
  }
  EXPECT_EQ(Contents(f), "a\nc\ne\n");
  std::fclose(f);
}

TEST(ProgressLine, AZeroIntervalShowsEveryLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  FakeClock clock;
  {
    ProgressLine line(false, std::chrono::seconds(0), f, clock.Fn());
    line.Show("a");
    line.Show("b");
    line.Show("c", true);
  }
  EXPECT_EQ(Contents(f), "a\nb\nc\n");
  std::fclose(f);
}

TEST(ProgressLine, OnATerminalRewrittenInPlaceAndEndedByTheLastOrTheDestructor) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine line(true, std::chrono::seconds(5), f);
    line.Show("a");
    line.Show("b");  // no interval on a terminal
    line.Show("c", true);
    line.Show("d");  // left open: the destructor ends it
  }
  EXPECT_EQ(Contents(f), "\ra   \rb   \rc   \n\rd   \n");
  std::fclose(f);
}

TEST(ProgressLine, CountProgressSaysWhatHowFarElapsedAndEta) {
  EXPECT_EQ(CountProgress("run paper_2xr200", "frame", 120, 450, 41.0),
            "run paper_2xr200: frame 120/450, 41 s elapsed, eta 113 s");
  EXPECT_EQ(CountProgress("render t", "camera frame", 0, 4, 0.1),
            "render t: camera frame 0/4, 0 s elapsed");  // no eta yet
  EXPECT_EQ(CountProgress("render t", "camera frame", 4, 4, 2.6),
            "render t: camera frame 4/4, 3 s elapsed");                         // done: none
  EXPECT_EQ(CountProgress("x", "frame", 7, -1, 1), "x: frame 7, 1 s elapsed");  // total unknown
}

// The commands, stderr redirected to a file (not a terminal): at least one line before the last,
// the last, plain lines (no '\r'), and stdout as without progress.

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

/// The lines of `err` that match `pattern`.
std::vector<std::string> Matching(const std::string& err, const std::string& pattern) {
  std::vector<std::string> out;
  for (const auto& l : Lines(err)) {
    if (std::regex_match(l, std::regex(pattern))) out.push_back(l);
  }
  return out;
}

/// One camera, ideal sensor, 0.05 s at 60 Hz (4 frames: t = 0 to 0.05 s).
std::string SmallScenario(const test::TempDir& dir) {
  const std::string path = dir / "small.yaml";
  test::WriteText(path, "name: small\nextends: " + test::PaperScenario() +
                            "\nrig: ~\ncameras:\n  - {name: front, preset: realsense_r200, xyz: "
                            "[1.3, 0, 1.28], rpy_deg: [0, 30, 180]}\n"
                            "sensor: {preset: ideal}\nduration_s: 0.05\n");
  return path;
}

TEST(Progress, RunWritesProgressLinesToALogAndNoneWithQuiet) {
  test::TempDir dir;
  const std::string s = SmallScenario(dir);
  auto r = RunCommand(Armsight() + " run " + s + " --overlays 0 --out " + dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  const std::string run = "run small: frame ";
  EXPECT_GE(Matching(r.err, run + "[1-3]/4, \\d+ s elapsed, eta \\d+ s").size(), 1u) << r.err;
  EXPECT_EQ(Matching(r.err, run + "4/4, \\d+ s elapsed").size(), 1u) << r.err;
  EXPECT_EQ(Lines(r.err).back().rfind(run + "4/4", 0), 0u) << r.err;
  EXPECT_EQ(r.out.find("frame 1/3"), std::string::npos);  // progress on stderr only
  EXPECT_EQ(r.out.rfind("small (articulated, lockstep): 4 frames", 0), 0u) << r.out;
  // --quiet: none.
  r = RunCommand(Armsight() + " run " + s + " --quiet --overlays 0 --out " + dir / "quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(Progress, RenderAndTrackWriteProgressLinesToALog) {
  test::TempDir dir;
  const std::string s = SmallScenario(dir);
  auto r = RunCommand(Armsight() + " render " + s + " --frames 3 --out " + dir / "render");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_GE(Matching(r.err, "render small: camera frame [12]/3, \\d+ s elapsed, eta \\d+ s").size(),
            1u)
      << r.err;
  EXPECT_EQ(Matching(r.err, "render small: camera frame 3/3, \\d+ s elapsed").size(), 1u) << r.err;
  EXPECT_EQ(r.out.rfind("rendered 3 frame(s) x 1 camera(s) of small", 0), 0u) << r.out;

  r = RunCommand(Armsight() + " track --source dir:" + dir / "render" + " --overlays 0 --out " +
                 dir / "track");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_GE(Matching(r.err,
                     "track: frame [01], t = [0-9.]+ s, [12] frames in \\d+ s \\([0-9.]+/s\\), 0 "
                     "lost, [12] to go, eta \\d+ s")
                .size(),
            1u)
      << r.err;
  EXPECT_EQ(Lines(r.err).back(), "track: 3 frames, 0 lost event(s), end of source") << r.err;
  EXPECT_EQ(r.out.rfind("3 frames, 3 tracked", 0), 0u) << r.out;
}

TEST(Progress, CalibrateWritesProgressLinesToALog) {
  test::TempDir dir;
  const std::string s = SmallScenario(dir);
  const auto r = RunCommand(Armsight() + " calibrate " + s + " --poses 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  // One camera: its view rendered (step 1), then solved (step 2).
  EXPECT_EQ(Matching(r.err, "calibrate small: step 1/2, \\d+ s elapsed, eta \\d+ s").size(), 1u)
      << r.err;
  EXPECT_EQ(Matching(r.err, "calibrate small: step 2/2, \\d+ s elapsed").size(), 1u) << r.err;
  EXPECT_EQ(r.out.rfind("camera ", 0), 0u) << r.out;
}

TEST(Progress, SweepWritesProgressLinesToALog) {
  test::TempDir dir;
  const std::string sweep = sweep_test::WriteSweep(dir);
  const auto r = RunCommand(Armsight() + " sweep " + sweep + " --runner " + sweep_test::Stub() +
                            " --jobs 2 --out " + dir / "o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_GE(Matching(r.err,
                     "sweep test_sweep: run \\d+/12 done, [0-2] running, 0 failed, \\d+ s "
                     "elapsed(, eta \\d+ s)?")
                .size(),
            1u)
      << r.err;
  const auto lines = Lines(r.err);
  ASSERT_FALSE(lines.empty());
  EXPECT_TRUE(std::regex_match(
      lines.back(),
      std::regex("sweep test_sweep: run 12/12 done, 0 running, 0 failed, \\d+ s elapsed")))
      << r.err;
  EXPECT_EQ(r.out.rfind("sweep test_sweep: 12 runs (12 ok, 0 failed, 0 already done)", 0), 0u)
      << r.out;
}

}  // namespace
}  // namespace armsight
