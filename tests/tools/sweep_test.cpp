// The sweep engine against a stub runner (armsight-stub-run): grid, shards, jobs, kill -9 and
// --resume, merge, errors, report; and the `armsight sweep` command line.

#include "harness/outputs/output_dir.hpp"
#include "harness/sweep/report.hpp"
#include "harness/sweep/merge.hpp"
#include "harness/sweep/runner.hpp"
#include "harness/sweep/sweep_file.hpp"
#include "sweep_test_util.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <random>
#include <sstream>
#include <set>
#include <thread>

namespace armsight {
namespace {
namespace fs = std::filesystem;

using namespace sweep_test;

using test::ErrorOf;

TEST(SweepGrid, OrderIdsNamedValuesAndSeeds) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir));
  EXPECT_EQ(spec.name, "test_sweep");
  EXPECT_EQ(spec.base_scenario, dir / "base.yaml");
  EXPECT_EQ(spec.base_seed, 7);
  const auto grid = harness::ExpandGrid(spec);
  ASSERT_EQ(grid.size(), 12u);  // 3 speeds x 2 sensors x 2 seeds
  std::vector<std::string> ids;
  for (const auto& r : grid) ids.push_back(r.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"000-0-sl-s7", "001-0-sl-s8", "002-0-tof-s7",
                                           "003-0-tof-s8", "004-5-sl-s7", "005-5-sl-s8",
                                           "006-5-tof-s7", "007-5-tof-s8", "008-30-sl-s7",
                                           "009-30-sl-s8", "010-30-tof-s7", "011-30-tof-s8"}));
  EXPECT_EQ(grid[7].axis_values, (std::vector<std::string>{"5", "tof"}));
  EXPECT_EQ(grid[7].seed, 8);
  const harness::SetList expected = {{"timing.mode", "lockstep"},
                                     {"stub.sleep_ms", "20"},
                                     {"trajectory.segments.1.peak_speed_deg_s", "5"},
                                     {"rig", "rigs/tof_2x.yaml"},
                                     {"tracker.method", "articulated"},
                                     {"seed", "8"}};
  EXPECT_EQ(grid[7].sets, expected);
  ASSERT_EQ(spec.curves.size(), 2u);
  EXPECT_EQ(spec.curves[0].name, "joint_rms_deg_mean_vs_speed");
  EXPECT_EQ(spec.curves[1].name, "tcp");
}

TEST(SweepGrid, ShardsPartitionTheGrid) {
  test::TempDir dir;
  const auto grid = harness::ExpandGrid(harness::LoadSweep(WriteSweep(dir)));
  for (int n : {1, 2, 3, 5, 16}) {
    std::multiset<int> seen;
    for (int i = 1; i <= n; ++i) {
      const harness::Shard shard = harness::ParseShard(std::to_string(i) + "/" + std::to_string(n));
      for (const auto& r : grid) {
        if (shard.Contains(r)) seen.insert(r.index);
      }
    }
    ASSERT_EQ(seen.size(), grid.size()) << n;  // every run once: union = grid, disjoint
    for (const auto& r : grid) EXPECT_EQ(seen.count(r.index), 1u);
  }
  const harness::Shard s = harness::ParseShard("2/3");
  std::vector<int> mine;
  for (const auto& r : grid) {
    if (s.Contains(r)) mine.push_back(r.index);
  }
  EXPECT_EQ(mine, (std::vector<int>{1, 4, 7, 10}));
}

TEST(SweepErrors, ExactMessages) {
  test::TempDir dir;
  WriteSweep(dir);
  test::WriteText(dir / "typo.yaml", "name: t\nbase: base.yaml\naxis: []\n");
  EXPECT_EQ(ErrorOf([&] { harness::LoadSweep(dir / "typo.yaml"); }),
            dir / "typo.yaml" +
                ":3: axis: unknown key (did you mean 'axes'?); valid keys: name, base, "
                "repetitions, base_seed, set, axes, curves, regression");
  test::WriteText(dir / "nobase.yaml", "name: t\nbase: nope.yaml\n");
  EXPECT_EQ(ErrorOf([&] { harness::LoadSweep(dir / "nobase.yaml"); }),
            dir / "nobase.yaml" + ":2: base: scenario not found: " + dir / "nope.yaml");
  test::WriteText(dir / "nokey.yaml",
                  "base: base.yaml\naxes:\n  - name: speed\n    values: [1, 2]\n");
  EXPECT_EQ(ErrorOf([&] { harness::LoadSweep(dir / "nokey.yaml"); }),
            dir / "nokey.yaml" +
                ":3: axes[0]: missing key 'key' (the run key a list of values sets; or give named "
                "values as a map)");
  test::WriteText(dir / "curve.yaml",
                  "base: base.yaml\naxes:\n  - {name: speed, key: s, values: [1]}\n"
                  "curves:\n  - {x: sped, y: tcp_rms_mm}\n");
  EXPECT_EQ(ErrorOf([&] { harness::LoadSweep(dir / "curve.yaml"); }),
            dir / "curve.yaml" +
                ":5: curves[0].x: unknown axis 'sped' (did you mean 'speed'?); valid axes: speed");
  EXPECT_EQ(ErrorOf([] { harness::ParseShard("3/2"); }),
            "--shard: expected I/N with 1 <= I <= N (e.g. 3/16), got '3/2'");
  EXPECT_EQ(ErrorOf([] { harness::ParseShard("0/2"); }),
            "--shard: expected I/N with 1 <= I <= N (e.g. 3/16), got '0/2'");
  EXPECT_EQ(ErrorOf([] { harness::ParseShard("1-2"); }),
            "--shard: expected I/N with 1 <= I <= N (e.g. 3/16), got '1-2'");
}

TEST(SweepRun, JobsGiveTheExpectedRowsInGridOrder) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir));
  const auto r = harness::RunSweep(spec, Options(dir / "a", 2));
  EXPECT_EQ(r.grid_runs, 12);
  EXPECT_EQ(r.ok, 12);
  EXPECT_EQ(r.failed, 0);
  EXPECT_FALSE(r.interrupted);
  const auto t = harness::ReadCsv(dir / "a/sweep.csv");
  std::string header;
  for (const auto& h : t.header) header += h + ",";
  EXPECT_EQ(header,
            "id,speed,sensor,seed,frames,frames_tracked,frames_dropped,joint_rms_deg_1,joint_rms_"
            "deg_2,joint_rms_deg_3,"
            "joint_rms_deg_4,joint_rms_deg_5,joint_rms_deg_6,joint_rms_deg_mean,joint_max_deg_1,"
            "joint_max_deg_2,"
            "joint_max_deg_3,joint_max_deg_4,joint_max_deg_5,joint_max_deg_6,tcp_rms_mm,tcp_max_mm,"
            "tracker_ms_median,tracker_ms_p95,lost_events,status,");
  const auto grid = harness::ExpandGrid(spec);
  ASSERT_EQ(t.rows.size(), 12u);
  for (size_t i = 0; i < grid.size(); ++i) {
    EXPECT_EQ(t.Cell(i, "id"), grid[i].id);
    EXPECT_EQ(t.Cell(i, "speed"), grid[i].axis_values[0]);
    EXPECT_EQ(t.Cell(i, "sensor"), grid[i].axis_values[1]);
    EXPECT_EQ(t.Cell(i, "seed"), std::to_string(grid[i].seed));
    EXPECT_EQ(t.Cell(i, "status"), "ok");
    EXPECT_EQ(t.Cell(i, "frames"), "100");
    double sum = 0;
    for (int j = 1; j <= 6; ++j) {
      const double v = harness::CellNumber(t.Cell(i, "joint_rms_deg_" + std::to_string(j)));
      const double speed = harness::CellNumber(grid[i].axis_values[0]);
      EXPECT_GE(v, 0.2 + 0.01 * speed);  // the stub's model: it saw the speed
      EXPECT_LE(v, 0.3 + 0.01 * speed);
      sum += v;
    }
    EXPECT_NEAR(harness::CellNumber(t.Cell(i, "joint_rms_deg_mean")), sum / 6, 1e-6);
    EXPECT_NE(test::ReadText(dir / ("a/runs/" + grid[i].id + "/log.txt")).find("stub run: wrote"),
              std::string::npos);
  }
  // One job at a time: the same bytes.
  harness::RunSweep(spec, Options(dir / "b", 1));
  EXPECT_EQ(test::ReadText(dir / "a/sweep.csv"), test::ReadText(dir / "b/sweep.csv"));
}

TEST(SweepRun, ExistingCsvNeedsResumeAndResumeSkipsDoneRuns) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir));
  harness::RunSweep(spec, Options(dir / "a"));
  const std::string before = test::ReadText(dir / "a/sweep.csv");
  EXPECT_EQ(ErrorOf([&] { harness::RunSweep(spec, Options(dir / "a")); }),
            "--out '" + dir / "a" +
                "' is not empty (it holds 25 files); pass --resume to continue the sweep in it, or "
                "--force to replace it");
  auto o = Options(dir / "a");
  o.resume = true;
  const auto r = harness::RunSweep(spec, o);
  EXPECT_EQ(r.skipped, 12);
  EXPECT_EQ(r.ok, 0);
  EXPECT_EQ(test::ReadText(dir / "a/sweep.csv"), before);
  // A sweep.csv of another sweep is refused.
  test::WriteText(dir / "c/sweep.csv", "id,speed,seed,status\n");
  o.out_dir = dir / "c";
  EXPECT_EQ(
      ErrorOf([&] { harness::RunSweep(spec, o); }),
      dir / "c/sweep.csv" + ": not a sweep.csv of " + dir / "sweep.yaml" +
          " (expected the columns id,speed,sensor,seed,...,status; was the sweep file changed?)");
}

TEST(SweepRun, KillNineThenResumeIsByteIdenticalToUninterrupted) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir, 200));
  harness::RunSweep(spec, Options(dir / "ref"));
  const std::string reference = test::ReadText(dir / "ref/sweep.csv");
  const std::string csv = dir / "k/sweep.csv";

  for (int round = 0; round < 2; ++round) {  // kill it twice, at different points
    auto o = Options(dir / "k");
    o.resume = true;
    const int rows_before = fs::exists(csv) ? DataRows(csv) : 0;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        harness::RunSweep(spec, o);
      } catch (...) { ::_exit(2); }
      ::_exit(0);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (DataRows(csv) < rows_before + 3 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFSIGNALED(st)) << "the sweep ended before it was killed";
    // Only whole rows, no id twice.
    const std::string text = test::ReadText(csv);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    const auto t = harness::ReadCsv(csv);
    std::set<std::string> ids;
    for (size_t r = 0; r < t.rows.size(); ++r)
      EXPECT_TRUE(ids.insert(t.Cell(r, "id")).second) << t.Cell(r, "id");
    EXPECT_LT(t.rows.size(), 12u);
    EXPECT_GE(t.rows.size(), static_cast<size_t>(rows_before + 3));
  }
  // A row cut short by a crash mid-write (not possible with one write(), but a disk may fill):
  // dropped.
  { std::ofstream(csv, std::ios::app) << "011-30-tof-s8,30,tof,8,100,99"; }
  auto o = Options(dir / "k");
  o.resume = true;
  const auto r = harness::RunSweep(spec, o);
  EXPECT_GT(r.skipped, 5);
  EXPECT_EQ(r.skipped + r.ok, 12);
  EXPECT_EQ(test::ReadText(csv), reference);
}

TEST(SweepRun, ShardsMergedEqualTheUnshardedSweep) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir));
  harness::RunSweep(spec, Options(dir / "all"));
  std::vector<std::string> shards;
  for (int i = 1; i <= 3; ++i) {
    auto o = Options(dir / ("s" + std::to_string(i)));
    o.shard = harness::ParseShard(std::to_string(i) + "/3");
    const auto r = harness::RunSweep(spec, o);
    EXPECT_EQ(r.shard_runs, 4);
    EXPECT_EQ(r.ok, 4);
    shards.push_back(o.out_dir);
  }
  std::vector<std::string> missing;
  harness::MergeSweeps(spec, shards, dir / "merged", &missing);
  EXPECT_TRUE(missing.empty());
  EXPECT_EQ(test::ReadText(dir / "merged/sweep.csv"), test::ReadText(dir / "all/sweep.csv"));
  harness::MergeSweeps(spec, {shards[0], shards[2]}, dir / "part", &missing);
  EXPECT_EQ(missing, (std::vector<std::string>{"001-0-sl-s8", "004-5-sl-s7", "007-5-tof-s8",
                                               "010-30-tof-s7"}));
}

TEST(SweepRun, FailedRunsAreRowsAndNotRedoneOnResume) {
  test::TempDir dir;
  WriteSweep(dir);  // base.yaml
  test::WriteText(dir / "fail.yaml",
                  "base: base.yaml\naxes:\n  - name: mode\n    values:\n      good: {stub.x: 1}\n"
                  "      bad: {stub.fail: 5}\n      poor: {stub.degraded: 1}\n");
  const auto fail_spec = harness::LoadSweep(dir / "fail.yaml");
  const auto r = harness::RunSweep(fail_spec, Options(dir / "f"));
  EXPECT_EQ(r.ok, 2);
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(r.degraded, 1);
  EXPECT_EQ(r.failed_ids, (std::vector<std::string>{"001-bad-s7"}));
  EXPECT_EQ(r.degraded_ids, (std::vector<std::string>{"002-poor-s7"}));
  const auto t = harness::ReadCsv(dir / "f/sweep.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.Cell(1, "status"), "failed (exit 5)");
  EXPECT_EQ(t.Cell(1, "tcp_rms_mm"), "");
  EXPECT_EQ(t.Cell(2, "status"),
            "degraded");  // exit 4: a complete run whose result is degraded, with its figures
  EXPECT_NE(t.Cell(2, "tcp_rms_mm"), "");
  EXPECT_NE(test::ReadText(dir / "f/runs/001-bad-s7/log.txt").find("failing on purpose"),
            std::string::npos);
  auto o = Options(dir / "f");
  o.resume = true;
  EXPECT_EQ(harness::RunSweep(fail_spec, o).skipped, 3);
  // A runner that does not exist: every run fails with exit 127, the sweep itself does not throw.
  o = Options(dir / "g");
  o.runner = dir / "no-such-runner";
  const auto g = harness::RunSweep(fail_spec, o);
  EXPECT_EQ(g.failed, 3);
  EXPECT_EQ(harness::ReadCsv(dir / "g/sweep.csv").Cell(0, "status"), "failed (exit 127)");
}

TEST(SweepRun, SigtermStopsCleanlyAndResumeFinishes) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir, 150));
  const std::string csv = dir / "t/sweep.csv";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      ::_exit(harness::RunSweep(spec, Options(dir / "t")).interrupted ? 5 : 0);
    } catch (...) { ::_exit(2); }
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (DataRows(csv) < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGTERM);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 5);
  const int rows = DataRows(csv);
  EXPECT_GE(rows, 2);
  EXPECT_LT(rows, 12);
  auto o = Options(dir / "t");
  o.resume = true;
  const auto r = harness::RunSweep(spec, o);
  EXPECT_EQ(r.skipped, rows);
  EXPECT_EQ(r.ok, 12 - rows);
}

TEST(SweepReport, TableAndCurves) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir));
  harness::RunSweep(spec, Options(dir / "a"));
  const auto table = harness::ReadCsv(dir / "a/sweep.csv");
  const auto pngs = harness::WriteSweepReport(spec, table, dir / "a");
  EXPECT_EQ(pngs, (std::vector<std::string>{dir / "a/joint_rms_deg_mean_vs_speed.png",
                                            dir / "a/tcp.png"}));
  for (const auto& p : pngs) EXPECT_TRUE(fs::exists(p)) << p;
  const std::string md = test::ReadText(dir / "a/report.md");
  EXPECT_NE(md.find("| speed | sensor | runs ok | joint_rms_deg_mean | tcp_rms_mm | "
                    "tracker_ms_median | frames_dropped | "
                    "lost_events |\n|---|---|---:|"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("\n| 30 | tof | 2/2 | "), std::string::npos) << md;
  EXPECT_NE(md.find("![joint_rms_deg_mean vs speed](joint_rms_deg_mean_vs_speed.png)"),
            std::string::npos)
      << md;
  // The curve's points: the mean over the two seeds of each (speed, sensor).
  harness::PlotOptions po;
  const auto series = harness::CurveSeries(spec, spec.curves[0], table, &po);
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].name, "sl");
  EXPECT_EQ(series[0].x, (std::vector<double>{0, 5, 30}));
  const double a = harness::CellNumber(table.Cell(8, "joint_rms_deg_mean"));
  const double b = harness::CellNumber(table.Cell(9, "joint_rms_deg_mean"));
  EXPECT_NEAR(series[0].y[2], (a + b) / 2, 1e-9);
  EXPECT_NEAR(series[0].spread[2], std::abs(a - b) / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(po.x_scale, harness::XScale::kSymlog);
  const auto tcp = harness::CurveSeries(spec, spec.curves[1], table, &po);
  EXPECT_EQ(po.x_scale, harness::XScale::kCategorical);
  EXPECT_EQ(po.x_categories, (std::vector<std::string>{"sl", "tof"}));
  ASSERT_EQ(tcp.size(), 1u);
  EXPECT_EQ(tcp[0].name, "tcp_rms_mm");
}

TEST(SweepCli, RunsResumesRefusesAndChecksRegression) {
  test::TempDir dir;
  const std::string sweep = WriteSweep(dir, 10,
                                       "regression:\n  baseline: baselines/b.csv\n"
                                       "  tolerances: {joint_rms_deg_mean: {abs: 0.01}}\n");
  const std::string cmd =
      test::Armsight() + " sweep " + sweep + " --runner " + Stub() + " --jobs 2";
  auto r = test::RunCommand(cmd + " --out " + dir / "o");
  // No baseline yet: the sweep ran, the check says how to make one.
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("sweep test_sweep: 12 runs (12 ok, 0 failed, 0 already done) in " +
                       dir / "o/sweep.csv"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(WithoutProgress(r.err),
            "armsight sweep: error: baseline not found: " + dir / "baselines/b.csv" +
                " (write it on purpose with --update-baseline)\n");
  EXPECT_TRUE(fs::exists(dir / "o/report.md"));
  r = test::RunCommand(cmd + " --out " + dir / "o");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "armsight sweep: error: --out '" + dir / "o" + "' is not empty (it holds " +
                std::to_string(harness::CountFiles(dir / "o")) +
                " files); pass --resume to continue the sweep in it, or --force to replace it\n");
  // --force replaces it: a fresh sweep, no file of the earlier one left.
  test::WriteText(dir / "o/stale.txt", "x");
  r = test::RunCommand(cmd + " --out " + dir / "o" + " --force");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // still no baseline
  EXPECT_FALSE(fs::exists(dir / "o/stale.txt"));
  EXPECT_NE(r.out.find("(12 ok, 0 failed, 0 already done)"), std::string::npos) << r.out;
  r = test::RunCommand(cmd + " --out " + dir / "o" + " --resume --update-baseline");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("baseline written: " + dir / "baselines/b.csv" + " (12 runs)"),
            std::string::npos)
      << r.out;
  r = test::RunCommand(cmd + " --out " + dir / "o" + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("regression check passed (0 improved)"), std::string::npos) << r.out;
  // A baseline 0.1 deg better on one run: exit code 3 and the table names run and metric.
  auto base = harness::ReadCsv(dir / "baselines/b.csv");
  const int col = base.Column("joint_rms_deg_mean");
  base.rows[4][static_cast<size_t>(col)] =
      harness::FormatNumber(harness::CellNumber(base.rows[4][static_cast<size_t>(col)]) - 0.1);
  harness::WriteCsvAtomic(dir / "better.csv", base);
  r = test::RunCommand(cmd + " --out " + dir / "o" + " --resume --baseline " + dir / "better.csv");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("004-5-sl-s7  joint_rms_deg_mean"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("WORSE"), std::string::npos) << r.out;
  r = test::RunCommand(cmd + " --out " + dir / "x --shard 3/2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(
      r.err,
      "armsight sweep: error: --shard: expected I/N with 1 <= I <= N (e.g. 3/16), got '3/2'\n");
  // Shards through the CLI, then --merge.
  for (int i = 1; i <= 2; ++i) {
    r = test::RunCommand(cmd + " --out " + dir / ("sh" + std::to_string(i)) + " --shard " +
                         std::to_string(i) + "/2");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("regression check skipped for a shard"), std::string::npos) << r.err;
  }
  r = test::RunCommand(test::Armsight() + " sweep " + sweep + " --merge " + dir / "sh1" + " " +
                       dir / "sh2" + " --out " + dir / "m");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::ReadText(dir / "m/sweep.csv"), test::ReadText(dir / "o/sweep.csv"));
  EXPECT_TRUE(fs::exists(dir / "m/tcp.png"));
}

}  // namespace
}  // namespace armsight