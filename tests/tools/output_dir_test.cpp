// A run owns its --out (harness/outputs/output_dir.hpp): a fresh folder renamed in when complete, a
// refused non-empty folder, a failed run kept aside, names that cannot leave their folder.
#include "harness/outputs/output_dir.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

namespace armsight {
namespace {
namespace fs = std::filesystem;
using test::ErrorOf;

TEST(OutputDir, WritesIntoAPartialSiblingRenamedOntoOutWhenComplete) {
  test::TempDir dir;
  const std::string out = dir / "run";
  harness::OutputDir d(out, false);
  EXPECT_EQ(d.path(), fs::path(out + ".partial-" + std::to_string(::getpid())));
  EXPECT_TRUE(fs::is_directory(d.path()));
  EXPECT_FALSE(fs::exists(out));  // nothing at --out until the run is complete
  test::WriteText((d.path() / "summary.json").string(), "{}\n");
  d.Commit();
  EXPECT_EQ(test::ReadText(out + "/summary.json"), "{}\n");
  EXPECT_FALSE(fs::exists(d.path()));
}

TEST(OutputDir, ANonEmptyOutIsRefusedWithoutForceAndReplacedOnlyOnCommit) {
  test::TempDir dir;
  const std::string out = dir / "run";
  test::WriteText(out + "/old.txt", "earlier run\n");
  test::WriteText(out + "/plots/a.png", "x");
  EXPECT_EQ(ErrorOf([&] { harness::OutputDir d(out, false); }),
            "--out '" + out + "' is not empty (it holds 2 files); pass --force to replace it");
  test::WriteText(dir / "file", "x");
  EXPECT_EQ(ErrorOf([&] { harness::OutputDir d(dir / "file", true); }),
            "--out '" + dir / "file" + "' is not a folder");
  {
    harness::OutputDir d(out, true);
    test::WriteText((d.path() / "new.txt").string(), "new run\n");
    EXPECT_EQ(test::ReadText(out + "/old.txt"),
              "earlier run\n");  // untouched while the new one runs
    d.Commit();
  }
  EXPECT_FALSE(fs::exists(out + "/old.txt"));  // no stale file of the earlier run
  EXPECT_EQ(test::ReadText(out + "/new.txt"), "new run\n");
  EXPECT_EQ(harness::CountFiles(dir.path()), 2);  // run/new.txt and file: no .old or .partial left
}

TEST(OutputDir, AFailedRunIsKeptAsFailedAndTheEarlierResultIsUntouched) {
  test::TempDir dir;
  const std::string out = dir / "run";
  test::WriteText(out + "/summary.json", "{\"status\": \"ok\"}\n");
  {
    harness::OutputDir d(out, true);
    test::WriteText((d.path() / "frames.csv").string(), "t\n0\n");
    d.Fail("camera 'front': stopped delivering frames");
  }
  EXPECT_EQ(test::ReadText(out + "/summary.json"), "{\"status\": \"ok\"}\n");
  EXPECT_EQ(test::ReadText(out + ".failed/FAILED"), "camera 'front': stopped delivering frames\n");
  EXPECT_EQ(test::ReadText(out + ".failed/frames.csv"), "t\n0\n");
  {
    harness::OutputDir d(out, true);  // failed before writing anything: leaves nothing
    d.Fail("no such device");
  }
  EXPECT_EQ(test::ReadText(out + ".failed/FAILED"), "camera 'front': stopped delivering frames\n");
  EXPECT_EQ(harness::CountFiles(dir.path()),
            3);  // run/summary.json, run.failed/{FAILED, frames.csv}
  {
    harness::OutputDir d(out, true);  // neither committed nor failed: an exception went past it
    test::WriteText((d.path() / "timing.csv").string(), "t\n");
  }
  EXPECT_EQ(test::ReadText(out + ".failed/FAILED"), "the run did not finish\n");
  EXPECT_FALSE(fs::exists(out + ".failed/frames.csv"));  // the newer failure replaced the older
  {
    harness::OutputDir d(out, true);
    d.Commit();
  }
  EXPECT_FALSE(fs::exists(out + ".failed"));  // a success makes the earlier failure stale
}

TEST(OutputDir, APartialFolderOfAKilledRunIsRemovedByTheNextRun) {
  test::TempDir dir;
  const std::string out = dir / "run";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    harness::OutputDir d(out, false);
    test::WriteText((d.path() / "frames.csv").string(), "t\n");
    ::_exit(0);  // as a SIGKILL: no destructor, no rename
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  const std::string stale = out + ".partial-" + std::to_string(pid);
  ASSERT_TRUE(fs::exists(stale + "/frames.csv"));
  EXPECT_FALSE(fs::exists(out));
  harness::OutputDir d(out, false);
  EXPECT_FALSE(fs::exists(stale));
  d.Commit();
}

TEST(OutputDir, NamesFromAScenarioCannotLeaveTheirFolder) {
  EXPECT_EQ(harness::SafeJoin("/o", "r200_front", "camera name"), fs::path("/o/r200_front"));
  EXPECT_EQ(harness::SafeJoin("/o", "a.b-c_1.png", "x"), fs::path("/o/a.b-c_1.png"));
  const std::string expected =
      "camera name: expected a name of letters, digits, '_', '-', '.' (at most 100, not '.' or "
      "'..'), got ";
  for (const std::string bad : {"../x", "/abs", "a/b", "", ".", "..", "a b"}) {
    EXPECT_EQ(ErrorOf([&] { harness::SafeJoin("/o", bad, "camera name"); }),
              expected + "'" + bad + "'")
        << bad;
  }
  EXPECT_EQ(ErrorOf([&] { harness::SafeJoin("/o", std::string("a\nb\x01", 4), "camera name"); }),
            expected + "'a\\x0ab\\x01'");
  EXPECT_EQ(ErrorOf([&] { harness::SafeJoin("/o", std::string(101, 'a'), "camera name"); }),
            expected + "'" + std::string(101, 'a') + "'");
}

}  // namespace
}  // namespace armsight
