// The sweep engine under faults: runs killed at random, a killed sweep, a full disk, a cut or
// corrupt sweep.csv; resume finishes with no run lost or repeated, or says what is wrong.

#include "harness/outputs/output_dir.hpp"
#include "harness/sweep/report.hpp"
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

/// The pids of this process's children whose command is the stub runner.
std::vector<pid_t> StubChildren() {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = test::ReadText(e.path().string() + "/stat");
    const size_t close = stat.rfind(')');
    if (close == std::string::npos || stat.find("(armsight-stub-r") == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state = 0;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid == ::getpid() && state != 'Z') out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

/// sweep.csv parses strictly (whole rows only) and holds no id twice.
void ExpectWholeRowsOnce(const std::string& csv) {
  const std::string text = test::ReadText(csv);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto t = harness::ReadCsv(csv);  // throws on a partial or corrupt row
  std::set<std::string> ids;
  for (size_t r = 0; r < t.rows.size(); ++r)
    EXPECT_TRUE(ids.insert(t.Cell(r, "id")).second) << t.Cell(r, "id");
}

TEST(SweepFaults, ChildrenKilledAtRandomAreFailedRowsOnceAndResumeRedoesNothing) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir, 300));
  std::set<pid_t> killed;
  std::atomic<bool> done{false};
  std::thread killer([&] {
    std::mt19937 rng(5);
    while (!done && killed.size() < 4) {
      for (pid_t pid : StubChildren()) {
        if (killed.count(pid) || rng() % 3 != 0) continue;
        ::kill(pid, SIGKILL);
        killed.insert(pid);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
  });
  const auto r = harness::RunSweep(spec, Options(dir / "k", 3));
  done = true;
  killer.join();
  ASSERT_GE(killed.size(), 1u);
  EXPECT_EQ(r.ok + r.failed, 12);
  EXPECT_GE(r.failed, 1);  // a kill can land on a run just ending (then it is ok)
  EXPECT_LE(r.failed, static_cast<int>(killed.size()));
  ExpectWholeRowsOnce(dir / "k/sweep.csv");
  const auto t = harness::ReadCsv(dir / "k/sweep.csv");
  ASSERT_EQ(t.rows.size(), 12u);
  int signalled = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    if (t.Cell(i, "status") == "failed (signal 9)") {
      ++signalled;
      EXPECT_TRUE(fs::exists(dir / ("k/runs/" + t.Cell(i, "id") + "/log.txt")));
    } else {
      EXPECT_EQ(t.Cell(i, "status"), "ok");
    }
  }
  EXPECT_EQ(signalled, r.failed);
  auto o = Options(dir / "k");
  o.resume = true;
  const auto again = harness::RunSweep(spec, o);
  EXPECT_EQ(again.skipped, 12);
  EXPECT_EQ(again.ok + again.failed, 0);
}

TEST(SweepFaults, ResumeRemovesWhatAKilledSweepLeftOfItsRuns) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir));
  harness::RunSweep(spec, Options(dir / "ref"));
  // A sweep killed with runs in flight: their folders, partial folders and logs are left.
  const auto grid = harness::ExpandGrid(spec);
  test::WriteText(dir / ("k/runs/" + grid[0].id + ".partial-999999/frames.csv"), "t\n");
  test::WriteText(dir / ("k/runs/" + grid[0].id + ".log"), "half a log\n");
  test::WriteText(dir / ("k/runs/" + grid[1].id + ".failed/FAILED"), "earlier\n");
  test::WriteText(dir / ("k/runs/" + grid[1].id + "/stale.txt"), "earlier\n");
  auto o = Options(dir / "k");
  o.resume = true;
  EXPECT_EQ(harness::RunSweep(spec, o).ok, 12);
  EXPECT_EQ(test::ReadText(dir / "k/sweep.csv"), test::ReadText(dir / "ref/sweep.csv"));
  EXPECT_FALSE(fs::exists(dir / ("k/runs/" + grid[0].id + ".partial-999999")));
  EXPECT_FALSE(fs::exists(dir / ("k/runs/" + grid[0].id + ".log")));
  EXPECT_FALSE(fs::exists(dir / ("k/runs/" + grid[1].id + ".failed")));
  EXPECT_FALSE(fs::exists(dir / ("k/runs/" + grid[1].id + "/stale.txt")));
  EXPECT_EQ(harness::CountFiles(dir / "k"), harness::CountFiles(dir / "ref"));
}

TEST(SweepFaults, AFullDiskStopsTheSweepWithWholeRowsAndResumeFinishes) {
  test::TempDir dir;
  const std::string sweep = WriteSweep(dir);
  harness::RunSweep(harness::LoadSweep(sweep), Options(dir / "ref"));
  // A file size limit (RLIMIT_FSIZE, no root needed) as a disk that fills: sweep.csv cannot grow
  // past 1500 bytes.
  const std::string cmd =
      test::Armsight() + " sweep " + sweep + " --runner " + Stub() + " --jobs 2 --out " + dir / "d";
  auto r = test::RunCommand("prlimit --fsize=1500 " + cmd);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(WithoutProgress(r.err), "armsight sweep: error: cannot append a row to " +
                                        dir / "d/sweep.csv" +
                                        ": File too large (the sweep stopped; sweep.csv holds "
                                        "every finished run: free space and --resume)\n");
  ExpectWholeRowsOnce(dir / "d/sweep.csv");
  const int rows = DataRows(dir / "d/sweep.csv");
  EXPECT_GE(rows, 1);
  EXPECT_LT(rows, 12);
  EXPECT_LE(fs::file_size(dir / "d/sweep.csv"), 1500u);
  r = test::RunCommand(cmd + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(" + std::to_string(12 - rows) + " ok, 0 failed, " + std::to_string(rows) +
                       " already done)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(test::ReadText(dir / "d/sweep.csv"), test::ReadText(dir / "ref/sweep.csv"));
}

TEST(SweepFaults, AWholeTableRewriteThatFailsLeavesTheOldTable) {
  test::TempDir dir;
  const std::string csv = dir / "t.csv";
  harness::SweepTable small;
  small.header = {"id", "status"};
  small.rows = {{"a", "ok"}};
  harness::WriteCsvAtomic(csv, small);
  harness::SweepTable big = small;
  for (int i = 0; i < 200; ++i) big.rows.push_back({"run" + std::to_string(i), "ok"});
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1000, 1000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string msg = ErrorOf([&] { harness::WriteCsvAtomic(csv, big); });
    (void)!::write(fds[1], msg.data(), msg.size());
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string msg;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
    msg.append(buf, static_cast<size_t>(n));
  ::close(fds[0]);
  ::waitpid(pid, nullptr, 0);
  EXPECT_EQ(msg, "cannot write " + csv + ": File too large (it is left as it was)");
  EXPECT_EQ(test::ReadText(csv), "id,status\na,ok\n");
  EXPECT_EQ(harness::CountFiles(dir.path()), 1);  // no temporary file left
}

TEST(SweepFaults, ACutLastLineIsDroppedAndSaidAndACorruptRowIsAnErrorNamingItsLine) {
  test::TempDir dir;
  const auto spec = harness::LoadSweep(WriteSweep(dir));
  harness::RunSweep(spec, Options(dir / "ref"));
  const std::string reference = test::ReadText(dir / "ref/sweep.csv");
  // Cut mid-line: the last row loses its end.
  fs::create_directories(dir / "c");
  const size_t last = reference.rfind('\n', reference.size() - 2);
  test::WriteText(dir / "c/sweep.csv", reference.substr(0, last + 1 + 20));
  auto o = Options(dir / "c");
  o.resume = true;
  const auto r = harness::RunSweep(spec, o);
  EXPECT_EQ(r.notes, (std::vector<std::string>{dir / "c/sweep.csv" +
                                               ":13: a cut-short last line was dropped (a sweep "
                                               "killed while writing it?); its run is redone"}));
  EXPECT_EQ(r.skipped, 11);
  EXPECT_EQ(r.ok, 1);
  EXPECT_EQ(test::ReadText(dir / "c/sweep.csv"), reference);
  // A row with a cell missing in the middle: resume says where and changes nothing.
  std::string corrupt = reference;
  size_t line5 = 0;
  for (int i = 0; i < 4; ++i) line5 = corrupt.find('\n', line5) + 1;
  corrupt.erase(corrupt.find(',', line5), 1);
  test::WriteText(dir / "c/sweep.csv", corrupt);
  const int cells = static_cast<int>(harness::ReadCsv(dir / "ref/sweep.csv").header.size());
  EXPECT_EQ(ErrorOf([&] { harness::RunSweep(spec, o); }),
            dir / "c/sweep.csv" + ":5: expected " + std::to_string(cells) + " cells, got " +
                std::to_string(cells - 1));
  EXPECT_EQ(test::ReadText(dir / "c/sweep.csv"), corrupt);
}

}  // namespace
}  // namespace armsight
