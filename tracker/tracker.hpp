#pragma once
/// @file The tracker interface: frames in, joint angles out. Non-convergence and a lost track
/// are data in the result, never exceptions or prints.

#include "tracker/depth_frame.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>

namespace armsight::tracker {

/// Joint angles from another source (encoders, the commanded trajectory) with their own noise.
struct Prior {
  Eigen::VectorXd q;    ///< rad
  Eigen::VectorXd std;  ///< rad, per joint; the prior's weight is 1/std^2
};

struct TrackResult {
  Eigen::VectorXd q;  ///< rad, the estimate (held at the last good one when lost)
  /// rad, per joint, from the Gauss-Newton information matrix; a joint the data cannot fix
  /// (unobservable, occluded) reports a large value (or +inf) instead of noise as a value.
  Eigen::VectorXd q_std;
  int iterations = 0;
  double residual_m = 0;  ///< RMS of the inlier residuals, m
  int inliers = 0;        ///< correspondences used
  int points = 0;         ///< observed points after preprocessing
  bool converged = false;
  bool lost = false;            ///< residual/inlier checks failed: q is not to be trusted
  bool no_observation = false;  ///< nothing usable in the frames (empty, all NaN, only table)
  /// Some joint's estimate is not confirmed by the data (a neighbouring value fits it as well or
  /// better); its q_std is at least the tracker's probe step. Not lost, but not to be trusted
  /// to better than that std.
  bool unconfirmed = false;
  double time_ms = 0;  ///< compute time of this update (wall clock, this thread)
  /// rad/s per joint: the estimate's velocity by the tracker's motion model, and its std; empty
  /// when it has none (the paper tracker; a lost or unseen estimate). PredictEstimate
  /// (estimate_prediction.hpp) carries q to the time it is used.
  Eigen::VectorXd q_velocity, q_velocity_std;
  double acceleration_std = 0;  ///< rad/s², the motion model's white-noise acceleration
};

class Tracker {
 public:
  virtual ~Tracker() = default;
  /// Starts (or restarts) from a known configuration.
  virtual void Reset(const Eigen::VectorXd& q0) = 0;
  /// Estimates the joint angles for one frame set. Never throws for bad frames (empty, NaN,
  /// a camera with zero valid pixels): such frames give `no_observation`.
  virtual TrackResult Update(const FrameSet& frames, const Prior* prior = nullptr) = 0;
  virtual std::string name() const = 0;
  /// The threads one Update uses (the articulated tracker's `threads` setting, capped).
  virtual int threads() const { return 1; }
};

}  // namespace armsight::tracker
