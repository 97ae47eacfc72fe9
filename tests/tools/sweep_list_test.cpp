// A sweep on another scheduler: `sweep --list` commands run by GNU parallel and gathered by
// `sweep --collect` give the same sweep.csv, byte for byte, as `armsight sweep` itself (two
// routes to one table); what --collect does with missing and failed runs; shell quoting.
#include "harness/outputs/provenance.hpp"
#include "harness/sweep/collect.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace armsight {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SweepList, ShellQuoting) {
  EXPECT_EQ(harness::ShellQuote("/a/b-c_d.yaml"), "/a/b-c_d.yaml");
  EXPECT_EQ(harness::ShellQuote("belief.extrinsics.error_mm=2"), "belief.extrinsics.error_mm=2");
  EXPECT_EQ(harness::ShellQuote("tracker.method=[1, 2]"), "'tracker.method=[1, 2]'");
  EXPECT_EQ(harness::ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(harness::ShellQuote(""), "''");
}

// A list or map value (belief.robot.unmodelled, environment.obstacles) stays on its run's line:
// YAML flow style at every depth.
TEST(SweepList, NestedValuesStayOnOneLine) {
  test::TempDir dir;
  test::WriteText(
      dir / "s.yaml",
      "name: s\nbase: " + test::SourceDir() +
          "/scenarios/paper_2xr200_static.yaml\n"
          "axes:\n  - name: clutter\n    values:\n      none: {}\n      two:\n"
          "        environment.obstacles:\n"
          "          - {name: a, shape: box, size: [0.1, 0.1, 0.1], xyz: [0.5, 0, 0.05]}\n"
          "          - {name: b, shape: sphere, radius: 0.05, xyz: [0.4, 0.2, 0.05]}\n");
  const auto lines = harness::SweepCommands(harness::LoadSweep(dir / "s.yaml"), "/bin/armsight",
                                            dir / "out", {}, 1);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].find('\n'), std::string::npos);
  EXPECT_NE(lines[1].find("'environment.obstacles=[{name: a, shape: box, size: [0.1, 0.1, 0.1], "
                          "xyz: [0.5, 0, 0.05]}, "
                          "{name: b, shape: sphere, radius: 0.05, xyz: [0.4, 0.2, 0.05]}]'"),
            std::string::npos)
      << lines[1];
}

TEST(SweepList, ParallelThenCollectGivesTheSweepsOwnTable) {
  ASSERT_EQ(test::RunCommand("parallel --version").exit_code, 0)
      << "GNU parallel is missing: bash tools/setup.sh installs it (Debian package 'parallel')";
  test::TempDir dir;
  const std::string sweep = dir / "tiny.yaml";
  test::WriteText(sweep, "name: tiny\nbase: " + test::SourceDir() +
                             "/scenarios/paper_2xr200_static.yaml\n"
                             "set: {duration_s: 0.1, timing.mode: lockstep}\n"
                             "axes:\n  - {name: error_mm, key: belief.extrinsics.error_mm, range: "
                             "{from: 0, to: 10, steps: 2}}\n"
                             "repetitions: 1\ncurves:\n  - {x: error_mm, y: joint_rms_deg_mean}\n");
  const std::string exe = test::Armsight();
  const auto own =
      test::RunCommand(exe + " sweep " + sweep + " --out " + (dir / "own") + " --jobs 2");
  ASSERT_EQ(own.exit_code, 0) << own.err;

  const auto list = test::RunCommand(exe + " sweep " + sweep + " --out " + (dir / "cluster") +
                                     " --list --jobs 2");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const auto lines = Lines(list.out);
  ASSERT_EQ(lines.size(), 2u) << list.out;
  EXPECT_EQ(lines[0].rfind("env LP_NUM_THREADS=", 0), 0u) << lines[0];
  EXPECT_NE(
      lines[0].find(" run " + test::SourceDir() + "/scenarios/paper_2xr200_static.yaml --out " +
                    (dir / "cluster") + "/runs/000-0-s1 "),
      std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("--set belief.extrinsics.error_mm=10 --set seed=1 --quiet"),
            std::string::npos)
      << lines[1];
  EXPECT_FALSE(fs::exists(dir / "cluster/runs"));  // --list runs nothing

  test::WriteText(dir / "jobs.txt", list.out);
  const auto par = test::RunCommand("parallel -j2 < " + (dir / "jobs.txt"));
  ASSERT_EQ(par.exit_code, 0) << par.err;
  const auto collect =
      test::RunCommand(exe + " sweep " + sweep + " --out " + (dir / "cluster") + " --collect");
  ASSERT_EQ(collect.exit_code, 0) << collect.err;
  EXPECT_NE(collect.out.find("collected 2 of 2 runs (0 failed)"), std::string::npos) << collect.out;
  EXPECT_EQ(test::ReadText(dir / "cluster/sweep.csv"), test::ReadText(dir / "own/sweep.csv"));
  EXPECT_TRUE(fs::exists(dir / "cluster/report.md"));
  const std::string header = Lines(test::ReadText(dir / "own/sweep.csv"))[0];
  for (const char* col : {",host,", ",cpu,", ",render_threads,"})
    EXPECT_NE(header.find(col), std::string::npos) << col;

  // A run that never ran is no row (and a warning); one that failed is a "failed" row.
  fs::remove_all(dir / "cluster/runs/001-10-s1");
  const auto partial =
      test::RunCommand(exe + " sweep " + sweep + " --out " + (dir / "cluster") + " --collect");
  ASSERT_EQ(partial.exit_code, 0) << partial.err;
  EXPECT_NE(partial.out.find("collected 1 of 2 runs (0 failed)"), std::string::npos) << partial.out;
  EXPECT_NE(
      partial.err.find("1 run(s) have no folder in " + (dir / "cluster") + "/runs, e.g. 001-10-s1"),
      std::string::npos)
      << partial.err;
  fs::create_directories(dir / "cluster/runs/001-10-s1.failed");
  const auto failed =
      test::RunCommand(exe + " sweep " + sweep + " --out " + (dir / "cluster") + " --collect");
  ASSERT_EQ(failed.exit_code, 0) << failed.err;
  EXPECT_NE(failed.out.find("collected 2 of 2 runs (1 failed)"), std::string::npos) << failed.out;
  const auto rows = Lines(test::ReadText(dir / "cluster/sweep.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2].substr(rows[2].rfind(',') + 1), "failed (no summary.json)");

  const auto both =
      test::RunCommand(exe + " sweep " + sweep + " --out " + (dir / "x") + " --list --collect");
  EXPECT_NE(both.exit_code, 0);
  EXPECT_NE(both.err.find("--list and --collect: give one of them"), std::string::npos) << both.err;
  const auto none =
      test::RunCommand(exe + " sweep " + sweep + " --out " + (dir / "nothing") + " --collect");
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.err.find("--collect: no run folders in '" + (dir / "nothing") + "'"),
            std::string::npos)
      << none.err;
}

}  // namespace
}  // namespace armsight
