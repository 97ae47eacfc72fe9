// The committed meshes and URDFs are what the generator makes: regenerate and compare bytes.
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {
namespace fs = std::filesystem;

TEST(Meshgen, CommittedModelsAreUpToDate) {
  test::TempDir dir;
  const auto r = test::RunCommand(test::BinDir() + "/armsight-make-models " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path() / "robots")) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), dir.path());
    const fs::path committed = fs::path(test::SourceDir()) / rel;
    ASSERT_TRUE(fs::exists(committed)) << rel << " is generated but not committed";
    EXPECT_TRUE(test::ReadText(entry.path().string()) == test::ReadText(committed.string()))
        << rel << " differs from the generator's output: run build/bin/armsight-make-models .";
    ++files;
  }
  EXPECT_EQ(
      files,
      7 + 2 + 7 + 2 +
          2);  // IRB 120: 7 link meshes, URDF, package.xml; as built: same; gripper mesh + URDF
}

}  // namespace
}  // namespace armsight
