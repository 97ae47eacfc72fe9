// Never confidently wrong (tracker/articulated_tracker.hpp): on a fast wrist and on a wrist
// hidden behind the robot's body, rendered on the paper's rig with its R200 noise, the default
// tracker's estimates more than 5 deg off always carry a flag or a std that admits them; with
// the confirmation probes, the profile std and the manoeuvre gate off they do not.
// And a wrist the data lost (turned out of every correspondence) is found again by the scan.
#include "tracker/articulated_tracker.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

namespace armsight::tracker {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::VectorXd PaperPose() {
  return (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
}

/// Frames of a sequence where some joint 1-5 is more than 5 deg off while the result carries no
/// flag (lost, unconfirmed, no observation) and that joint's std is below 2.5 deg: confidently
/// wrong (the definition of harness::ScoreRecords' frames_wrong_unflagged).
struct Honesty {
  int wrong = 0;      ///< frames with a joint 1-5 more than 5 deg off
  int unflagged = 0;  ///< of them confidently wrong
  double worst_deg = 0;
};
template <typename QofT>
Honesty CountConfidentlyWrong(test::RenderedWorld& world, ArticulatedTracker& tracker, QofT q_of_t,
                              int frames, double fps, std::uint64_t seed) {
  tracker.Reset(q_of_t(0.0));
  Honesty h;
  for (int k = 0; k < frames; ++k) {
    const double t = k / fps;
    const TrackResult r = tracker.Update(world.RenderMoving(q_of_t, t, seed));
    const Eigen::VectorXd e = (r.q - q_of_t(t)).cwiseAbs() / kDeg;
    const bool flagged = r.lost || r.unconfirmed || r.no_observation;
    bool wrong = false, confident = false;
    for (int j = 0; j < 5; ++j) {
      if (!(e[j] > 5)) continue;
      wrong = true;
      confident = confident || r.q_std[j] / kDeg < 2.5;
    }
    h.wrong += wrong;
    h.unflagged += wrong && confident && !flagged;
    h.worst_deg = std::max(h.worst_deg, e.head(5).maxCoeff());
  }
  return h;
}

TEST(ArticulatedTracker, NeverConfidentlyWrongOnAFastWristOrAHiddenOne) {
  // Two inputs where a tracker goes wrong, each tracked with the default tracker and with its
  // honesty measures off (no confirmation probes and no profile std, no manoeuvre gate): the
  // default is never confidently wrong. The fast wrist is also tracked with the filter's motion
  // model as it was before session 32 (one constant-velocity model, 3 rad/s²), with and without
  // the measures: that filter lags the wrist, and only the measures keep its lag honest; the
  // default filter (agile moving model plus a still one) does not lag that far. (Before the
  // residuals' lever arms were taken at noise-free points, the tracker without the measures was
  // also confidently wrong on the hidden wrist.)
  test::RenderedWorld world("paper_2xr200.yaml", "");
  const auto models = std::make_shared<const LinkModels>(world.robot(), ArticulatedConfig{});
  ArticulatedConfig off;
  off.confirm_step_rad = 0;
  off.manoeuvre_gate_sigma = 1e6;
  ArticulatedConfig lagging;  // the old filter
  lagging.process_acceleration_std = 3.0;
  lagging.still_acceleration_std = 0;
  ArticulatedConfig lagging_off = off;
  lagging_off.process_acceleration_std = lagging.process_acceleration_std;
  lagging_off.still_acceleration_std = 0;
  // The sequence tracked by a tracker with `on` and by one with `measures_off`.
  auto OnAndOff = [&](const char* what, const ArticulatedConfig& on,
                      const ArticulatedConfig& measures_off, auto q_of_t, int frames,
                      std::uint64_t seed) {
    ArticulatedTracker honest(world.robot(), models, on),
        plain(world.robot(), models, measures_off);
    const Honesty a = CountConfidentlyWrong(world, honest, q_of_t, frames, 60.0, seed);
    const Honesty b = CountConfidentlyWrong(world, plain, q_of_t, frames, 60.0, seed);
    std::printf(
        "%s, %d frames: measures on %d wrong, %d confidently (worst %.1f deg); measures off %d "
        "wrong, %d confidently (worst %.1f deg)\n",
        what, frames, a.wrong, a.unflagged, a.worst_deg, b.wrong, b.unflagged, b.worst_deg);
    return std::pair<Honesty, Honesty>(a, b);
  };
  {
    // fast_motion-like: the wrist swinging at up to 250 deg/s (joint 4) and 300 deg/s (joint 5),
    // joints 1-3 at up to 60 deg/s, 60 Hz, 0.6 s.
    const Eigen::VectorXd q0 = PaperPose();
    const Eigen::VectorXd amp = (Eigen::VectorXd(6) << 10, 10, 10, 40, 45, 0).finished() * kDeg;
    const Eigen::VectorXd peak = (Eigen::VectorXd(6) << 60, 60, 60, 250, 300, 0).finished() * kDeg;
    auto q_of_t = [&](double t) -> Eigen::VectorXd {
      Eigen::VectorXd q = q0;
      for (int j = 0; j < 5; ++j) q[j] += amp[j] * std::sin(peak[j] / amp[j] * t);
      return q;
    };
    const auto [a, b] =
        OnAndOff("fast wrist, default filter", ArticulatedConfig{}, off, q_of_t, 36, 700);
    // Measured: the default 0 of 36 frames more than 5 deg off (worst 2.8 deg); without the
    // measures also 0 (worst 2.9 deg).
    EXPECT_EQ(a.unflagged, 0);
    EXPECT_LE(a.wrong, 2);
    EXPECT_EQ(b.unflagged, 0);
    const auto [c, d] =
        OnAndOff("fast wrist, the old filter", lagging, lagging_off, q_of_t, 36, 700);
    // Measured with that filter (as before session 32): 1 of 36 frames more than 5 deg off (5.2
    // deg, flagged); without the probes and the gate 18 (worst 12.5 deg), all but one of them
    // carrying a large std (the filter's lag behind the fit is part of the reported std).
    EXPECT_EQ(c.unflagged, 0);
    EXPECT_LE(c.wrong, 2);
    EXPECT_GE(d.wrong, 10);
  }
  {
    // occlusion_tcp_negative_y-like: the TCP behind the robot (joint 1 at -120 deg), where the
    // paper's cameras see the wrist only past the robot's own body; the wrist moving slowly.
    const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << -120, 40, 20, 0, 40, 0).finished() * kDeg;
    auto q_of_t = [&](double t) -> Eigen::VectorXd {
      Eigen::VectorXd q = q0;
      q[3] += 20 * kDeg * std::sin(2.5 * t);
      q[4] += 20 * kDeg * std::sin(2.5 * t);
      return q;
    };
    const auto [a, b] = OnAndOff("hidden wrist", ArticulatedConfig{}, off, q_of_t, 60, 800);
    // Measured: the default 1 frame of 60 more than 5 deg off (5.5 deg), flagged; without the
    // measures 1, confidently (5.1 deg with a std below 2.5 deg).
    EXPECT_EQ(a.unflagged, 0);
    EXPECT_LE(a.wrong, 2);
  }
}

TEST(ArticulatedTracker, FindsAgainAWristThatTurnedOutOfReach) {
  // Joint 5 well seen for a few frames, then 60 deg further between two frames (as after a
  // spell behind its own round housing): the flange is 7 cm from where the model has it, beyond
  // every correspondence. With the fit's own reach cut down to 0.2 deg a frame (one iteration,
  // a small trust region, no confirmation probes) the fit alone stays far off; the scan over
  // joint 5's range (config search_*, 10 deg steps) lands within half a step of the truth
  // within two scans (a scan every search_every frames). The two runs differ only in the scan.
  // The crippled fit cannot settle after the scan, so a later scan may move it again (measured:
  // 10 deg off at the end); the default fit, scan on, settles and stays within half a step.
  test::RenderedWorld world("paper_2xr200.yaml", "");
  const auto models = std::make_shared<const LinkModels>(world.robot(), ArticulatedConfig{});
  const Eigen::VectorXd q0 = PaperPose();
  Eigen::VectorXd q1 = q0;
  q1[4] += 60 * kDeg;
  enum Run { kScan, kNoScan, kDefaultFit };
  for (const Run run : {kScan, kNoScan, kDefaultFit}) {
    const bool scan = run != kNoScan;
    ArticulatedConfig c;  // the first frames start at the truth: one short step is enough there
    c.search_min_std_rad = 1.3 * kDeg;  // measured: 0.4 deg seen well, 1.36-1.55 lost, 1.27 found
    if (run != kDefaultFit) {
      c.confirm_step_rad = 0;
      c.max_iterations = c.recovery_iterations = 1;
      c.max_step_rad = 0.2 * kDeg;
    }
    if (!scan) c.search_step_rad = 0;
    ArticulatedTracker tracker(world.robot(), models, c);
    tracker.Reset(q0);
    double t = 0;
    // Seen well: within 1 deg (one frame's joint 5 error is 0.44 deg RMS at this pose, a full fit
    // from the truth).
    for (int k = 0; k < 3; ++k, t += 1 / 60.0)
      ASSERT_LT(std::abs(tracker.Update(world.Render(q0, t, 700 + k)).q[4] - q0[4]), 1.0 * kDeg);
    int found_after = -1;
    double found_error = 0, last_error = 0;
    t = 0.2;  // 60 deg in 0.2 s is within joint 5's speed limit (320 deg/s), which bounds the scan
    for (int k = 0; k < 2 * c.search_every + 2; ++k, t += 1 / 60.0) {
      const TrackResult r = tracker.Update(world.Render(q1, t, 710 + k));
      last_error = std::abs(r.q[4] - q1[4]) / kDeg;
      if (found_after < 0 && last_error < 5.5) {
        found_after = k + 1;
        found_error = last_error;
      }
    }
    std::printf("%s: joint 5 found after %d frame(s) (%.2f deg off), %.2f deg off at the end\n",
                run == kScan     ? "scan on"
                : run == kNoScan ? "scan off"
                                 : "default fit, scan on",
                found_after, found_error, last_error);
    if (run == kScan) {
      EXPECT_GE(found_after, 1);
      EXPECT_LE(found_after,
                2 * c.search_every);  // measured: 2 frames, the first scan, 1.2 deg off
    } else if (run == kNoScan) {
      EXPECT_GT(last_error, 50);
    } else {
      EXPECT_LT(last_error, 5.5);  // measured: 0.5 deg
    }
  }
}

}  // namespace
}  // namespace armsight::tracker
