// Scoring records against ground truth (harness/pipeline/scoring.hpp), on its own: RMS and maximum
// per joint, the TCP error against the geometry of a rotation about the base axis, frame counts,
// lost events, records without truth, percentiles.
#include "harness/outputs/cramer_rao_outputs.hpp"
#include "harness/scenario/robot_args.hpp"
#include "harness/pipeline/scoring.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "robots/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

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
  std::vector<FrameRecord> records = {Record(0, 1, 0), Record(1, -1, 2), Record(2, 1, 0),
                                      Record(3, -1, 0)};
  const RunSummary s = ScoreRecords(records, robot, {0, 1});
  EXPECT_EQ(s.frames, 4);
  EXPECT_EQ(s.frames_scored, 4);
  EXPECT_NEAR(s.joint_rms_deg[0], 1.0, 1e-12);
  EXPECT_NEAR(s.joint_max_deg[0], 1.0, 1e-12);
  EXPECT_NEAR(s.joint_rms_deg[1], 1.0, 1e-12);  // sqrt(4 / 4)
  EXPECT_NEAR(s.joint_max_deg[1], 2.0, 1e-12);
  EXPECT_EQ(s.joint_rms_deg[2], 0.0);
  EXPECT_NEAR(s.joint_rms_deg_mean, 1.0, 1e-12);
  // Joint 1 turns the TCP (374 mm from the base axis at home) about z: a chord of 2 r sin(1 deg /
  // 2).
  const double chord = 2 * 374.0 * std::sin(0.5 * kRad);
  EXPECT_NEAR(s.tcp_err_mm[0], chord, 1e-6);
  EXPECT_NEAR(s.tcp_err_mm[3], chord, 1e-6);
  EXPECT_GT(s.tcp_err_mm[1], chord);  // joint 2 off too
  EXPECT_NEAR(s.tcp_rms_mm, std::sqrt((3 * chord * chord + s.tcp_err_mm[1] * s.tcp_err_mm[1]) / 4),
              1e-9);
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
  EXPECT_EQ(Percentile({4, 1, 3, 2}, 0.0), 1);
  for (double bad : {-0.1, 1.5, std::nan("")}) {
    try {
      Percentile({1, 2}, bad);
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("Percentile: expected p in [0, 1], got ", 0), 0u)
          << e.what();
    }
  }
}

TEST(Scoring, PercentileMatchesASortedArrayOracle) {
  // The oracle: sort, then interpolate between the ranks floor(p (n-1)) and ceil(p (n-1)).
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> v(1 + rng() % 40);
    for (double& x : v) x = trial % 4 == 0 ? std::round(u(rng) / 10) : u(rng);  // ties too
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (double p : {0.0, 0.05, 0.25, 0.5, 0.9, 0.95, 0.999, 1.0,
                     std::uniform_real_distribution<double>(0, 1)(rng)}) {
      const double rank = p * (sorted.size() - 1);
      const size_t lo = static_cast<size_t>(std::floor(rank)),
                   hi = static_cast<size_t>(std::ceil(rank));
      const double want = sorted[lo] + (rank - lo) * (sorted[hi] - sorted[lo]);
      EXPECT_NEAR(Percentile(v, p), want, 1e-12) << "n " << v.size() << " p " << p;
      EXPECT_GE(Percentile(v, p), sorted.front());
      EXPECT_LE(Percentile(v, p), sorted.back());
    }
  }
}

TEST(Scoring, AnErrorOfAWholeTurnIsNoError) {
  const RobotModel robot = LoadRobotWithTool(BundledRobotPath(), "", false);
  std::vector<FrameRecord> r = {Record(0, 0, 0), Record(1, 0, 0), Record(2, 0, 0)};
  // Joint 6 (the IRB 120's turns +-400 deg): 359 deg estimated for 1 deg true is 2 deg off; 361
  // for 1 is 0; -179 for 179 is 2 deg (the shorter way round).
  const double est[3] = {359, 361, -179}, truth[3] = {1, 1, 179};
  for (int k = 0; k < 3; ++k) {
    r[k].q_est[5] = est[k] * kRad;
    (*r[k].q_true)[5] = truth[k] * kRad;
  }
  const RunSummary s = ScoreRecords(r, robot, {5});
  EXPECT_NEAR(s.joint_max_deg[5], 2.0, 1e-9);
  EXPECT_NEAR(s.joint_rms_deg[5], std::sqrt((4.0 + 0.0 + 4.0) / 3), 1e-9);
  // The TCP error agrees: a whole turn of joint 6 leaves the flange where it was.
  EXPECT_NEAR(s.tcp_err_mm[1], 0.0, 1e-9);
  // The per-frame signed errors (frames.csv's err_*, the error plot) too: -2, 0, +2 deg.
  ASSERT_EQ(s.joint_err.size(), 3u);
  EXPECT_NEAR(s.joint_err[0][5] / kRad, -2.0, 1e-9);
  EXPECT_NEAR(s.joint_err[1][5] / kRad, 0.0, 1e-9);
  EXPECT_NEAR(s.joint_err[2][5] / kRad, 2.0, 1e-9);
  // Signed, per joint: 359 for 1 is -2 deg; 1 for 359 is +2; a half turn stays a half turn.
  EXPECT_NEAR(JointError(robot, 5, 359 * kRad, 1 * kRad) / kRad, -2.0, 1e-9);
  EXPECT_NEAR(JointError(robot, 0, 1 * kRad, 359 * kRad) / kRad, 2.0, 1e-9);
  EXPECT_NEAR(std::abs(JointError(robot, 0, 180 * kRad, 0)) / kRad, 180.0, 1e-9);
  EXPECT_NEAR(JointError(robot, 0, 0.3, 0.1), 0.2, 1e-15);
}

TEST(Scoring, TcpErrorIsTheChordOfARotationAboutTheBaseAxis) {
  // Joint 1 turns the TCP about the base's z axis at radius r: the error of an angle a is the
  // chord 2 r sin(a / 2), for small and large a (the radius from FK at home).
  const RobotModel robot = LoadRobotWithTool(BundledRobotPath(), "", false);
  const Eigen::Vector3d tcp_home =
      ForwardKinematics(robot, Eigen::VectorXd::Zero(6))[TcpLink(robot)].translation();
  const double radius_mm = tcp_home.head(2).norm() * 1e3;
  ASSERT_NEAR(radius_mm, 374.0, 1.0);
  std::vector<FrameRecord> r;
  const double angles_deg[] = {0.01, 1, 30, 90, 179, -120};
  for (double a : angles_deg) r.push_back(Record(0, a, 0));
  const RunSummary s = ScoreRecords(r, robot, {0});
  double max_mm = 0;
  for (size_t k = 0; k < r.size(); ++k) {
    const double chord = 2 * radius_mm * std::sin(std::abs(angles_deg[k]) * kRad / 2);
    EXPECT_NEAR(s.tcp_err_mm[k], chord, 1e-9 * radius_mm) << angles_deg[k] << " deg";
    max_mm = std::max(max_mm, chord);
  }
  EXPECT_NEAR(s.tcp_max_mm, max_mm, 1e-9 * radius_mm);
}

TEST(Scoring, LostAndDroppedFramesAreScoredWithTheEstimateInForce) {
  // Documented in scoring.hpp: every frame with truth is scored, lost or dropped included.
  const RobotModel robot = LoadRobotWithTool(BundledRobotPath(), "", false);
  std::vector<FrameRecord> r = {Record(0, 1, 0), Record(1, 3, 0), Record(2, 5, 0)};
  r[1].lost = r[1].update_lost = true;
  r[2].dropped = true;
  r[2].tracker_ms.reset();
  const RunSummary s = ScoreRecords(r, robot, {0});
  EXPECT_EQ(s.frames_scored, 3);
  EXPECT_NEAR(s.joint_max_deg[0], 5.0, 1e-12);
  EXPECT_NEAR(s.joint_rms_deg[0], std::sqrt((1.0 + 9.0 + 25.0) / 3), 1e-12);
  EXPECT_NEAR(s.tracker_ms_median, 15, 1e-12);  // 10, 20: the dropped frame has no time
}

TEST(Scoring, ConfidentlyWrongAndTheStdCalibration) {
  // Joint 1 off by 6, 6, 6, 1 deg with std 1, 4, 1, 0.5 deg; the third frame is unconfirmed.
  // Confidently wrong: only the first (6 deg > 5 with 2 std = 2 deg < 5; the second's std
  // admits it, the third is flagged, the fourth is within 5 deg).
  const RobotModel robot = LoadRobotWithTool(BundledRobotPath(), "", false);
  std::vector<FrameRecord> r = {Record(0, 6, 0), Record(1, 6, 0), Record(2, 6, 0), Record(3, 1, 0)};
  const double std_deg[] = {1, 4, 1, 0.5};
  for (int k = 0; k < 4; ++k) r[k].q_std[0] = std_deg[k] * kRad;
  r[2].unconfirmed = true;
  r[3].q_est[0] = (1 + 360) * kRad;  // a whole turn more: still 1 deg off
  const RunSummary s = ScoreRecords(r, robot, {0, 1});
  EXPECT_EQ(s.frames_wrong_unflagged, 1);
  // error / std over the unflagged frames (the third is left out): 6, 1.5, 2.
  EXPECT_NEAR(s.joint_std_z_rms[0], std::sqrt((36 + 2.25 + 4) / 3), 1e-9);
  EXPECT_NEAR(s.joint_std_z_rms[1], 0.0, 1e-12);  // no error
  // No std (a tracker that gives none): not judged.
  for (auto& f : r)
    f.q_std = Eigen::VectorXd::Constant(6, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(ScoreRecords(r, robot, {0, 1}).joint_std_z_rms[0]));
}

TEST(Scoring, NoRecordsGiveZeroCountsAndNaNTimes) {
  const RobotModel robot = LoadRobotWithTool(BundledRobotPath(), "", false);
  const RunSummary s = ScoreRecords({}, robot, {0, 1, 2});
  EXPECT_EQ(s.frames, 0);
  EXPECT_EQ(s.frames_tracked, 0);
  EXPECT_EQ(s.frames_scored, 0);
  EXPECT_EQ(s.lost_events, 0);
  ASSERT_EQ(s.joint_rms_deg.size(), 6u);
  EXPECT_EQ(s.joint_rms_deg_mean, 0.0);
  EXPECT_EQ(s.tcp_rms_mm, 0.0);
  EXPECT_TRUE(s.tcp_err_mm.empty());
  EXPECT_TRUE(std::isnan(s.tracker_ms_median));
  EXPECT_TRUE(std::isnan(s.tracker_ms_p95));
}

TEST(Scoring, TheBoundsMedianAndRmsOverTheRunAndTheirRatios) {
  // Three sampled frame sets: joint 1's bound 1, 2, 2 deg; joint 2 seen in two of them (1 deg)
  // and unobservable in the third. RMS errors 4 and 3 deg.
  RunSummary sum;
  sum.joint_rms_deg = {4.0, 3.0};
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<BoundSample> bounds = {{0, 100, Eigen::Vector2d(1 * kRad, 1 * kRad), {}, 0},
                                           {1, 100, Eigen::Vector2d(2 * kRad, 1 * kRad), {}, 0},
                                           {2, 100, Eigen::Vector2d(2 * kRad, inf), {}, 0}};
  const nlohmann::ordered_json b = BoundSummary(bounds, sum, {0, 1});
  EXPECT_EQ(b["frame_sets_sampled"], 3);
  EXPECT_NEAR(b["per_frame_set_deg"][0].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(b["rms_deg"][0].get<double>(), 1.732051, 1e-9);  // sqrt((1 + 4 + 4) / 3)
  EXPECT_NEAR(b["rms_over_bound"][0].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(b["rms_over_rms_bound"][0].get<double>(), 2.309, 1e-9);  // 4 / sqrt(3), to 3 places
  // Joint 2: the median is finite (unobservable in one of three), the RMS is not.
  EXPECT_NEAR(b["per_frame_set_deg"][1].get<double>(), 1.0, 1e-9);
  EXPECT_TRUE(b["rms_deg"][1].is_null());
  EXPECT_TRUE(b["rms_over_rms_bound"][1].is_null());
  // Not scored: no ratios.
  const nlohmann::ordered_json unscored = BoundSummary(bounds, sum, {1});
  EXPECT_TRUE(unscored["rms_over_bound"][0].is_null());
  EXPECT_TRUE(unscored["rms_over_rms_bound"][0].is_null());
  EXPECT_NEAR(unscored["rms_deg"][0].get<double>(), 1.732051, 1e-9);
  // The bound over the returned pixels: null unless every sampled set has it; its RMS when they do.
  EXPECT_TRUE(b["returned_rms_deg"][0].is_null());
  std::vector<BoundSample> returned = bounds;
  for (size_t i = 0; i < returned.size(); ++i)
    returned[i].sigma_returned = Eigen::Vector2d((i + 1) * kRad, inf);
  const nlohmann::ordered_json r = BoundSummary(returned, sum, {0, 1});
  EXPECT_NEAR(r["returned_rms_deg"][0].get<double>(), 2.160247, 1e-6);  // sqrt((1 + 4 + 9) / 3)
  EXPECT_TRUE(r["returned_rms_deg"][1].is_null());
  returned.back().sigma_returned.resize(0);
  EXPECT_TRUE(BoundSummary(returned, sum, {0, 1})["returned_rms_deg"][0].is_null());
}

TEST(Scoring, TheBoundCsvHasOneRowPerSampledFrameSetWithTheErrorThere) {
  const RobotModel robot = LoadRobotWithTool(BundledRobotPath(), "", false);
  std::vector<FrameRecord> records = {Record(0, 1, 0), Record(1, -1, 2), Record(2, 1, 0),
                                      Record(3, -1, 0)};
  for (size_t i = 0; i < records.size(); ++i) records[i].index = static_cast<long>(i);
  const RunSummary s = ScoreRecords(records, robot, {0, 1});
  Eigen::VectorXd b = Eigen::VectorXd::Constant(6, 0.5 * kRad);
  b[5] = std::numeric_limits<double>::infinity();
  const std::string path = ::testing::TempDir() + "/armsight_bound.csv";
  // Frame set 1 also has the bound over the pixels that returned a depth (fewer: larger); 3 not.
  Eigen::VectorXd returned = 2 * b;
  returned[4] = std::numeric_limits<double>::infinity();
  WriteBoundCsv(path, {{1, 5000, b, returned, 4000}, {3, 6000, b, {}, 0}}, records, s);
  std::ifstream f(path);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "t,frame,pixels,bound_1,bound_2,bound_3,bound_4,bound_5,bound_6,err_1,err_2,err_3,err_"
            "4,err_5,err_6,"
            "returned_pixels,returned_bound_1,returned_bound_2,returned_bound_3,returned_bound_4,"
            "returned_bound_5,returned_bound_6\n"
            "1.000000,1,5000,0.500000,0.500000,0.500000,0.500000,0.500000,inf,-1.000000,2.000000,0."
            "000000,0.000000,0.000000,0.000000,"
            "4000,1.000000,1.000000,1.000000,1.000000,inf,inf\n"
            "3.000000,3,6000,0.500000,0.500000,0.500000,0.500000,0.500000,inf,-1.000000,0.000000,0."
            "000000,0.000000,0.000000,0.000000,"
            ",,,,,,\n");
  std::remove(path.c_str());
  EXPECT_THROW(WriteBoundCsv("/nonexistent-dir/x.csv", {{1, 1, b, {}, 0}}, records, s),
               std::runtime_error);
}

}  // namespace
}  // namespace armsight::harness
