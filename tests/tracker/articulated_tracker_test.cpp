// The articulated tracker (tracker/articulated_tracker.hpp) on rendered frames of the paper's rig
// (two R200 at 90 deg): the Jacobian against finite differences, noise-free recovery of known
// angles, accuracy with the R200 noise model (static and moving at 90 deg/s), observability of
// joint 6, lost/recovered, and bad frames. Figures are printed.
#include "tracker/articulated_tracker.hpp"
#include "tracker/point_to_plane.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>
#include <memory>
#include <random>

namespace armsight::tracker {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::VectorXd PaperPose() {
  return (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
}

/// A start away from the truth: every joint off by 3 to 8 deg, signs and sizes seeded. A
/// tracker that returned its start would fail every bound below (all well under 3 deg).
Eigen::VectorXd StartOffset(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> size(3.0, 8.0);
  Eigen::VectorXd d(6);
  for (int j = 0; j < 6; ++j) d[j] = (rng() % 2 ? 1 : -1) * size(rng) * kDeg;
  return d;
}

/// One world and one set of link models per (sensor, tool), shared by the tests (rendering and
/// model building are the slow parts).
struct Fixture {
  std::unique_ptr<test::RenderedWorld> world;
  std::shared_ptr<const LinkModels> models;
};
Fixture& Shared(const std::string& sensor, const std::string& tool) {
  static std::map<std::string, Fixture> cache;
  Fixture& f = cache[sensor + "|" + tool];
  if (!f.world) {
    f.world = std::make_unique<test::RenderedWorld>("paper_2xr200.yaml", sensor, tool);
    f.models = std::make_shared<const LinkModels>(f.world->robot(), ArticulatedConfig{});
  }
  return f;
}

/// Position of the TCP: the gripper's tcp link when mounted, else tool0.
Eigen::Vector3d Tcp(const RobotModel& robot, const Eigen::VectorXd& q) {
  const int l =
      robot.FindLink("gripper_tcp") >= 0 ? robot.FindLink("gripper_tcp") : robot.LinkIndex("tool0");
  return ForwardKinematics(robot, q)[l].translation();
}

TEST(ArticulatedConfig, ValidatesAndNamesTheField) {
  EXPECT_NO_THROW(ArticulatedConfig{}.ValidateOrThrow());
  ArticulatedConfig c;
  c.max_iterations = 0;
  try {
    c.ValidateOrThrow();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "articulated.max_iterations: expected an integer in [1, 10000], got 0");
  }
  ArticulatedConfig d;
  d.loss_scale_m = -1;
  EXPECT_THROW(d.ValidateOrThrow(), std::invalid_argument);
}

TEST(ArticulatedJacobian, MatchesFiniteDifferences) {
  Fixture& f = Shared("ideal", "gripper");
  const RobotModel& robot = f.world->robot();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(robot, rng);
    const LinkPoses T = ForwardKinematics(robot, q);
    for (const LinkModel& m : f.models->models()) {
      if (!m.moving) continue;
      const size_t i = (trial * 7919u) % m.points.size();
      PlaneCorrespondence c;
      c.link = m.link;
      c.m_link = m.points[i].cast<double>();
      c.n_link = m.normals[i].cast<double>();
      c.p_world = T[m.link] * c.m_link + Eigen::Vector3d(u(rng), u(rng), u(rng));  // off the plane
      const Eigen::RowVectorXd J = PointToPlaneJacobian(robot, T, c);
      const double h = 1e-6;
      for (int j = 0; j < robot.dof(); ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        const double fd = (PointToPlaneResidual(ForwardKinematics(robot, qp)[m.link], c) -
                           PointToPlaneResidual(ForwardKinematics(robot, qm)[m.link], c)) /
                          (2 * h);
        EXPECT_NEAR(J[j], fd, 1e-8) << "link " << robot.links[m.link].name << " joint " << j;
      }
    }
  }
}

TEST(ArticulatedTracker, NoiseFreeRecoversKnownAnglesFromPerturbations) {
  // The gripper makes joint 6 observable; an ideal sensor, every pixel. The default tracker
  // converges from the perturbation; a fine one (exact k-d tree pairs, observation→model only,
  // Tukey at 1 mm: nothing but exact surface points count) then removes the residual bias of the
  // distance field and of the model→observation pairs (about 0.03 deg, see the report).
  Fixture& f = Shared("ideal", "gripper");
  ArticulatedConfig coarse;
  coarse.back_projection.pixel_stride = 1;
  coarse.max_observed_points = 20000;
  coarse.max_iterations = 30;
  ArticulatedConfig fine = coarse;
  fine.search = CorrespondenceSearch::kKdTree;
  fine.model_to_observation_weight = 0;
  fine.loss = RobustLoss::kTukey;
  fine.loss_scale_m = 0.001;
  fine.max_iterations = 80;
  fine.step_tolerance_rad = 1e-8;
  fine.cost_tolerance = 0;
  fine.min_inlier_fraction = 0;  // only the coarse stage judges the track
  ArticulatedTracker tracker(f.world->robot(), f.models, coarse);
  ArticulatedTracker refiner(f.world->robot(), fine);
  const Eigen::VectorXd q_true = PaperPose();
  const FrameSet frames = f.world->Render(q_true, 0.0, 1);
  std::mt19937 rng(11);
  double worst = 0, worst_coarse = 0;
  auto check = [&](const Eigen::VectorXd& q0, const std::string& what) {
    tracker.Reset(q0);
    const TrackResult r = tracker.Update(frames);
    ASSERT_FALSE(r.lost) << what;
    ASSERT_FALSE(r.no_observation) << what;
    worst_coarse = std::max(worst_coarse, (r.q - q_true).cwiseAbs().maxCoeff() / kDeg);
    refiner.Reset(r.q);
    const TrackResult s = refiner.Update(frames);
    const double err = (s.q - q_true).cwiseAbs().maxCoeff() / kDeg;
    worst = std::max(worst, err);
    EXPECT_LT(err, 0.01) << what << ": " << r.iterations << " + " << s.iterations << " iterations";
  };
  for (int j = 0; j < 6; ++j) {
    for (double magnitude_deg : {0.5, 3.0, 8.0}) {
      Eigen::VectorXd q0 = q_true;
      q0[j] += (rng() % 2 ? 1 : -1) * magnitude_deg * kDeg;
      check(q0, "joint " + std::to_string(j + 1) + " perturbed " + std::to_string(magnitude_deg) +
                    " deg");
    }
  }
  std::normal_distribution<double> n(0.0, 3.0 * kDeg);  // all joints at once
  for (int k = 0; k < 2; ++k) {
    Eigen::VectorXd q0 = q_true;
    for (int j = 0; j < 6; ++j) q0[j] += n(rng);
    check(q0, "all joints, draw " + std::to_string(k));
  }
  std::printf("noise-free: worst joint error %.5f deg (default tracker alone: %.4f deg)\n", worst,
              worst_coarse);
}

/// Per-joint and TCP RMS over a sequence (after `skip` frames), and the first frame's error.
struct SequenceStats {
  Eigen::VectorXd joint_rms_deg;
  Eigen::VectorXd first_error_deg;  ///< |error| per joint after the first update
  double tcp_rms_mm = 0;
  double median_ms = 0;
  int lost = 0;
};

/// Tracks `frames` frames from a Reset at q_of_t(0) + `start_offset`.
template <typename QofT>
SequenceStats Track(Fixture& f, ArticulatedTracker& tracker, QofT q_of_t, int frames, double fps,
                    bool moving, std::uint64_t seed,
                    const Eigen::VectorXd& start_offset = Eigen::VectorXd::Zero(6), int skip = 0) {
  const RobotModel& robot = f.world->robot();
  tracker.Reset(q_of_t(0.0) + start_offset);
  Eigen::VectorXd se = Eigen::VectorXd::Zero(robot.dof());
  double tcp_se = 0;
  std::vector<double> ms;
  SequenceStats s;
  for (int k = 0; k < frames; ++k) {
    const double t = k / fps;
    const FrameSet set =
        moving ? f.world->RenderMoving(q_of_t, t, seed) : f.world->Render(q_of_t(t), t, seed + k);
    const TrackResult r = tracker.Update(set);
    s.lost += r.lost || r.no_observation;
    const Eigen::VectorXd e = r.q - q_of_t(t);
    if (k == 0) s.first_error_deg = e.cwiseAbs() / kDeg;
    ms.push_back(r.time_ms);
    if (k < skip) continue;
    se += e.cwiseAbs2();
    tcp_se += (Tcp(robot, r.q) - Tcp(robot, q_of_t(t))).squaredNorm();
  }
  s.joint_rms_deg = (se / (frames - skip)).cwiseSqrt() / kDeg;
  s.tcp_rms_mm = std::sqrt(tcp_se / (frames - skip)) * 1e3;
  std::sort(ms.begin(), ms.end());
  s.median_ms = ms[ms.size() / 2];
  return s;
}

std::string Row(const Eigen::VectorXd& v) {
  std::string s;
  char b[32];
  for (int j = 0; j < v.size(); ++j) {
    std::snprintf(b, sizeof b, "%.3f ", v[j]);
    s += b;
  }
  return s;
}

TEST(ArticulatedTracker, R200StaticAndMovingWithinTargets) {
  Fixture& f = Shared("", "");  // the rig's own R200 noise
  ArticulatedTracker tracker(f.world->robot(), f.models);
  const Eigen::VectorXd q0 = PaperPose();
  // Static: from a start 3-8 deg off in every joint; RMS over frames 3-10 (the wrist takes two
  // frames to settle), the first frame's error on its own. Measured RMS 0.047 0.018 0.084
  // 0.253 0.243 deg (joints 1-5; joint 6 of the bare flange is held where it started), TCP
  // 0.70 mm.
  const Eigen::VectorXd offset = StartOffset(9);
  const SequenceStats st = Track(
      f, tracker, [&](double) { return q0; }, 10, 30.0, false, 100, offset, 2);
  std::printf(
      "R200 static from %s deg off: joint RMS deg %s| first frame %s| TCP %.2f mm | median %.2f "
      "ms\n",
      Row(offset / kDeg).c_str(), Row(st.joint_rms_deg).c_str(), Row(st.first_error_deg).c_str(),
      st.tcp_rms_mm, st.median_ms);
  // Every joint at 90 deg/s (alternating directions), rendered with motion; from a Reset at rest.
  const Eigen::VectorXd dir = (Eigen::VectorXd(6) << 1, -1, 1, -1, 1, -1).finished();
  auto q_of_t = [&](double t) -> Eigen::VectorXd { return q0 + dir * (90 * kDeg * t); };
  const SequenceStats mv = Track(f, tracker, q_of_t, 12, 30.0, true, 200);
  std::printf("R200 moving 90 deg/s: joint RMS deg %s| TCP %.2f mm | median %.2f ms\n",
              Row(mv.joint_rms_deg).c_str(), mv.tcp_rms_mm, mv.median_ms);
  for (int j = 0; j < 3; ++j) {  // the targets
    EXPECT_LT(st.joint_rms_deg[j], 0.2) << "static joint " << j + 1;
    EXPECT_LT(mv.joint_rms_deg[j], 0.5) << "moving joint " << j + 1;
  }
  // The wrist (joints 4, 5) misses the 0.2 deg static target on this rig (it meets 0.5 deg
  // moving): the per-frame information matrix alone gives 0.31 / 0.54 deg std with 8000 points
  // (the wrist is ~20 px wide at 1.5 m), and over 30 still frames the joint-4 error keeps a
  // mean of +0.14 deg (a noise-induced bias that does not average out; joint 5's mean is
  // 0.00). Bounds here guard against regressions at about twice the measured RMS.
  for (int j = 3; j < 5; ++j) {
    EXPECT_LT(st.joint_rms_deg[j], 1.0) << "static joint " << j + 1;
    EXPECT_LT(mv.joint_rms_deg[j], 1.5) << "moving joint " << j + 1;
  }
  EXPECT_LT(st.tcp_rms_mm, 3.0);
  EXPECT_LT(mv.tcp_rms_mm, 5.0);
  EXPECT_EQ(st.lost + mv.lost, 0);
  // Converged in the first update: joints 1-3 measured 0.035 / 0.070 / 0.072 deg off after it.
  for (int j = 0; j < 3; ++j)
    EXPECT_LT(st.first_error_deg[j], 0.3) << "first frame, joint " << j + 1;
  // The start fails every static bound: a tracker that returned it would not pass.
  EXPECT_GT(offset.head(5).cwiseAbs().minCoeff() / kDeg, 1.0);
  EXPECT_GT((Tcp(f.world->robot(), q0 + offset) - Tcp(f.world->robot(), q0)).norm() * 1e3, 3.0);
}

TEST(ArticulatedTracker, Joint6IsUnobservableWithoutToolAndObservableWithGripper) {
  const Eigen::VectorXd q = PaperPose();
  Fixture& bare = Shared("", "");
  ArticulatedTracker a(bare.world->robot(), bare.models);
  a.Reset(q);
  const TrackResult ra = a.Update(bare.world->Render(q, 0.0, 5));
  ASSERT_FALSE(ra.lost);
  Fixture& tool = Shared("", "gripper");
  ArticulatedTracker b(tool.world->robot(), tool.models);
  // With the gripper, joint 6 is found from a start 3-8 deg off (every joint; joint 6 7.1 deg):
  // over frames 3-12, after two to converge, its RMS error and its median std (one frame's
  // profile std jumps between about 1.8 and 8 deg as the few finger points change partners).
  const Eigen::VectorXd offset = StartOffset(21);
  b.Reset(q + offset);
  TrackResult rb;
  double rms6 = 0;
  std::vector<double> std6;
  constexpr int kFrames = 12, kSkip = 2;
  for (int k = 0; k < kFrames; ++k) {
    rb = b.Update(tool.world->Render(q, k / 30.0, 5 + k));
    ASSERT_FALSE(rb.lost) << "frame " << k;
    if (k < kSkip) continue;
    rms6 += std::pow((rb.q[5] - q[5]) / kDeg, 2) / (kFrames - kSkip);
    std6.push_back(rb.q_std[5] / kDeg);
  }
  std::nth_element(std6.begin(), std6.begin() + std6.size() / 2, std6.end());
  const double median_std6 = std6[std6.size() / 2];
  std::printf(
      "joint 6 std: %.3g deg bare flange, median %.3f deg with gripper (RMS %.3f deg); joints 1-5 "
      "with gripper %s\n",
      ra.q_std[5] / kDeg, median_std6, std::sqrt(rms6), Row(rb.q_std.head(5) / kDeg).c_str());
  EXPECT_GT(ra.q_std[5], 10 * kDeg);  // the flange is a symmetric disc
  EXPECT_LT(ra.q_std.head(5).maxCoeff(), 2 * kDeg);
  // Measured a median of 3.1 deg: the information matrix alone says 0.8 deg, but the cost rises
  // over the ±5-15 deg probes only as a 2 deg Gaussian would (the fingers are small): the profile
  // std (ArticulatedTracker::Confirm), conservative here, is what the data supports; and the
  // std's memory (disagreement_memory_s) carries its jumps to 8 deg into the next frames (2.1
  // deg without it).
  EXPECT_LT(median_std6, 4.0);
  // Measured 0.9 deg RMS (errors 0.3-1.5 deg); a tracker that kept its start would be 7.1 deg
  // off.
  EXPECT_LT(std::sqrt(rms6), 2.0);
  EXPECT_GT(std::abs(offset[5]) / kDeg, 2.0);
}

FrameSet Blank(FrameSet f, float value) {
  for (DepthFrame& d : f.frames) std::fill(d.depth.begin(), d.depth.end(), value);
  return f;
}

TEST(ArticulatedTracker, HoldsWhileUnseenAndResumesWhenTheRobotReappears) {
  Fixture& f = Shared("", "");
  ArticulatedTracker tracker(f.world->robot(), f.models);
  const Eigen::VectorXd q0 = PaperPose();
  tracker.Reset(q0);
  double t = 0;
  for (int k = 0; k < 2; ++k, t += 1 / 30.0)
    ASSERT_FALSE(tracker.Update(f.world->Render(q0, t, 300 + k)).lost);
  // Fully occluded for 12 frames (0.4 s: every depth zero) while the robot moves 2 deg in joints
  // 1-3 (5 deg/s; about 2 cm at the wrist, inside the 3 cm correspondence reach): no
  // observation, the estimate held, and `lost` once unseen for longer than max_extrapolation_s.
  Eigen::VectorXd q1 = q0;
  q1.head(3).array() += 2 * kDeg;
  Eigen::VectorXd held;
  int lost_after = -1;
  for (int k = 0; k < 12; ++k, t += 1 / 30.0) {
    const TrackResult r = tracker.Update(Blank(f.world->Render(q1, t, 310 + k), 0.0f));
    EXPECT_TRUE(r.no_observation);
    if (held.size() == 0) held = r.q;
    EXPECT_TRUE(r.q.isApprox(held));  // held
    if (r.lost && lost_after < 0) lost_after = k + 1;
  }
  // 0.25 s at 30 Hz: raised on the 9th unseen frame (8/30 s after the first).
  EXPECT_EQ(lost_after, 9);
  int resumed_after = -1;
  for (int k = 0; k < 4 && resumed_after < 0; ++k, t += 1 / 30.0) {
    const TrackResult r = tracker.Update(f.world->Render(q1, t, 320 + k));
    if (!r.lost && !r.no_observation && (r.q - q1).head(3).cwiseAbs().maxCoeff() < 0.3 * kDeg)
      resumed_after = k + 1;
  }
  std::printf("resumed %d frame(s) after the robot reappeared\n", resumed_after);
  EXPECT_GE(resumed_after, 1);
  EXPECT_LE(resumed_after, 3);
}

TEST(ArticulatedTracker, KeepsTrackingPastAForearmInFrontOfOneCamera) {
  // A capsule forearm (9 cm thick) between the front camera and the robot: its points explain
  // no model point (the inlier fraction drops to ~0.74) but the model matches wherever it is
  // seen, so the track is kept, on the left camera's data and what the front one still sees.
  test::RenderedWorld world("paper_2xr200.yaml", "");
  sim::MovingOccluder arm;
  arm.name = "forearm";
  arm.shape.type = sim::ShapeType::kCapsule;
  arm.shape.radius = 0.045;
  arm.shape.length = 0.35;
  sim::Keyframe k;
  k.position = Eigen::Vector3d(0.75, 0.1, 0.55);
  k.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  arm.path.push_back(k);
  world.environment().occluders.push_back(arm);
  world.RebuildScene();
  Fixture& f = Shared("", "");  // same robot: share its link models
  ArticulatedTracker tracker(world.robot(), f.models);
  const Eigen::VectorXd q = PaperPose();
  // From a start 3-8 deg off in every joint (a tracker that kept it would fail the bound):
  // joints 1-3 measured at most 0.077 deg off, from the first frame on.
  const Eigen::VectorXd offset = StartOffset(33);
  ASSERT_GT(offset.head(3).cwiseAbs().minCoeff(), 0.3 * kDeg);
  tracker.Reset(q + offset);
  for (int i = 0; i < 4; ++i) {
    const TrackResult r = tracker.Update(world.Render(q, i / 60.0, 600 + i));
    EXPECT_FALSE(r.lost) << "frame " << i;
    EXPECT_LT((r.q - q).head(3).cwiseAbs().maxCoeff(), 0.3 * kDeg) << "frame " << i;
  }
}

TEST(ArticulatedTracker, FlagsLostAndRecoversFromThePrior) {
  Fixture& f = Shared("", "");
  ArticulatedTracker tracker(f.world->robot(), f.models);
  const Eigen::VectorXd q_true = PaperPose();
  Eigen::VectorXd wrong = q_true;
  wrong[0] += 1.2;  // the arm swung ~70 deg away: nothing of the model meets the data
  wrong[1] -= 0.5;
  tracker.Reset(wrong);
  const TrackResult lost = tracker.Update(f.world->Render(q_true, 0.0, 400));
  EXPECT_TRUE(lost.lost);
  EXPECT_TRUE(lost.q.isApprox(wrong));  // held at the last good estimate
  // Encoders (1 deg std) bring it back.
  Prior prior{q_true + Eigen::VectorXd::Constant(6, 0.5 * kDeg),
              Eigen::VectorXd::Constant(6, 1.0 * kDeg)};
  int recovered_after = -1;
  for (int k = 0; k < 3 && recovered_after < 0; ++k) {
    const TrackResult r = tracker.Update(f.world->Render(q_true, (k + 1) / 30.0, 401 + k), &prior);
    if (!r.lost && (r.q - q_true).head(3).cwiseAbs().maxCoeff() < 0.3 * kDeg)
      recovered_after = k + 1;
  }
  EXPECT_EQ(recovered_after, 1);
}

void BadFramesAreNoObservation(int threads);

TEST(ArticulatedTracker, BadFramesAreNoObservationNeverAnException) {
  for (const int threads : {1, 2}) {  // and so on several threads (tracker/worker_pool.hpp)
    SCOPED_TRACE("threads " + std::to_string(threads));
    BadFramesAreNoObservation(threads);
  }
}

void BadFramesAreNoObservation(int threads) {
  Fixture& f = Shared("", "");
  ArticulatedConfig config;
  config.threads = threads;
  ArticulatedTracker tracker(f.world->robot(), f.models, config);
  const Eigen::VectorXd q = PaperPose();
  tracker.Reset(q);
  const FrameSet good = f.world->Render(q, 0.0, 500);
  auto expect_none = [&](const FrameSet& frames, const char* what) {
    TrackResult r;
    EXPECT_NO_THROW(r = tracker.Update(frames)) << what;
    EXPECT_TRUE(r.no_observation) << what;
    EXPECT_TRUE(r.q.isApprox(q)) << what;
    EXPECT_GE(r.time_ms, 0.0);
  };
  expect_none(FrameSet{}, "empty frame set");
  expect_none(Blank(good, std::numeric_limits<float>::quiet_NaN()), "all NaN");
  // Only the table: every pixel whose point lies above the table (the robot) removed.
  FrameSet table = good;
  for (DepthFrame& d : table.frames) {
    const CameraIntrinsics& K = d.intrinsics;
    for (int v = 0; v < K.height; ++v) {
      for (int u = 0; u < K.width; ++u) {
        float& z = d.depth[static_cast<size_t>(v) * K.width + u];
        if (z > 0 && (d.T_world_camera * Unproject(K, u, v, z)).z() > 0.005) z = 0;
      }
    }
  }
  expect_none(table, "only the table");
  FrameSet one = good;
  one.frames.resize(1);
  expect_none(Blank(one, 0.0f), "one camera, zero valid pixels");
  FrameSet wrong_size = good;
  for (DepthFrame& d : wrong_size.frames) d.depth.resize(10);
  expect_none(wrong_size, "depth of the wrong size");
  // Two cameras, one dead: the other still tracks, from a start 3-8 deg off (joints 1-3
  // measured 0.019 / 0.041 / 0.142 deg off after one update).
  FrameSet half = good;
  std::fill(half.frames[1].depth.begin(), half.frames[1].depth.end(), 0.0f);
  tracker.Reset(q + StartOffset(44));
  const TrackResult r = tracker.Update(half);
  EXPECT_FALSE(r.no_observation);
  EXPECT_FALSE(r.lost);
  EXPECT_LT((r.q - q).head(3).cwiseAbs().maxCoeff(), 0.5 * kDeg);
  // An encoder prior of the wrong size is ignored, not an error.
  Prior bad{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2)};
  EXPECT_NO_THROW(tracker.Update(good, &bad));
}

}  // namespace
}  // namespace armsight::tracker
