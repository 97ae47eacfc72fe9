// `armsight sweep` with real `armsight run` children (the engine's own tests use a stub runner):
// a sweep killed with kill -9 after its first row and resumed ends with the same sweep.csv,
// byte for byte, as an uninterrupted one.
#include "harness/sweep/sweep_csv.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

namespace armsight {
namespace {

int DataRows(const std::string& csv) {
  if (!std::filesystem::exists(csv)) return 0;
  const std::string text = test::ReadText(csv);
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines > 0 ? lines - 1 : 0;
}

TEST(SweepRealRuns, KillNineThenResumeGivesTheUninterruptedRows) {
  test::TempDir dir;
  const std::string sweep = dir / "tiny.yaml";
  test::WriteText(sweep,
                  "name: tiny\nbase: " + test::SourceDir() +
                      "/scenarios/paper_2xr200.yaml\n"
                      "set: {duration_s: 0.05, timing.mode: lockstep}\n"
                      "axes:\n  - {name: tracker, key: tracker.method, values: [articulated]}\n"
                      "repetitions: 4\n");
  const std::string exe = test::Armsight();
  auto sweep_cmd = [&](const std::string& out, bool resume) {
    return exe + " sweep " + sweep + " --out " + out + " --jobs 1" + (resume ? " --resume" : "");
  };
  const auto ref = test::RunCommand(sweep_cmd(dir / "ref", false));
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const std::string reference = test::ReadText(dir / "ref/sweep.csv");
  ASSERT_EQ(DataRows(dir / "ref/sweep.csv"), 4);

  const std::string out = dir / "killed", csv = out + "/sweep.csv";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(exe.c_str(), exe.c_str(), "sweep", sweep.c_str(), "--out", out.c_str(), "--jobs", "1",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (DataRows(csv) < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
  const int rows = DataRows(csv);
  EXPECT_GE(rows, 1);
  EXPECT_LT(rows, 4);
  const std::string partial = test::ReadText(csv);
  EXPECT_EQ(partial.back(), '\n');  // whole rows only
  const auto resumed = test::RunCommand(sweep_cmd(out, true));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(rows) + " already done"), std::string::npos)
      << resumed.out;
  EXPECT_EQ(test::ReadText(csv), reference);
}

}  // namespace
}  // namespace armsight
