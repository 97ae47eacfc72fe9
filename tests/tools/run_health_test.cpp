// Whether a run's result can be trusted as a whole (harness/pipeline/run_health.hpp): what each
// camera saw, and whether the tracker ever held the robot.
#include "harness/pipeline/run_health.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace armsight {
namespace {

tracker::FrameSet Set(const std::vector<std::pair<std::string, float>>& cameras) {
  tracker::FrameSet set;
  for (const auto& [name, z] : cameras) {
    tracker::DepthFrame d;
    d.camera = name;
    d.depth = {0.0f, z, std::nanf("")};
    set.frames.push_back(d);
  }
  return set;
}

harness::RunSummary Summary(int frames, int tracked, int lost, int no_observation) {
  harness::RunSummary s;
  s.frames = frames;
  s.frames_tracked = tracked;
  s.frames_lost = lost;
  s.frames_no_observation = no_observation;
  return s;
}

TEST(RunHealth, CountsPerCameraAndDegradesOnlyWhenACameraNeverSees) {
  harness::CoverageCounter c;
  for (int k = 0; k < 10; ++k) {
    // front: always a valid pixel, on the robot in frames 0-6; left: never a valid pixel.
    c.Add(Set({{"front", 1.0f}, {"left", 0.0f}}), {k < 7 ? 40L : 0L, 0L});
  }
  ASSERT_EQ(c.cameras().size(), 2u);
  EXPECT_EQ(c.cameras()[0].frames, 10);
  EXPECT_EQ(c.cameras()[0].no_robot_pixel, 3);
  EXPECT_EQ(c.cameras()[1].no_valid_pixel, 10);
  const harness::RunHealth h = harness::AssessRun(c.cameras(), Summary(10, 10, 0, 0));
  EXPECT_EQ(h.status, "degraded");
  EXPECT_EQ(h.warnings, (std::vector<std::string>{
                            "camera 'front': no robot pixel in 3 of its 10 frames",
                            "camera 'left': no valid depth pixel in any of its 10 frame(s)"}));
  // Only the partial gap: a warning of an ok run.
  harness::CoverageCounter partial;
  for (int k = 0; k < 10; ++k) partial.Add(Set({{"front", 1.0f}}), {k < 7 ? 40L : 0L});
  const harness::RunHealth p = harness::AssessRun(partial.cameras(), Summary(10, 10, 0, 0));
  EXPECT_EQ(p.status, "ok");
  EXPECT_EQ(p.warnings.size(), 1u);
  // Never the robot: degraded, said so.
  harness::CoverageCounter never;
  for (int k = 0; k < 4; ++k) never.Add(Set({{"down", 1.0f}}), {0L});
  EXPECT_EQ(
      harness::AssessRun(never.cameras(), Summary(4, 4, 0, 0)).warnings,
      (std::vector<std::string>{
          "camera 'down': no robot pixel in any of its 4 frame(s) (it never sees the robot)"}));
}

TEST(RunHealth, ATrackerLostOnEveryFrameIsDegraded) {
  harness::CoverageCounter c;
  for (int k = 0; k < 5; ++k) c.Add(Set({{"front", 1.0f}}), {40L});
  EXPECT_EQ(harness::AssessRun(c.cameras(), Summary(100, 100, 9, 0)).warnings.size(),
            0u);  // < 10 %: the lost events say it
  const harness::RunHealth tenth = harness::AssessRun(c.cameras(), Summary(100, 100, 10, 0));
  EXPECT_EQ(tenth.status, "ok");
  EXPECT_EQ(
      tenth.warnings,
      (std::vector<std::string>{"the track was lost in 10 of the 100 frames (0 lost event(s))"}));
  EXPECT_EQ(harness::AssessRun(c.cameras(), Summary(100, 100, 50, 0)).status,
            "degraded");  // half or more
  const harness::RunHealth lost = harness::AssessRun(c.cameras(), Summary(5, 5, 5, 0));
  EXPECT_EQ(lost.status, "degraded");
  EXPECT_EQ(lost.warnings,
            (std::vector<std::string>{"the track was lost in every one of the 5 frame(s)"}));
  const harness::RunHealth blind = harness::AssessRun(c.cameras(), Summary(5, 5, 5, 5));
  EXPECT_EQ(blind.warnings,
            (std::vector<std::string>{
                "the tracker had no observation of the robot in any of its 5 tracked frame(s)"}));
  // Without the simulator's labels (a recording) nothing is said about robot pixels.
  harness::CoverageCounter rec;
  rec.Add(Set({{"cam", 1.0f}}));
  EXPECT_FALSE(rec.cameras()[0].robot_known);
  EXPECT_EQ(harness::AssessRun(rec.cameras(), Summary(1, 1, 0, 0)).status, "ok");
}

}  // namespace
}  // namespace armsight
