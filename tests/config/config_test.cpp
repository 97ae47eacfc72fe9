// The configuration layer (config/): the exact message for a bad value of every config section,
// as the user wrote it (key, file, line, units), unknown and duplicate keys, non-finite numbers,
// integers out of range, and what `--set` and `extends` change in a message.
#include "config/check.hpp"
#include "config/field.hpp"
#include "config/yaml_fields.hpp"
#include "harness/scenario/scenario.hpp"
#include "harness/sweep/sweep_file.hpp"
#include "robots/dh.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {

using test::TempDir;
using test::WriteText;

using test::ErrorOf;

// ---- the pieces ----

TEST(ConfigRange, DescribesItsBounds) {
  using config::Range;
  EXPECT_EQ(Range::Above(0).Describe(), "> 0");
  EXPECT_EQ(Range::AtLeast(1).Describe(), ">= 1");
  EXPECT_EQ(Range::AtMost(5).Describe(), "<= 5");
  EXPECT_EQ(Range::Closed(0, 90).Describe(), "in [0, 90]");
  EXPECT_EQ(Range::OpenClosed(0, 1).Describe(), "in (0, 1]");
  EXPECT_EQ(Range::Finite().Describe(), "a finite number");
  EXPECT_EQ(Range::AtLeast(1).DescribeInt(), "an integer in [1, 2147483647]");
  EXPECT_FALSE(Range::Finite().Contains(std::nan("")));
  EXPECT_FALSE(Range::AtLeast(0).Contains(INFINITY));
  EXPECT_TRUE(Range::Closed(0, 90).Contains(90 * config::kDegree,
                                            config::kDegree));  // the bound scaled as the value
  EXPECT_FALSE(Range::Above(0).Contains(0));
  EXPECT_EQ(config::FormatNumber(2e9), "2000000000");
  EXPECT_EQ(config::FormatNumber(-0.0174532925), "-0.0174533");
}

TEST(ConfigCheck, ThrowsAStructuredError) {
  const config::Check c("tof.");
  try {
    c.Compare("max_range_m", 0.3, ">", "min_range_m", 0.5);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "tof.max_range_m: expected > tof.min_range_m (0.5), got 0.3");
    EXPECT_EQ(e.field(), "tof.max_range_m");
    EXPECT_EQ(e.expected(), "> tof.min_range_m (0.5)");
    EXPECT_EQ(e.got(), "0.3");
    EXPECT_EQ(e.other(), "tof.min_range_m");
    EXPECT_STREQ(e.Prefixed("sensor.").what(),
                 "sensor.tof.max_range_m: expected > sensor.tof.min_range_m (0.5), got 0.3");
  }
  EXPECT_EQ(ErrorOf([&] {
              c.InRange("x_deg", -1 * config::kDegree, config::Range::Above(0), config::kDegree);
            }),
            "tof.x_deg: expected > 0, got -1");
}

struct Inner {
  int n = 1;
};
struct Outer {
  double angle_rad = 0;
  Inner inner;
  bool flag = false;
};

const std::vector<config::Field<Outer>>& OuterFields() {
  static const std::vector<config::Field<Outer>> f = config::Concat<Outer>(
      {config::Angle("angle_deg", &Outer::angle_rad, config::Range::Closed(0, 90)),
       config::Flag("flag", &Outer::flag)},
      config::Nested(&Outer::inner, std::vector<config::Field<Inner>>{config::Integer(
                                        "n", &Inner::n, config::Range::Closed(1, 10))}));
  return f;
}

std::string ReadOuter(const std::string& yaml) {
  return ErrorOf([&] {
    const YAML::Node n = YAML::Load(yaml);
    config::YamlReader::CheckDuplicateKeys(n, "t.yaml");
    const config::YamlReader r("t.yaml");
    Outer o;
    config::ReadFields(n, r, "outer", OuterFields(), o);
  });
}

TEST(ConfigFields, ReadConvertAndCheckRanges) {
  const YAML::Node n = YAML::Load("angle_deg: 45\nflag: true\nn: 7\n");
  Outer o;
  config::ReadFields(n, config::YamlReader("t.yaml"), "outer", OuterFields(), o);
  EXPECT_DOUBLE_EQ(o.angle_rad, M_PI / 4);
  EXPECT_TRUE(o.flag);
  EXPECT_EQ(o.inner.n, 7);  // a nested member
  EXPECT_EQ(ReadOuter("angle_deg: 91"), "t.yaml:1: outer.angle_deg: expected in [0, 90], got 91");
  EXPECT_EQ(ReadOuter("angle_deg: .nan"),
            "t.yaml:1: outer.angle_deg: expected a finite number, got '.nan'");
  EXPECT_EQ(ReadOuter("flag: true\nangle_deg: -.inf"),
            "t.yaml:2: outer.angle_deg: expected a finite number, got '-.inf'");
  EXPECT_EQ(ReadOuter("n: 2.5"), "t.yaml:1: outer.n: expected an integer, got 2.5");
  EXPECT_EQ(ReadOuter("n: 1e308"), "t.yaml:1: outer.n: expected an integer in [1, 10], got 1e308");
  EXPECT_EQ(ReadOuter("flag: maybe"), "t.yaml:1: outer.flag: expected true or false, got 'maybe'");
  EXPECT_EQ(ReadOuter("angel_deg: 3"),
            "t.yaml:1: outer.angel_deg: unknown key (did you mean 'angle_deg'?); valid keys: "
            "angle_deg, flag, n");
  EXPECT_EQ(ReadOuter("n: 1\nflag: true\nn: 2\n"), "t.yaml:3: n: duplicate key (first at line 1)");
  // Validation of the struct names the YAML key, in its units.
  Outer bad;
  bad.angle_rad = -2 * config::kDegree;
  EXPECT_EQ(ErrorOf([&] { config::Validate(bad, OuterFields(), "outer."); }),
            "outer.angle_deg: expected in [0, 90], got -2");
}

TEST(ConfigReader, DuplicateKeysAnywhereInAFile) {
  TempDir dir;
  WriteText(dir / "d.yaml", "a:\n  list:\n    - {x: 1, y: 2, x: 3}\n");
  EXPECT_EQ(ErrorOf([&] { config::YamlReader::LoadFile(dir / "d.yaml"); }),
            dir / "d.yaml" + ":3: a.list[0].x: duplicate key (first at line 3)");
}

TEST(ConfigReader, RethrowFindsTheKeyOrTheNearestNodeAbove) {
  const YAML::Node n = YAML::Load("tracker:\n  paper:\n    min_depth_m: 0.5\n");
  const config::YamlReader r("s.yaml");
  const config::ConfigError e("paper.max_depth_m", "> paper.min_depth_m (0.5)", "0.3",
                              "paper.min_depth_m");
  EXPECT_EQ(
      ErrorOf([&] { r.Rethrow(e, n["tracker"], "tracker"); }),
      "s.yaml:3: tracker.paper.max_depth_m: expected > tracker.paper.min_depth_m (0.5), got 0.3");
}

// ---- every section of a scenario ----

class ScenarioMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteText(dir_ / "base.yaml",
              "name: base\nrobot: {path: " + test::BundledRobot() + "}\nrig: " + test::SourceDir() +
                  "/scenarios/rigs/paper_2xr200.yaml\njoints_deg: [0, 0, 0, 0, 0, 0]\n");
  }
  /// The error of a scenario "extends: base.yaml" + `body` (from line 2 on), with `set` overrides.
  std::string Error(const std::string& body, const std::vector<std::string>& set = {}) {
    WriteText(file(), "extends: base.yaml\n" + body);
    return ErrorOf([&] { harness::LoadScenario(file(), set); });
  }
  std::string file() const { return dir_ / "s.yaml"; }
  TempDir dir_;
};

TEST_F(ScenarioMessages, TrackerArticulated) {
  // The examples: the user's key, in degrees; a back-projection key in its own section.
  EXPECT_EQ(Error("tracker:\n  articulated:\n    max_step_deg: -1\n"),
            file() + ":4: tracker.articulated.max_step_deg: expected > 0, got -1");
  EXPECT_EQ(
      Error("tracker:\n  articulated: {pixel_stride: 0}\n"),
      file() + ":3: tracker.articulated.pixel_stride: expected an integer in [1, 16384], got 0");
  EXPECT_EQ(Error("tracker:\n  articulated: {max_observed_points: 2e9}\n"),
            file() +
                ":3: tracker.articulated.max_observed_points: expected an integer in [1, "
                "10000000], got 2e9");
  EXPECT_EQ(Error("tracker:\n  articulated: {threads: 0}\n"),
            file() + ":3: tracker.articulated.threads: expected an integer in [1, 256], got 0");
  EXPECT_EQ(Error("tracker:\n  articulated: {smooth_depth: true, smooth_depth_band_m: 0}\n"),
            file() + ":3: tracker.articulated.smooth_depth_band_m: expected > 0, got 0");
  EXPECT_EQ(Error("tracker:\n  articulated: {loss: cauchy}\n"),
            file() + ":3: tracker.articulated.loss: expected huber or tukey, got 'cauchy'");
  // A rule between two keys names both.
  EXPECT_EQ(Error("tracker:\n  articulated:\n    model_resolution_m: 0.01\n    "
                  "model_to_observation_spacing_m: 0.005\n"),
            file() +
                ":5: tracker.articulated.model_to_observation_spacing_m: expected >= "
                "tracker.articulated.model_resolution_m (0.01), got 0.005");
}

TEST_F(ScenarioMessages, TrackerPaperBackProjectionAndFilters) {
  EXPECT_EQ(Error("tracker:\n  method: paper\n  paper: {max_correspondence_distance_m: 0}\n"),
            file() + ":4: tracker.paper.max_correspondence_distance_m: expected > 0, got 0");
  EXPECT_EQ(
      Error("tracker:\n  paper: {min_depth_m: 0.5, max_depth_m: 0.3}\n"),
      file() +
          ":3: tracker.paper.max_depth_m: expected > tracker.paper.min_depth_m (0.5), got 0.3");
  EXPECT_EQ(Error("tracker:\n  paper: {voxel_m: -0.001}\n"),
            file() + ":3: tracker.paper.voxel_m: expected >= 0, got -0.001");
  EXPECT_EQ(Error("tracker:\n  paper: {links: []}\n"),
            file() + ":3: tracker.paper.links: expected a list of at least 1 name");
  EXPECT_EQ(Error("tracker:\n  method: icp\n"),
            file() + ":3: tracker.method: expected articulated or paper, got 'icp'");
  EXPECT_EQ(Error("tracker:\n  prior: {std_deg: 0}\n"),
            file() + ":3: tracker.prior.std_deg: expected > 0, got 0");
}

TEST_F(ScenarioMessages, SensorStructuredLightAndTof) {
  EXPECT_EQ(Error("sensor:\n  structured_light: {oblique_start_deg: 100}\n"),
            file() + ":3: sensor.structured_light.oblique_start_deg: expected in [0, 90], got 100");
  EXPECT_EQ(Error("sensor:\n  structured_light:\n    oblique_full_deg: 50\n"),
            file() +
                ":4: sensor.structured_light.oblique_full_deg: expected > "
                "sensor.structured_light.oblique_start_deg (60), got 50");
  EXPECT_EQ(Error("sensor:\n  structured_light: {baseline: 0.1}\n")
                .rfind(file() + ":3: sensor.structured_light.baseline: unknown key (did you mean "
                                "'baseline_m'?); valid keys: baseline_m, ",
                       0),
            0u);
  EXPECT_EQ(Error("sensor:\n  preset: kinect_v2\n  tof: {supersample: 100}\n"),
            file() + ":4: sensor.tof.supersample: expected an integer in [1, 16], got 100");
  EXPECT_EQ(Error("sensor:\n  preset: kinect_v2\n  tof:\n    min_range_m: 5\n"),
            // The preset's value: at the section.
            file() + ":5: sensor.tof.max_range_m: expected > sensor.tof.min_range_m (5), got 4.5");
}

TEST_F(ScenarioMessages, PhysicsEnvironmentRigTrajectoryAndTopLevel) {
  EXPECT_EQ(Error("physics: {mode: dynamic, dt_s: 0}\n"),
            file() + ":2: physics.dt_s: expected in [1e-06, 1], got 0");
  EXPECT_EQ(Error("physics: {mode: sometimes}\n"),
            file() + ":2: physics.mode: expected kinematic or dynamic, got 'sometimes'");
  EXPECT_EQ(
      Error("environment:\n  obstacles:\n    - {shape: sphere, radius: -0.1, xyz: [1, 0, 0]}\n"),
      file() + ":4: environment.obstacles[0].radius: expected > 0, got -0.1");
  EXPECT_EQ(Error("rig: ~\ncameras:\n  - name: c\n    preset: realsense_r200\n    position: [2, 0, "
                  "1]\n    look_at: [0, 0, 0.3]\n"
                  "    intrinsics: {width: 1e9}\n"),
            file() + ":8: cameras[0].intrinsics.width: expected an integer in [1, 16384], got 1e9");
  EXPECT_EQ(Error("joints_deg: ~\ntrajectory:\n  start_deg: [0, 0, 0, 0, 0, .nan]\n  segments: "
                  "[{type: hold, duration_s: 1}]\n"),
            file() + ":4: trajectory.start_deg[5]: expected a finite number, got '.nan'");
  EXPECT_EQ(Error("duration_s: -5\n"), file() + ":2: duration_s: expected > 0, got -5");
  EXPECT_EQ(Error("seed: 1e308\n"),
            file() + ":2: seed: expected an integer in [0, 2147483647], got 1e308");
  EXPECT_EQ(Error("seed: 2.5\n"), file() + ":2: seed: expected an integer, got 2.5");
  EXPECT_EQ(Error("timing: {slowdown: .inf}\n"),
            file() + ":2: timing.slowdown: expected a finite number, got '.inf'");
  EXPECT_EQ(Error("scoring: {joints: [0]}\n"),
            file() + ":2: scoring.joints: expected an integer in [1, 6], got 0");
}

TEST_F(ScenarioMessages, DuplicateKeys) {
  EXPECT_EQ(Error("tracker:\n  articulated:\n    max_iterations: 3\n    max_iterations: 4\n"),
            file() + ":5: tracker.articulated.max_iterations: duplicate key (first at line 4)");
  EXPECT_EQ(Error("seed: 1\nseed: 2\n"), file() + ":3: seed: duplicate key (first at line 2)");
  EXPECT_EQ(Error("", {"tracker={method: paper, method: articulated}"}),
            "--set tracker={method: paper, method: articulated}: tracker.method: duplicate key");
}

TEST_F(ScenarioMessages, SetValuesAreCheckedAndNamedAsTheirSource) {
  EXPECT_EQ(Error("", {"tracker.articulated.max_step_deg=-1"}),
            "--set tracker.articulated.max_step_deg=-1: tracker.articulated.max_step_deg: expected "
            "> 0, got -1");
  EXPECT_EQ(Error("", {"seed=1e308"}),
            "--set seed=1e308: seed: expected an integer in [0, 2147483647], got 1e308");
  EXPECT_EQ(Error("", {"tracker.articulated.model_to_observation_spacing_m=0.001"}),
            "--set tracker.articulated.model_to_observation_spacing_m=0.001: "
            "tracker.articulated.model_to_observation_spacing_m: "
            "expected >= tracker.articulated.model_resolution_m (0.004), got 0.001");
}

TEST_F(ScenarioMessages, ExtendsNamesTheFileThatHoldsTheBadValue) {
  WriteText(dir_ / "parent.yaml",
            "extends: base.yaml\ntracker:\n  articulated:\n    max_step_deg: 0\n");
  EXPECT_EQ(ErrorOf([&] {
              WriteText(file(), "extends: parent.yaml\nseed: 2\n");
              harness::LoadScenario(file());
            }),
            dir_ / "parent.yaml" + ":4: tracker.articulated.max_step_deg: expected > 0, got 0");
}

// ---- the other files ----

TEST(ConfigFiles, SweepAndDhTable) {
  TempDir dir;
  WriteText(dir / "base.yaml", "seed: 1\n");
  WriteText(dir / "sweep.yaml", "base: base.yaml\nrepetitions: 0\n");
  EXPECT_EQ(ErrorOf([&] { harness::LoadSweep(dir / "sweep.yaml"); }),
            dir / "sweep.yaml" + ":2: repetitions: expected an integer in [1, 100000], got 0");
  WriteText(
      dir / "sweep.yaml",
      "base: base.yaml\nregression: {baseline: b.csv, tolerances: {tcp_rms_mm: {abs: -1}}}\n");
  EXPECT_EQ(ErrorOf([&] { harness::LoadSweep(dir / "sweep.yaml"); }),
            dir / "sweep.yaml" + ":2: regression.tolerances.tcp_rms_mm.abs: expected >= 0, got -1");
  WriteText(dir / "sweep.yaml",
            "base: base.yaml\naxes: [{name: t, key: seed, values: [1]}]\ncurves: [{x: tt, y: "
            "tcp_rms_mm}]\n");
  EXPECT_EQ(
      ErrorOf([&] { harness::LoadSweep(dir / "sweep.yaml"); }),
      dir / "sweep.yaml" + ":3: curves[0].x: unknown axis 'tt' (did you mean 't'?); valid axes: t");
  WriteText(dir / "dh.yaml", "rows:\n  - {joint: joint_1, d: .inf, a: 0, alpha: 0}\n");
  EXPECT_EQ(ErrorOf([&] { LoadDhTable(dir / "dh.yaml"); }),
            dir / "dh.yaml" + ":2: rows[0].d: expected a finite number, got '.inf'");
  WriteText(dir / "dh.yaml",
            "length_unit: inch\nrows:\n  - {joint: joint_1, d: 0, a: 0, alpha: 0}\n");
  EXPECT_EQ(ErrorOf([&] { LoadDhTable(dir / "dh.yaml"); }),
            dir / "dh.yaml" + ":1: length_unit: expected m or mm, got 'inch'");
}

}  // namespace
}  // namespace armsight
