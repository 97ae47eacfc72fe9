// The fit continued with a narrower robust loss (ArticulatedConfig::fine_loss_scale_m) on the
// Kinect v2 rig with the wrist moving: its four phase captures, mixed by the motion, move some
// of the wrist's depth by more than a centimetre, and the wide loss lets those points pull the
// fit (docs/journal/performance.md, "Session 33").
#include "tracker/articulated_tracker.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace armsight::tracker {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(FineLoss, NarrowLossScaleMustNotBeNegative) {
  ArticulatedConfig c;
  c.fine_loss_scale_m = -0.01;
  try {
    c.ValidateOrThrow();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "articulated.fine_loss_scale_m: expected >= 0, got -0.01");
  }
}

TEST(FineLoss, KinectV2MovingWristIsFitBetterWithTheNarrowLoss) {
  test::RenderedWorld world("tof_2x.yaml");
  // Joints 1-5 swinging as the speed sweep's base does (one 2 s period, 90 deg/s peak), over
  // 0.8-1.3 s: the wrist passes q5 49 -> 14 deg at 60-90 deg/s.
  const Eigen::VectorXd start = (Eigen::VectorXd(6) << 20, 25, -15, 0, 40, 0).finished() * kDeg;
  const Eigen::VectorXd amp =
      (Eigen::VectorXd(6) << 1, 1, 1, 1, 1, 0).finished() * (90.0 / M_PI) * kDeg;
  auto q_of_t = [&](double t) -> Eigen::VectorXd { return start + amp * std::sin(M_PI * t); };
  const double fps = 30, t0 = 0.8;
  const int frames = 16;
  std::vector<FrameSet> sets;
  for (int k = 0; k < frames; ++k) sets.push_back(world.RenderMoving(q_of_t, t0 + k / fps, 3));
  // The link models do not depend on the loss: built once for both trackers.
  const auto models = std::make_shared<const LinkModels>(world.robot(), ArticulatedConfig{});
  auto track = [&](double fine) {
    ArticulatedConfig c;
    c.back_projection.smooth_depth = false;
    c.fine_loss_scale_m = fine;
    ArticulatedTracker tracker(world.robot(), models, c);
    tracker.Reset(q_of_t(t0));
    Eigen::VectorXd sum2 = Eigen::VectorXd::Zero(6);
    for (int k = 0; k < frames; ++k) {
      const TrackResult r = tracker.Update(sets[static_cast<size_t>(k)]);
      EXPECT_FALSE(r.lost) << "frame " << k;
      sum2 += (r.q - q_of_t(t0 + k / fps)).cwiseAbs2();
    }
    return Eigen::VectorXd((sum2 / frames).cwiseSqrt() / kDeg);
  };
  const Eigen::VectorXd wide = track(0), fine = track(0.01);
  std::printf(
      "joint RMS deg, wide loss: %.3f %.3f %.3f %.3f %.3f | continued at 1 cm: %.3f %.3f %.3f %.3f "
      "%.3f\n",
      wide[0], wide[1], wide[2], wide[3], wide[4], fine[0], fine[1], fine[2], fine[3], fine[4]);
  // Measured: joint 5 6.40 -> 4.36 deg, joint 4 1.28 -> 0.45 deg, joints 1-3 a little better.
  EXPECT_LT(fine[4], 0.75 * wide[4]);
  EXPECT_LT(fine[3], 0.6 * wide[3]);
  for (int j = 0; j < 3; ++j) EXPECT_LT(fine[j], wide[j]) << "joint " << j + 1;
  EXPECT_LT(fine[4], 5.5);
}

}  // namespace
}  // namespace armsight::tracker
