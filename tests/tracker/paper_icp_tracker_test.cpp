// The paper's per-link ICP tracker (tracker/paper_icp_tracker.hpp): what it achieves on rendered
// frames of the paper's rig (two R200 at 90 deg), noise-free and with the R200 noise model.
// Figures are printed; the bounds sit about 10x above the measured errors.
#include "tracker/joint_rotation.hpp"
#include "tracker/paper_icp_tracker.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace armsight::tracker {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(PaperJointRotation, SwingTwistRecoversAKnownTwist) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    Eigen::Vector3d perp = axis.cross(Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
    const double alpha = 3.0 * u(rng);  // within (-pi, pi)
    const double beta = 2.5 * u(rng);   // swing, short of a half turn
    const Eigen::Quaterniond twist(Eigen::AngleAxisd(alpha, axis));
    const Eigen::Quaterniond swing(Eigen::AngleAxisd(beta, perp));
    // Swing after twist and before it: the same twist angle.
    EXPECT_NEAR(TwistAngle((swing * twist).toRotationMatrix(), axis), alpha, 1e-9);
    EXPECT_NEAR(TwistAngle((twist * swing).toRotationMatrix(), 3.0 * axis), alpha, 1e-9);
    const SwingTwist st = DecomposeSwingTwist(swing * twist, axis);
    EXPECT_TRUE((st.swing * st.twist).isApprox(swing * twist, 1e-12) ||
                (st.swing * st.twist).coeffs().isApprox(-(swing * twist).coeffs(), 1e-12));
    EXPECT_NEAR(st.swing.vec().dot(axis), 0.0, 1e-12);  // the swing axis is perpendicular
  }
  // A pure twist about a principal axis (the IRB 120's joints turn about x, y or z).
  EXPECT_NEAR(TwistAngle(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                         Eigen::Vector3d::UnitY()),
              0.3, 1e-12);
  EXPECT_NEAR(TwistAngle(Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                         -Eigen::Vector3d::UnitY()),
              0.3, 1e-12);
  // Half-turn swing: the twist is undefined, reported as 0.
  EXPECT_EQ(TwistAngle(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                       Eigen::Vector3d::UnitZ()),
            0.0);
}

TEST(PaperIcpConfig, DefaultsAreTableIvAndErrorsNameTheField) {
  const PaperIcpConfig c;
  EXPECT_EQ(c.max_correspondence_distance_m, 0.003);
  EXPECT_EQ(c.max_iterations, 100);
  EXPECT_EQ(c.transformation_epsilon, 1e-8);
  EXPECT_EQ(c.euclidean_fitness_epsilon, 5e-4);
  EXPECT_NO_THROW(c.ValidateOrThrow());
  PaperIcpConfig bad;
  bad.max_correspondence_distance_m = 0;
  try {
    bad.ValidateOrThrow();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "paper.max_correspondence_distance_m: expected > 0, got 0");
  }
  bad = PaperIcpConfig{};
  bad.links = {"base_link"};
  const RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  EXPECT_THROW(PaperIcpTracker(robot, bad), std::invalid_argument);  // no parent joint
}

// Shared renders (rendering dominates otherwise).
struct Scenes {
  test::RenderedWorld ideal{"paper_2xr200.yaml", "ideal"};
  test::RenderedWorld r200{"paper_2xr200.yaml", ""};
  static Scenes& Get() {
    static Scenes s;
    return s;
  }
};

const Eigen::VectorXd& Pose() {
  static const Eigen::VectorXd q =
      (Eigen::VectorXd(6) << 0.3, 0.25, -0.2, 0.4, 0.5, 0.3).finished();
  return q;
}

// |error| per joint in degrees after tracking a static noise-free scene from seeded
// perturbations; rows = magnitudes.
struct Recovery {
  Eigen::MatrixXd one_joint_deg;   // 3 x 6: error of the perturbed joint
  Eigen::MatrixXd all_joints_deg;  // 3 x 6: every joint perturbed at once
};

const double kMagnitudesDeg[3] = {0.5, 2.0, 5.0};

TEST(PaperIcpTracker, NoiseFreeRecoveryFromPerturbations) {
  test::RenderedWorld& world = Scenes::Get().ideal;
  const FrameSet frames = world.Render(Pose(), 0, 1);
  PaperIcpTracker tracker(world.robot());
  std::mt19937 rng(42);
  Recovery rec{Eigen::MatrixXd::Zero(3, 6), Eigen::MatrixXd::Zero(3, 6)};
  double ms = 0;
  int updates = 0;
  const auto track = [&](const Eigen::VectorXd& q0, int frames_n) {
    tracker.Reset(q0);
    TrackResult r;
    for (int k = 0; k < frames_n; ++k) {  // a static scene: the same frame set, one sweep each
      r = tracker.Update(frames);
      EXPECT_FALSE(r.no_observation);
      EXPECT_FALSE(r.lost);
      EXPECT_TRUE(r.q.allFinite());
      ms += r.time_ms;
      ++updates;
    }
    return r;
  };
  for (int m = 0; m < 3; ++m) {
    const double step = kMagnitudesDeg[m] * kDeg;
    for (int j = 0; j < 6; ++j) {
      Eigen::VectorXd q0 = Pose();
      q0[j] += (rng() % 2 ? 1 : -1) * step;
      rec.one_joint_deg(m, j) = std::abs(track(q0, 3).q[j] - Pose()[j]) / kDeg;
    }
    Eigen::VectorXd q0 = Pose();
    for (int j = 0; j < 6; ++j) q0[j] += (rng() % 2 ? 1 : -1) * step;
    rec.all_joints_deg.row(m) = ((track(q0, 5).q - Pose()).cwiseAbs() / kDeg).transpose();
  }
  for (int m = 0; m < 3; ++m) {
    std::printf("noise-free %.1f deg, one joint at a time, |error| (deg):", kMagnitudesDeg[m]);
    for (int j = 0; j < 6; ++j) std::printf(" %.3f", rec.one_joint_deg(m, j));
    std::printf("\nnoise-free %.1f deg, all joints at once,  |error| (deg):", kMagnitudesDeg[m]);
    for (int j = 0; j < 6; ++j) std::printf(" %.3f", rec.all_joints_deg(m, j));
    std::printf("\n");
  }
  std::printf("noise-free: %.0f ms per update\n", ms / updates);
  // Measured (one joint at a time, joints 1-6, deg):
  //   0.5: 0.033 0.017 0.017 0.129 0.167 0.348
  //   2.0: 0.033 2.026 0.005 0.122 0.176 0.348
  //   5.0: 0.049 4.929 0.010 0.133 0.202 5.594
  // Bounds: 10x these (at least 0.1 deg), capped at 1.5x the perturbation where that is
  // smaller; joint 2 does not recover from 2 deg and more (link 2's ICP hardly turns it, and
  // joint 3, matched next, absorbs the error). Joint 6 turns a rotationally symmetric flange:
  // not observable, reported only.
  const double one_bound[3][5] = {
      {0.33, 0.17, 0.17, 0.75, 0.75}, {0.33, 3.0, 0.1, 1.2, 1.8}, {0.5, 7.5, 0.1, 1.3, 2.0}};
  for (int m = 0; m < 3; ++m) {
    for (int j = 0; j < 5; ++j)
      EXPECT_LE(rec.one_joint_deg(m, j), one_bound[m][j])
          << kMagnitudesDeg[m] << " deg, joint " << j + 1;
    // All joints at once: joint 1 is recovered (0.033 deg measured); the rest no worse than 2x
    // the start (joints 2 and 3 keep their error beyond 0.5 deg, joint 5 grows to 6.4 at 5 deg).
    EXPECT_LE(rec.all_joints_deg(m, 0), 0.33);
    for (int j = 1; j < 5; ++j)
      EXPECT_LE(rec.all_joints_deg(m, j), 2.0 * kMagnitudesDeg[m] + 0.5)
          << kMagnitudesDeg[m] << " deg, joint " << j + 1;
  }
}

TEST(PaperIcpTracker, R200StaticStartPose) {
  // The paper's figure: +-0.5 deg at the start pose (home, q = 0), structured-light noise;
  // tracked from a start 1-2 deg off in every joint (seeded). From 3-8 deg off the 3 mm gate
  // holds it: joints 1-3 keep 2-3 deg, and the wrist drifts away (joint 4 at 43 deg after 20
  // frames), never flagged lost.
  test::RenderedWorld& world = Scenes::Get().r200;
  PaperIcpTracker tracker(world.robot());
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> size(1.0, 2.0);
  Eigen::VectorXd offset(6);
  for (int j = 0; j < 6; ++j) offset[j] = (rng() % 2 ? 1 : -1) * size(rng) * kDeg;
  tracker.Reset(q + offset);
  Eigen::VectorXd err;
  constexpr int kFrames = 10;
  double ms = 0;
  for (int k = 0; k < kFrames; ++k) {
    const TrackResult r = tracker.Update(world.Render(q, k / 30.0, 500 + k));
    ASSERT_FALSE(r.no_observation);
    EXPECT_FALSE(r.lost);
    EXPECT_GT(r.iterations, 0);
    EXPECT_GT(r.inliers, 1000);
    EXPECT_LE(r.residual_m, tracker.config().max_correspondence_distance_m);
    EXPECT_TRUE(r.q_std.hasNaN());  // no covariance: not estimated
    err = (r.q - q).cwiseAbs() / kDeg;
    ms += r.time_ms;
  }
  std::printf("R200 static, start pose, from");
  for (int j = 0; j < 6; ++j) std::printf(" %.2f", offset[j] / kDeg);
  std::printf(" deg off: |error| after %d frames (deg):", kFrames);
  for (int j = 0; j < 6; ++j) std::printf(" %.2f", err[j]);
  std::printf("  (%.0f ms per update)\n", ms / kFrames);
  // Measured after 10 frames (joints 1-3): 0.19 0.22 0.37 deg, from 1.50 1.01 1.14: the
  // paper's 0.5 deg, and at most 0.6x the start (a tracker that kept its start fails both).
  // The wrist is reported only: joint 5 passes through 9 deg on the way (frames 2-4) and
  // joint 6 turns a symmetric flange.
  for (int j = 0; j < 3; ++j) {
    EXPECT_LE(err[j], 0.5) << "joint " << j + 1;
    EXPECT_LE(err[j], 0.6 * std::abs(offset[j]) / kDeg) << "joint " << j + 1;
    ASSERT_GT(std::abs(offset[j]) / kDeg, 0.5 / 0.6) << "the start must fail the bounds";
  }
}

// A depth image of the plane z = 0 (the table) as camera `c` sees it; 0 where it does not.
DepthFrame TableOnly(const sim::CameraConfig& c) {
  DepthFrame f;
  f.camera = c.name;
  f.intrinsics = c.intrinsics;
  f.T_world_camera = c.T_world_camera;
  f.depth.assign(static_cast<size_t>(c.intrinsics.width) * c.intrinsics.height, 0.0f);
  for (int v = 0; v < c.intrinsics.height; ++v) {
    for (int u = 0; u < c.intrinsics.width; ++u) {
      const Eigen::Vector3d ray =
          c.T_world_camera.linear() * Unproject(c.intrinsics, u, v, 1.0);  // z_camera = 1
      const double t = -c.T_world_camera.translation().z() / ray.z();
      if (t > 0) f.depth[static_cast<size_t>(v) * c.intrinsics.width + u] = static_cast<float>(t);
    }
  }
  return f;
}

TEST(PaperIcpTracker, BadFramesGiveNoObservationAndHoldTheEstimate) {
  test::RenderedWorld& world = Scenes::Get().ideal;
  PaperIcpTracker tracker(world.robot());
  tracker.Reset(Pose());
  const FrameSet good = world.Render(Pose(), 0, 3);
  std::vector<FrameSet> bad(4);  // empty; all NaN; only the table; cameras with no valid pixel
  bad[1] = good;
  for (auto& f : bad[1].frames)
    std::fill(f.depth.begin(), f.depth.end(), std::numeric_limits<float>::quiet_NaN());
  for (const auto& c : world.cameras()) bad[2].frames.push_back(TableOnly(c));
  bad[3] = good;
  for (auto& f : bad[3].frames) std::fill(f.depth.begin(), f.depth.end(), 0.0f);
  DepthFrame wrong_size = good.frames[0];
  wrong_size.depth.resize(7);
  bad[3].frames.push_back(wrong_size);
  for (size_t i = 0; i < bad.size(); ++i) {
    TrackResult r;
    ASSERT_NO_THROW(r = tracker.Update(bad[i])) << "case " << i;
    EXPECT_TRUE(r.no_observation) << "case " << i;
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(r.q.isApprox(Pose())) << "case " << i;
    EXPECT_GE(r.time_ms, 0.0);
  }
  // One blank camera of two: the other still observes the robot, and the tracker finds it
  // from 1 deg off in joints 1 and 3.
  FrameSet half = good;
  std::fill(half.frames[1].depth.begin(), half.frames[1].depth.end(), 0.0f);
  Eigen::VectorXd q0 = Pose();
  q0[0] += 1 * kDeg;
  q0[2] -= 1 * kDeg;
  tracker.Reset(q0);
  const TrackResult r = tracker.Update(half);
  EXPECT_FALSE(r.no_observation);
  EXPECT_GT(r.inliers, 0);
  // Measured after one update: 0.059 0.037 0.026 deg (joints 1-3).
  EXPECT_LT((r.q - Pose()).head(3).cwiseAbs().maxCoeff(), 0.3 * kDeg);
}

TEST(PaperIcpTracker, AFarOffStartIsLostAndHeld) {
  test::RenderedWorld& world = Scenes::Get().ideal;
  PaperIcpTracker tracker(world.robot());
  Eigen::VectorXd q0 = Pose();
  q0[0] += 90 * kDeg;  // the whole arm elsewhere, beyond the 3 mm gate of most of every link
  q0[1] += 40 * kDeg;
  q0[2] -= 40 * kDeg;
  tracker.Reset(q0);
  const TrackResult r = tracker.Update(world.Render(Pose(), 0, 4));
  std::printf("far-off start: inliers %d, lost %d\n", r.inliers, r.lost);
  EXPECT_FALSE(r.no_observation);
  EXPECT_TRUE(r.lost);
  EXPECT_TRUE(r.q.isApprox(q0));
}

}  // namespace
}  // namespace armsight::tracker
