#pragma once
/// @file Scoring a tracking run's records against their ground truth: per-joint RMS and maximum
/// error, TCP position error, frame counts, lost events, tracker time percentiles. The same for
/// `armsight run` (the simulator's truth) and `armsight track` (a recording's truth.csv).

#include "harness/pipeline/frame_record.hpp"
#include "robots/robot_model.hpp"

#include <string>
#include <vector>

namespace armsight::harness {

struct RunSummary {
  int frames = 0;
  int frames_tracked = 0;
  int frames_dropped = 0;
  int frames_no_observation = 0;
  int frames_lost = 0;
  int frames_unconfirmed = 0;  ///< estimate in force flagged unconfirmed (TrackResult::unconfirmed)
  /// Scored frames where some scored joint is more than kWrongDeg off while the estimate carries
  /// no flag (not lost, not unconfirmed, not held for lack of observation) and that joint's own
  /// std is below kWrongDeg / 2: confidently wrong.
  int frames_wrong_unflagged = 0;
  int lost_events = 0;  ///< updates that raised `lost` after one that did not
  /// Frames with ground truth; the error figures below are over these (0: no truth, all zero),
  /// frames flagged `lost` and dropped frames (scored with the estimate in force) included.
  int frames_scored = 0;
  /// Per joint, over the scored frames; a revolute joint's error is the shorter way round
  /// (359 deg against 1 deg: 2 deg), a prismatic joint's in the same number (m x 180/pi).
  std::vector<double> joint_rms_deg, joint_max_deg;
  double joint_rms_deg_mean = 0;  ///< over the scored joints
  /// Per joint, the calibration of the tracker's own std: RMS of error / std over the scored,
  /// tracked, unflagged frames with a finite std (about 1 when the std is honest, above 1 when
  /// it is optimistic); NaN when no frame qualifies (a tracker without a std).
  std::vector<double> joint_std_z_rms;
  double tcp_rms_mm = 0, tcp_max_mm = 0;
  std::vector<double> tcp_err_mm;  ///< per record, NaN without truth
  /// Per record, each joint's signed error (JointError: the shorter way round), rad; empty
  /// without truth. frames.csv's err_* columns and the error plot.
  std::vector<Eigen::VectorXd> joint_err;
  double tracker_ms_median = 0, tracker_ms_p95 = 0;  ///< NaN when nothing was tracked
  std::string report_path;
};

/// The error beyond which an unflagged estimate counts as confidently wrong, degrees.
constexpr double kWrongDeg = 5.0;

/// Signed error of joint j (0-based), rad: a revolute joint's the shorter way round, in
/// [-pi, pi] (359 deg estimated for 1 deg true: -2 deg); a prismatic joint's as it is.
double JointError(const RobotModel& robot, int j, double q_est, double q_true);

/// `scored_joints`: 0-based joints in joint_rms_deg_mean. The TCP error is between the true
/// robot's TCP at the true q and the tracker's model's (`believed`) at the estimate: where the
/// tool is and where the tracker says it is (the same model for both, without belief.robot).
RunSummary ScoreRecords(const std::vector<FrameRecord>& records, const RobotModel& truth,
                        const RobotModel& believed, const std::vector<int>& scored_joints);
inline RunSummary ScoreRecords(const std::vector<FrameRecord>& records, const RobotModel& robot,
                               const std::vector<int>& scored_joints) {
  return ScoreRecords(records, robot, robot, scored_joints);
}

/// Linear-interpolated percentile (p in [0, 1], else std::invalid_argument); NaN for an empty list.
double Percentile(std::vector<double> values, double p);

}  // namespace armsight::harness
