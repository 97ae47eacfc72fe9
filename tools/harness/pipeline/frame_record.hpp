#pragma once
/// @file One record per frame of a tracking run (`armsight run` and `armsight track`): what the
/// source delivered, what the tracker made of it, and the ground truth when the source has one.

#include <Eigen/Core>

#include <limits>
#include <optional>

namespace armsight::harness {

struct FrameRecord {
  long index = -1;                        ///< the source's frame set index
  double t = 0;                           ///< s, the set's time stamp
  std::optional<Eigen::VectorXd> q_true;  ///< rad, when the source carries ground truth
  /// rad: the estimate in force at t (in realtime mode the last update finished by then).
  Eigen::VectorXd q_est;
  Eigen::VectorXd q_std;  ///< rad, its per-joint std (the tracker's own)
  /// rad: the estimate in force as its update finished, not predicted (equal to q_est unless
  /// LoopOptions::predict carried it forward); `age_s`: how long after its frame set's time it
  /// is used (realtime: the tracker's time, the latency and frames passed over).
  Eigen::VectorXd q_stale;
  Eigen::VectorXd q_std_stale;  ///< rad, its std as the update finished (q_std grows with the age)
  double age_s = 0;
  /// s: the time stamp of the frame set the estimate in force was made from; NaN before the
  /// first update finished (the estimate is then the start pose).
  double estimate_time = std::numeric_limits<double>::quiet_NaN();
  bool lost = false;         ///< the estimate in force is flagged lost
  bool unconfirmed = false;  ///< the estimate in force has a joint the data did not confirm
  bool dropped = false;      ///< the tracker was busy: this frame was not tracked
  // Of the update run on this frame (when not dropped):
  std::optional<double> tracker_ms;
  int iterations = 0;
  double residual_m = 0;
  int inliers = 0, points = 0;
  bool converged = false;
  bool no_observation = false;
  bool update_lost = false;  ///< this update flagged the track lost
};

}  // namespace armsight::harness
