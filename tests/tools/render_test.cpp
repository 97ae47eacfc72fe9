// `armsight render`: outputs, determinism, scenario errors.
#include "sources/depth_png.hpp"
#include "sources/dir_frame_source.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {
namespace fs = std::filesystem;
using test::Armsight;
using test::RunCommand;

std::string Scenario(const std::string& extra) {
  return "name: t\nrobot: {path: " + test::BundledRobot() + "}\nrig: " + test::SourceDir() +
         "/scenarios/rigs/paper_2xr200.yaml\njoints_deg: [10, 20, -10, 0, 30, 0]\nduration_s: 1\n" +
         extra;
}

TEST(Render, WritesEveryFileAndIsByteIdenticalForOneSeed) {
  test::TempDir dir;
  test::WriteText(dir / "s.yaml", Scenario("seed: 3\n"));
  auto r = RunCommand(Armsight() + " render " + (dir / "s.yaml") + " --out " + (dir / "a") +
                      " --frames 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCommand(Armsight() + " render " + (dir / "s.yaml") + " --out " + (dir / "b") +
                 " --frames 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "a")) {
    if (!e.is_regular_file()) continue;
    ++files;
    const fs::path rel = fs::relative(e.path(), dir / "a");
    EXPECT_TRUE(test::ReadText(e.path().string()) ==
                test::ReadText((dir.path() / "b" / rel).string()))
        << rel;
  }
  // cameras.yaml labels.yaml truth.csv contacts.csv preview.png 2 clouds; per camera: info,
  // timestamps.csv + 3 x 2 images.
  EXPECT_EQ(files, 7 + 2 * 8);
  for (const char* f : {"r200_front/depth_000001.png", "r200_left/label_000000.png",
                        "r200_front/preview_000000.png", "r200_left/camera_info.yaml",
                        "r200_left/timestamps.csv", "cloud_000001.pcd"}) {
    EXPECT_TRUE(fs::exists(dir / ("a/" + std::string(f)))) << f;
  }
  EXPECT_NE(
      test::ReadText(dir / "a/r200_front/camera_info.yaml").find("distortion_model: plumb_bob"),
      std::string::npos);
}

TEST(Render, AnotherSeedChangesTheNoiseNotTheTruth) {
  test::TempDir dir;
  test::WriteText(dir / "s1.yaml", Scenario("seed: 1\n"));
  test::WriteText(dir / "s2.yaml", Scenario("seed: 2\n"));
  ASSERT_EQ(
      RunCommand(Armsight() + " render " + (dir / "s1.yaml") + " --out " + (dir / "a")).exit_code,
      0);
  ASSERT_EQ(
      RunCommand(Armsight() + " render " + (dir / "s2.yaml") + " --out " + (dir / "b")).exit_code,
      0);
  EXPECT_FALSE(test::ReadText(dir / "a/r200_front/depth_000000.png") ==
               test::ReadText(dir / "b/r200_front/depth_000000.png"));
  EXPECT_TRUE(test::ReadText(dir / "a/r200_front/label_000000.png") ==
              test::ReadText(dir / "b/r200_front/label_000000.png"));
}

TEST(Render, DepthPngHoldsMillimetres) {
  test::TempDir dir;
  test::WriteText(dir / "s.yaml", "robot: {path: " + test::BundledRobot() +
                                      "}\ncameras:\n  - {name: c, preset: ideal_vga, "
                                      "position: [1.5, 0, 0.5], look_at: [0, 0, 0.3]}\n");
  ASSERT_EQ(
      RunCommand(Armsight() + " render " + (dir / "s.yaml") + " --out " + (dir / "o")).exit_code,
      0);
  // Read back as the dir: source reads it (the size checked against 640 x 480).
  const std::vector<float> d = sources::ReadDepthPngMm(dir / "o/c/depth_000000.png", 640, 480);
  // The table top under the camera's centre ray and the robot: depths between 1 and 2 m.
  int valid = 0;
  for (float z : d) {
    if (z == 0) continue;
    ++valid;
    EXPECT_GT(z, 0.9f);
    EXPECT_LT(z, 2.5f);
  }
  EXPECT_GT(valid, 10000);
}

TEST(Render, ScenarioErrorsAreClear) {
  test::TempDir dir;
  auto r = RunCommand(Armsight() + " render " + (dir / "missing.yaml") + " --out " + (dir / "o"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight render: error: file not found: " + (dir / "missing.yaml") + "\n");
  test::WriteText(dir / "nocam.yaml", "robot: {path: " + test::BundledRobot() + "}\n");
  r = RunCommand(Armsight() + " render " + (dir / "nocam.yaml") + " --out " + (dir / "o"));
  EXPECT_EQ(r.err, "armsight render: error: " + (dir / "nocam.yaml") +
                       ":1: no camera: give 'rig' (a rig file) or a 'cameras' list\n");
  test::WriteText(dir / "typo.yaml", Scenario("sead: 3\n"));
  r = RunCommand(Armsight() + " render " + (dir / "typo.yaml") + " --out " + (dir / "o"));
  EXPECT_NE(r.err.find(":6: sead: unknown key (did you mean 'seed'?)"), std::string::npos) << r.err;
  test::WriteText(dir / "bad.yaml", "robot: {path: [1, 2\n");
  r = RunCommand(Armsight() + " render " + (dir / "bad.yaml") + " --out " + (dir / "o"));
  EXPECT_NE(r.err.find("malformed YAML"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
}

}  // namespace
}  // namespace armsight
