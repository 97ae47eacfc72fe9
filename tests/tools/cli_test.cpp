// The command line as users and scripts see it: exit codes, stdout JSON, stderr messages.
#include "harness/outputs/output_dir.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace armsight {
namespace {
using test::Armsight;
using test::RunCommand;
namespace fs = std::filesystem;

TEST(Cli, FkDefaultIsHomePoseInContractFormat) {
  const auto r = RunCommand(Armsight() + " fk --robot " + test::BundledRobot());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  const auto& tool0 = j.at("frames").at("tool0");
  const auto p = tool0.at("position_m").get<std::vector<double>>();
  EXPECT_NEAR(p[0], 0.374, 1e-12);
  EXPECT_NEAR(p[1], 0.0, 1e-12);
  EXPECT_NEAR(p[2], 0.630, 1e-12);
  const auto q = tool0.at("quaternion_wxyz").get<std::vector<double>>();
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q[2], std::sqrt(0.5), 1e-12);
  for (const char* f : {"base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6",
                        "flange", "tool0"}) {
    EXPECT_TRUE(j["frames"].contains(f)) << f;
  }
}

TEST(Cli, FkAcceptsUrdfFileAndAngles) {
  const auto r = RunCommand(Armsight() + " fk --robot " + test::BundledRobot() +
                            "/irb120.urdf --q 90,0,0,0,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto p =
      nlohmann::json::parse(r.out)["frames"]["tool0"]["position_m"].get<std::vector<double>>();
  EXPECT_NEAR(p[0], 0.0, 1e-12);
  EXPECT_NEAR(p[1], 0.374, 1e-12);
  const auto neg = RunCommand(Armsight() + " fk --q=-90,0,0,0,0,0");
  ASSERT_EQ(neg.exit_code, 0) << neg.err;
  EXPECT_NEAR(nlohmann::json::parse(neg.out)["frames"]["tool0"]["position_m"][1].get<double>(),
              -0.374, 1e-12);
}

TEST(Cli, FkWithGripper) {
  const auto r = RunCommand(Armsight() + " fk --tool gripper");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["frames"]["gripper_tcp"]["position_m"][0].get<double>(),
              0.464, 1e-12);
}

TEST(Cli, FkBadArgumentsAreClearErrors) {
  auto r = RunCommand(Armsight() + " fk --q 1,2,3,4,5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "armsight fk: error: --q: expected 6 comma-separated joint values (degrees), got 5\n");
  r = RunCommand(Armsight() + " fk --q 1,2,abc,4,5,6");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight fk: error: --q: value 3 ('abc') is not a number\n");
  r = RunCommand(Armsight() + " fk --q 1,2,3x,4,5,6");
  EXPECT_EQ(r.err, "armsight fk: error: --q: value 3 ('3x') is not a number\n");
  r = RunCommand(Armsight() + " fk --robot /nonexistent/robot");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight fk: error: robot path not found: /nonexistent/robot\n");
  r = RunCommand(Armsight() + " fk --bogus");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
}

TEST(Cli, FkOutOfLimitsWarnsButAnswers) {
  const auto r = RunCommand(Armsight() + " fk --q 0,120,0,0,0,0");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "warning: joint_2 = 120 deg is outside its limits [-110, 110] deg\n");
  EXPECT_NO_THROW(nlohmann::json::parse(r.out));
}

TEST(Cli, FkRobotFolderWithoutUrdf) {
  test::TempDir dir;
  const auto r = RunCommand(Armsight() + " fk --robot " + dir.path().string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight fk: error: no URDF (*.urdf) in robot folder " + dir.path().string() +
                       " (nor in its urdf/)\n");
}

TEST(Cli, ModelMissingMeshIsAClearError) {
  test::TempDir dir;
  test::WriteText(dir / "r/r.urdf",
                  "<robot name=\"r\">\n<link name=\"a\"><visual><geometry>\n"
                  "<mesh filename=\"gone.stl\"/></geometry></visual></link></robot>\n");
  const auto r =
      RunCommand(Armsight() + " model --robot " + (dir / "r") + " --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight model: error: " + (dir / "r/r.urdf") +
                       ":3: link 'a' <visual>: mesh file not found: 'gone.stl' (looked at " +
                       (dir / "r/gone.stl") + ")\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out/report.md"));
}

TEST(Cli, DhCheckAgreesForBundledTableNotForPaperTable) {
  auto r = RunCommand(Armsight() + " dh --samples 200");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("-> AGREES"), std::string::npos) << r.out;
  r = RunCommand(Armsight() + " dh --samples 200 --table " + test::BundledRobot() +
                 "/dh_paper_table_iii.yaml");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.out.find("-> DOES NOT AGREE"), std::string::npos) << r.out;
}

// --- Bad input, by class (docs/cli.md "The command line"; docs/architecture.md "Output
// folders"). ---

/// A one-camera scenario (ideal sensor, 4 frames) with `camera` as its cameras entry.
std::string OneCameraScenario(const test::TempDir& dir, const std::string& name,
                              const std::string& camera) {
  const std::string path = dir / (name + ".yaml");
  test::WriteText(path, "name: " + name + "\nextends: " + test::SourceDir() +
                            "/scenarios/paper_2xr200.yaml\nrig: ~\n" + "cameras:\n  - " + camera +
                            "\nsensor: {preset: ideal}\nduration_s: 0.05\n");
  return path;
}
const char* const kFrontCamera =
    "{name: front, preset: realsense_r200, xyz: [1.3, 0, 1.28], rpy_deg: [0, 30, 180]}";

TEST(CliBadInput, RangeMessagesAreReadable) {
  struct Case {
    std::string args, err;
  };
  const std::vector<Case> cases = {
      {"render x.yaml --out o --frames 0",
       "armsight render: error: --frames: expected an integer in 1..100000, got 0 (see armsight "
       "render --help)"},
      {"sweep x.yaml --out o --jobs 1e9",
       "armsight sweep: error: --jobs: expected an integer in 1..256, got 1e9 (see armsight sweep "
       "--help)"},
      {"dh --samples 99999999999",
       "armsight dh: error: --samples: expected an integer in 1..1000000, got 99999999999 (see "
       "armsight dh --help)"},
      {"dh --tol-mm -1",
       "armsight dh: error: --tol-mm: expected a number > 0, got -1 (see armsight dh --help)"},
      {"model --out o --resolution nan",
       "armsight model: error: --resolution: expected a number in 0.5..100, got nan (see armsight "
       "model --help)"},
      {"track --source dir:x --out o --timeout -1",
       "armsight track: error: --timeout: expected a number in 0.001..86400, got -1 (see armsight "
       "track --help)"},
      {"calibrate x.yaml --perturb-deg 1e308",
       "armsight calibrate: error: --perturb-deg: expected a number in 0..180, got 1e308 (see "
       "armsight calibrate --help)"},
      {"run x.yaml --out o --overlays -3",
       "armsight run: error: --overlays: expected an integer in 0..100, got -3 (see armsight run "
       "--help)"},
  };
  for (const auto& c : cases) {
    const auto r = RunCommand(Armsight() + " " + c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args;
    EXPECT_EQ(r.err, c.err + "\n") << c.args;
    EXPECT_EQ(r.err.find("797693"), std::string::npos) << c.args;  // no 309-digit bound
  }
}

TEST(CliBadInput, HugeSizesAndValuesAreClearErrorsNotBadAlloc) {
  test::TempDir dir;
  auto r = RunCommand(Armsight() + " fk --q 1e308,0,0,0,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "armsight fk: error: --q: value 1 ('1e308') is out of range (at most 1000000 in "
            "magnitude)\n");
  const std::string wide =
      OneCameraScenario(dir, "wide",
                        "{name: front, preset: realsense_r200, xyz: [1.3, 0, 1.28], "
                        "rpy_deg: [0, 30, 180], intrinsics: {width: 100000, height: 100000}}");
  r = RunCommand(Armsight() + " run " + wide + " --out " + dir / "o");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "armsight run: error: " + wide +
                ":5: cameras[0].intrinsics.width: expected an integer in [1, 16384], got 100000\n");
  const std::string ok = OneCameraScenario(dir, "ok", kFrontCamera);
  r = RunCommand(Armsight() + " run " + ok + " --out " +
                 dir / "o --set duration_s=1e300");  // was a segfault
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "armsight run: error: scenario 'ok': duration_s = 1e+300 s at 60 Hz is 6e+301 frames; "
            "at most 10000000\n");
  r = RunCommand(Armsight() + " track --source dir:x --out o --depth-mode 100000x100000@30");
  EXPECT_EQ(r.err,
            "armsight track: error: --depth-mode: expected WIDTHxHEIGHT@FPS (e.g. 640x480@30), got "
            "'100000x100000@30'\n");
  r = RunCommand(Armsight() + " track --source dir:x --out o --speed inf");
  EXPECT_EQ(r.err, "armsight track: error: --speed: expected a number > 0 or 'max', got 'inf'\n");
}

TEST(CliBadInput, FoldersGivenAsFilesAndMissingOrEmptyFiles) {
  test::TempDir dir;
  fs::create_directories(dir / "d");
  test::WriteText(dir / "empty.yaml", "");
  for (const std::string sub : {"run", "render"}) {
    auto r = RunCommand(Armsight() + " " + sub + " " + dir / "d" + " --out " + dir / "o");
    EXPECT_EQ(r.exit_code, 1) << sub;
    EXPECT_EQ(r.err, "armsight " + sub + ": error: scenario: expected a file, got the folder '" +
                         dir / "d" + "' (see armsight " + sub + " --help)\n");
    r = RunCommand(Armsight() + " " + sub + " " + dir / "empty.yaml" + " --out " + dir / "o");
    EXPECT_EQ(r.err, "armsight " + sub + ": error: " + dir / "empty.yaml" +
                         ": expected a map of scenario keys\n");
    r = RunCommand(Armsight() + " " + sub + " " + dir / "none.yaml" + " --out " + dir / "o");
    EXPECT_EQ(r.err, "armsight " + sub + ": error: file not found: " + dir / "none.yaml" + "\n");
  }
  auto r = RunCommand(Armsight() + " sweep " + dir / "d" + " --out " + dir / "o");
  EXPECT_EQ(r.err, "armsight sweep: error: sweep: expected a file, got the folder '" + dir / "d" +
                       "' (see armsight sweep --help)\n");
  r = RunCommand(Armsight() + " dh --table " + dir / "d");
  EXPECT_EQ(r.err, "armsight dh: error: --table: expected a file, got the folder '" + dir / "d" +
                       "' (see armsight dh --help)\n");
  r = RunCommand(Armsight() + " track --source dir:" + dir / "d" + " --rig " + dir / "d" +
                 " --out " + dir / "o");
  EXPECT_EQ(r.err, "armsight track: error: --rig: expected a file, got the folder '" + dir / "d" +
                       "' (see armsight track --help)\n");
  EXPECT_FALSE(fs::exists(dir / "o"));
}

TEST(CliBadInput, ARunOwnsItsOut) {
  test::TempDir dir;
  const std::string scenario = OneCameraScenario(dir, "own", kFrontCamera);
  const std::string run = Armsight() + " run " + scenario + " --quiet --overlays 0 --out ";
  auto r = RunCommand(run + dir / "o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::WriteText(dir / "o/stale_from_an_earlier_run.csv", "x");
  const long files = harness::CountFiles(dir / "o");
  r = RunCommand(run + dir / "o");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight run: error: --out '" + dir / "o" + "' is not empty (it holds " +
                       std::to_string(files) + " files); pass --force to replace it\n");
  r = RunCommand(run + dir / "o --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o/stale_from_an_earlier_run.csv"));
  EXPECT_EQ(harness::CountFiles(dir.path()),
            harness::CountFiles(dir / "o") + 1);  // no .partial or .old left beside it
  test::WriteText(dir / "file", "x");
  r = RunCommand(run + dir / "file");
  EXPECT_EQ(r.err, "armsight run: error: --out '" + dir / "file" + "' is not a folder\n");
  r = RunCommand(run + "/proc/armsight_out");  // unwritable (even for root)
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("armsight run: error: --out '/proc/armsight_out': cannot create "
                        "/proc/armsight_out.partial-",
                        0),
            0u)
      << r.err;
  // The other commands that write a folder own it the same way.
  test::WriteText(dir / "m/x", "x");
  r = RunCommand(Armsight() + " model --out " + dir / "m");
  EXPECT_EQ(r.err, "armsight model: error: --out '" + dir / "m" +
                       "' is not empty (it holds 1 file); pass --force to replace it\n");
  r = RunCommand(Armsight() + " render " + scenario + " --out " + dir / "m");
  EXPECT_EQ(r.err, "armsight render: error: --out '" + dir / "m" +
                       "' is not empty (it holds 1 file); pass --force to replace it\n");
  r = RunCommand(Armsight() + " calibrate " + scenario + " --out " + dir / "m");
  EXPECT_EQ(r.err, "armsight calibrate: error: --out '" + dir / "m" +
                       "' is not empty (it holds 1 file); pass --force to replace it\n");
}

TEST(CliBadInput, NamesThatWouldWriteOutsideOutAreRejectedAtLoad) {
  test::TempDir dir;
  for (const std::string name : {"../x", "/abs", "a/b", "..", ""}) {
    const std::string s = OneCameraScenario(
        dir, "names",
        "{name: '" + name +
            "', preset: realsense_r200, xyz: [1.3, 0, 1.28], rpy_deg: [0, 30, 180]}");
    const auto r = RunCommand(Armsight() + " run " + s + " --out " + dir / "o");
    EXPECT_EQ(r.exit_code, 1) << name;
    EXPECT_EQ(r.err, "armsight run: error: " + s +
                         ":5: cameras[0].name: expected a name of letters, digits, '_', '-', '.' "
                         "(at most 100, not '.' or '..'), got '" +
                         name + "'\n");
  }
  EXPECT_EQ(harness::CountFiles(dir.path()), 1);  // only the scenario: nothing written anywhere
  EXPECT_FALSE(fs::exists(dir.path().parent_path() / "x"));
}

TEST(CliBadInput, ACameraThatNeverSeesTheRobotIsADegradedRunNotASuccess) {
  test::TempDir dir;
  // Turned round: it looks away from the robot, at nothing.
  const std::string s = OneCameraScenario(
      dir, "away",
      "{name: away, preset: realsense_r200, xyz: [1.3, 0, 1.28], rpy_deg: [0, 30, 0]}");
  const auto r = RunCommand(Armsight() + " run " + s + " --quiet --overlays 0 --out " + dir / "o");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_EQ(
      r.err,
      "armsight run: warning: camera 'away': no valid depth pixel in any of its 4 frame(s)\n"
      "armsight run: warning: the tracker had no observation of the robot in any of its 4 tracked "
      "frame(s)\n"
      "armsight run: degraded: 2 warning(s) above; summary.json has \"status\": \"degraded\" (" +
          dir / "o/report.md" + ")\n");
  const auto j = nlohmann::json::parse(test::ReadText(dir / "o/summary.json"));
  EXPECT_EQ(j.at("status"), "degraded");
  EXPECT_EQ(j.at("warnings").size(), 2u);
  EXPECT_NE(test::ReadText(dir / "o/report.md")
                .find("**Degraded: this result cannot be trusted as a whole.**"),
            std::string::npos);
  // The robot out of view but the table seen: no robot pixel, said per camera.
  const std::string t = OneCameraScenario(dir, "table",
                                          "{name: down, preset: realsense_r200, position: [0.45, "
                                          "0, 1.2], look_at: [0.45, 0.35, 0.75]}");
  const auto r2 = RunCommand(Armsight() + " run " + t + " --quiet --overlays 0 --out " + dir / "t");
  EXPECT_EQ(r2.exit_code, 4) << r2.err;
  EXPECT_EQ(r2.err.substr(0, r2.err.find('\n')),
            "armsight run: warning: camera 'down': no robot pixel in any of its 4 frame(s) (it "
            "never sees the robot)");
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub : {"dh", "fk", "model"}) {
    const auto r = RunCommand(Armsight() + " " + sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("--robot"), std::string::npos) << sub << ": " << r.out;
  }
  const auto top = RunCommand(Armsight() + " --help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("fk"), std::string::npos);
  const auto none = RunCommand(Armsight());
  EXPECT_NE(none.exit_code, 0);
}

}  // namespace
}  // namespace armsight
