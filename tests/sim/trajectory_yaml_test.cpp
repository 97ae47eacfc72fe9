// Joint-space trajectories: exact endpoints, continuity, derivatives, caps, synchronisation,
// sines, holds, validation messages and the YAML form. Limits are the bundled IRB 120's:
// joint_1 ±165, joint_2 ±110, joint_3 [-110, 70], joint_4 ±160, joint_5 ±120, joint_6 ±400 deg;
// velocity 250, 250, 250, 320, 320, 420 deg/s.
#include "sim/world/trajectory.hpp"

#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "trajectory_test_util.hpp"
#include "sim/world/trajectory_yaml.hpp"

#include <yaml-cpp/yaml.h>

namespace armsight::sim {
namespace {

using namespace trajectory_test;

const char* kExampleYaml = R"(start_deg: [0, 0, 0, 0, 0, 0]
segments:
  - {type: move, to_deg: [30, 20, -10, 0, 45, 0], speed_deg_s: 90, accel_deg_s2: 360}
  - {type: sine, amplitude_deg: [20, 10, 0, 0, 0, 0], peak_speed_deg_s: [90, 45, 0, 0, 0, 0], duration_s: 4, ramp_s: 0.5}
  - {type: hold, duration_s: 1}
  - type: move
    to_deg: [-30, 10, 0, 20, 0, 90]
    speed_deg_s: [100, 100, 100, 200, 200, 300]
)";

void ExpectSameMotion(const Trajectory& a, const Trajectory& b) {
  ASSERT_NEAR(a.Duration(), b.Duration(), 1e-12);
  for (int k = 0; k <= 2000; ++k) {
    const double t = -0.1 + (a.Duration() + 0.2) * k / 2000;
    ASSERT_LT((a.Position(t) - b.Position(t)).cwiseAbs().maxCoeff(), 1e-12) << t;
    ASSERT_LT((a.Velocity(t) - b.Velocity(t)).cwiseAbs().maxCoeff(), 1e-11) << t;
  }
}

TEST(TrajectoryYaml, ParsesTheSameMotionAsTheCppApi) {
  const Trajectory from_yaml = TrajectoryFromYaml(YAML::Load(kExampleYaml), Robot(), "scene.yaml");
  MoveSegment last;
  last.target = Deg({-30, 10, 0, 20, 0, 90});
  last.max_speed = Deg({100, 100, 100, 200, 200, 300});
  const Trajectory cpp(
      Robot(), Zero(),
      {Move(Deg({30, 20, -10, 0, 45, 0}), 90, 360),
       Sine(Deg({20, 10, 0, 0, 0, 0}), Deg({90, 45, 0, 0, 0, 0}), 4, 0.5), HoldSegment{1}, last});
  ExpectSameMotion(from_yaml, cpp);
  EXPECT_NEAR(from_yaml.SegmentStart(3), 0.75 + 4 + 1, 1e-12);
}

TEST(TrajectoryYaml, ValuesWrittenAtTheLimitsAreAccepted) {
  // 70 deg is 1.2217304763960306 rad; the URDF's limit is 1.22173047639603. Same for 250 deg/s.
  const Trajectory traj =
      TrajectoryFromYaml(YAML::Load("start_deg: [-165, -110, -110, -160, -120, -400]\n"
                                    "segments:\n"
                                    "  - {type: move, to_deg: [165, 110, 70, 160, 120, 400], "
                                    "speed_deg_s: [250, 250, 250, 320, 320, 420]}\n"),
                         Robot(), "t.yaml");
  EXPECT_NEAR(traj.End()[2], 70 * kDeg, 1e-15);
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(traj.PeakSpeed()[i], Robot().joints[Robot().q_joints[i]].max_velocity) << i;
  }
}

TEST(TrajectoryYaml, RoundTripThroughText) {
  const Trajectory original = Mixed();
  const std::string text = YAML::Dump(TrajectoryToYaml(original));
  const Trajectory back = TrajectoryFromYaml(YAML::Load(text), Robot(), "dumped.yaml");
  ExpectSameMotion(original, back);
  const Trajectory example = TrajectoryFromYaml(YAML::Load(kExampleYaml), Robot(), "scene.yaml");
  ExpectSameMotion(example, TrajectoryFromYaml(YAML::Load(YAML::Dump(TrajectoryToYaml(example))),
                                               Robot(), "dumped.yaml"));
}

/// The message thrown for this YAML text, "" when none.
std::string YamlError(const std::string& text) {
  try {
    TrajectoryFromYaml(YAML::Load(text), Robot(), "t.yaml");
  } catch (const std::runtime_error& e) { return e.what(); }
  return "";
}

/// A document with these segment lines (starting at line 3).
std::string Doc(const std::string& segment_lines) {
  return "start_deg: [0, 0, 0, 0, 0, 0]\nsegments:\n" + segment_lines;
}

TEST(TrajectoryYaml, ErrorMessagesNameFileLineAndKey) {
  EXPECT_EQ(YamlError(Doc("  - {type: hold, duration_s: 1}\n"
                          "  - type: sine\n"
                          "    amplitude_deg: [20, 10, 0, 0, 0]\n"
                          "    peak_speed_deg_s: [90, 45, 0, 0, 0, 0]\n"
                          "    duration_s: 4\n")),
            "t.yaml:5: trajectory.segments[1].amplitude_deg: expected 6 values, got 5");
  EXPECT_EQ(YamlError(Doc("  - {type: hold, duration_s: 1, speed: 3}\n")),
            "t.yaml:3: trajectory.segments[0].speed: unknown key; valid keys: type, duration_s");
  EXPECT_EQ(YamlError(Doc("  - {type: move, to_deg: [0, 0, 0, 0, 0, 0], sped_deg_s: 3}\n")),
            "t.yaml:3: trajectory.segments[0].sped_deg_s: unknown key (did you mean "
            "'speed_deg_s'?); valid keys: type, to_deg, speed_deg_s, accel_deg_s2");
  EXPECT_EQ(YamlError(Doc("  - type: hold\n    duration_s: abc\n")),
            "t.yaml:4: trajectory.segments[0].duration_s: expected a number, got 'abc'");
  EXPECT_EQ(YamlError(Doc("  - {type: move, to_deg: [0, x, 0, 0, 0, 0]}\n")),
            "t.yaml:3: trajectory.segments[0].to_deg[1]: expected a number, got 'x'");
  EXPECT_EQ(YamlError(Doc("  - {type: sine, amplitude_deg: 5, peak_speed_deg_s: [0, 0, 0, 0, 0, "
                          "0], duration_s: 1}\n")),
            "t.yaml:3: trajectory.segments[0].amplitude_deg: expected a list of 6 numbers");
  EXPECT_EQ(YamlError(Doc("  - {type: hold, duration_s: [1]}\n")),
            "t.yaml:3: trajectory.segments[0].duration_s: expected a number, got a list");
  EXPECT_EQ(YamlError(Doc("  - {type: hold, duration_s: 1}\n"
                          "  - type: sine\n"
                          "    amplitude_deg: [20, 10, 0, 0, 0, 0]\n"
                          "    peak_speed_deg_s: [90, 45, 0, 0, 0, 0]\n")),
            "t.yaml:4: trajectory.segments[1]: missing key 'duration_s'");
  EXPECT_EQ(YamlError(Doc("  - {type: spin, duration_s: 1}\n")),
            "t.yaml:3: trajectory.segments[0].type: expected move, sine or hold, got 'spin'");
  EXPECT_EQ(YamlError(Doc("  - {duration_s: 1}\n")),
            "t.yaml:3: trajectory.segments[0]: missing key 'type'");
  EXPECT_EQ(YamlError("start_deg: [0, 0, 0, 0, 0, 0]\n"),
            "t.yaml:1: trajectory: missing key 'segments'");
  EXPECT_EQ(YamlError("start_deg: [0, 0, 0, 0, 0, 0]\nsegments: []\n"),
            "t.yaml:2: trajectory.segments: expected a non-empty list of segments");
  EXPECT_EQ(YamlError("start: [0, 0, 0, 0, 0, 0]\nsegments: []\n"),
            "t.yaml:1: trajectory.start: unknown key; valid keys: start_deg, segments");
  // What the Trajectory rejects, pointed at the YAML key of the offending value.
  EXPECT_EQ(YamlError(Doc("  - {type: hold, duration_s: 1}\n"
                          "  - type: move\n"
                          "    to_deg: [0, 0, 95, 0, 0, 0]\n")),
            "t.yaml:5: trajectory.segments[1].to_deg: joint_3 target 95 deg is outside the limits "
            "[-110, 70] deg");
  EXPECT_EQ(YamlError(Doc("  - {type: move, to_deg: [0, 0, 0, 0, 0, 0], speed_deg_s: 300}\n")),
            "t.yaml:3: trajectory.segments[0].speed_deg_s: joint_1 speed cap 300 deg/s is above "
            "the joint's velocity limit 250 deg/s");
  EXPECT_EQ(YamlError(Doc("  - {type: hold, duration_s: 0}\n")),
            "t.yaml:3: trajectory.segments[0].duration_s: duration 0 s must be positive");
  EXPECT_EQ(YamlError(Doc("  - {type: move, to_deg: [0, 0, 70.001, 0, 0, 0]}\n")),
            "t.yaml:3: trajectory.segments[0].to_deg: joint_3 target 70.001 deg is outside the "
            "limits [-110, 70] deg");
  EXPECT_EQ(YamlError(Doc("  - {type: move, to_deg: [0, 0, 0, 0, 0, 0], speed_deg_s: 250.001}\n")),
            "t.yaml:3: trajectory.segments[0].speed_deg_s: joint_1 speed cap 250.001 deg/s is "
            "above the joint's velocity limit 250 deg/s");
  EXPECT_EQ(
      YamlError("start_deg: [0, 0, 0, 0, 200, 0]\nsegments: [{type: hold, duration_s: 1}]\n"),
      "t.yaml:1: trajectory.start_deg: joint_5 at 200 deg is outside the limits [-120, 120] deg");
}

}  // namespace
}  // namespace armsight::sim
