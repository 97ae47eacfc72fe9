// Scoring records against ground truth (harness/scoring.hpp), on its own: RMS and maximum per
// joint, the TCP error against the geometry of a rotation about the base axis, frame counts,
// lost events, records without truth, percentiles.
#include "harness/robot_args.hpp"
#include "harness/scoring.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace armsight::harness {
namespace {

constexpr double kRad = M_PI / 180.0;

FrameRecord Record(double t, double e1_deg, double e2_deg, bool truth = true) {
  FrameRecord r;
  r.t = t;
  if (truth) r.q_true = Eigen::VectorXd::Zero(6);
  r.q_est = Eigen::VectorXd::Zero(6);
  r.q_est[0] = e1_deg * kRad;
  r.q_est[1] = e2_deg * kRad;
  r.q_std = Eigen::VectorXd::Constant(6, 0.001);
  r.tracker_ms = 10 * (t + 1);
  return r;
}

TEST(Scoring, JointAndTcpErrorsMatchTheirDefinitions) {
  const RobotModel robot = LoadRobotWithTool(BundledRobotPath(), "", false);
  std::vector<FrameRecord> records = {Record(0, 1, 0), Record(1, -1, 2), Record(2, 1, 0), Record(3, -1, 0)};
  const RunSummary s = ScoreRecords(records, robot, {0, 1});
  EXPECT_EQ(s.frames, 4);
  EXPECT_EQ(s.frames_scored, 4);
  EXPECT_NEAR(s.joint_rms_deg[0], 1.0, 1e-12);
  EXPECT_NEAR(s.joint_max_deg[0], 1.0, 1e-12);
  EXPECT_NEAR(s.joint_rms_deg[1], 1.0, 1e-12);  // sqrt(4 / 4)
  EXPECT_NEAR(s.joint_max_deg[1], 2.0, 1e-12);
  EXPECT_EQ(s.joint_rms_deg[2], 0.0);
  EXPECT_NEAR(s.joint_rms_deg_mean, 1.0, 1e-12);
  // Joint 1 turns the TCP (374 mm from the base axis at home) about z: a chord of 2 r sin(1 deg / 2).
  const double chord = 2 * 374.0 * std::sin(0.5 * kRad);
  EXPECT_NEAR(s.tcp_err_mm[0], chord, 1e-6);
  EXPECT_NEAR(s.tcp_err_mm[3], chord, 1e-6);
  EXPECT_GT(s.tcp_err_mm[1], chord);  // joint 2 off too
  EXPECT_NEAR(s.tcp_rms_mm, std::sqrt((3 * chord * chord + s.tcp_err_mm[1] * s.tcp_err_mm[1]) / 4), 1e-9);
  EXPECT_NEAR(s.tcp_max_mm, s.tcp_err_mm[1], 1e-12);
  EXPECT_NEAR(s.tracker_ms_median, 25, 1e-12);  // 10, 20, 30, 40
  EXPECT_NEAR(s.tracker_ms_p95, 38.5, 1e-12);
}

TEST(Scoring, CountsDroppedLostAndUnscoredFrames) {
  const RobotModel robot = LoadRobotWithTool(BundledRobotPath(), "", false);
  std::vector<FrameRecord> r;
  const bool update_lost[] = {false, true, true, false, false, true};
  for (int k = 0; k < 6; ++k) {
    r.push_back(Record(k, 0.5, 0, k != 5));
    r.back().update_lost = update_lost[k];
    r.back().lost = update_lost[k];
  }
  r[4].dropped = true;  // a dropped frame: no update, its estimate still lost-free
  r[4].tracker_ms.reset();
  r[4].update_lost = true;  // ignored: nothing ran on it
  r[2].no_observation = true;
  const RunSummary s = ScoreRecords(r, robot, {0});
  EXPECT_EQ(s.frames, 6);
  EXPECT_EQ(s.frames_tracked, 5);
  EXPECT_EQ(s.frames_dropped, 1);
  EXPECT_EQ(s.frames_no_observation, 1);
  EXPECT_EQ(s.frames_lost, 3);
  EXPECT_EQ(s.lost_events, 2);  // frames 1 and 5
  EXPECT_EQ(s.frames_scored, 5);
  EXPECT_TRUE(std::isnan(s.tcp_err_mm[5]));
  EXPECT_NEAR(s.joint_rms_deg[0], 0.5, 1e-12);
  // No truth at all: counts only.
  for (auto& x : r) x.q_true.reset();
  const RunSummary none = ScoreRecords(r, robot, {0});
  EXPECT_EQ(none.frames_scored, 0);
  EXPECT_EQ(none.joint_rms_deg[0], 0.0);
  EXPECT_EQ(none.lost_events, 2);
}

TEST(Scoring, Percentile) {
  EXPECT_TRUE(std::isnan(Percentile({}, 0.5)));
  EXPECT_EQ(Percentile({3}, 0.95), 3);
  EXPECT_NEAR(Percentile({4, 1, 3, 2}, 0.5), 2.5, 1e-15);
  EXPECT_EQ(Percentile({4, 1, 3, 2}, 1.0), 4);
}

}  // namespace
}  // namespace armsight::harness
