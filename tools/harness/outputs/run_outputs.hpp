#pragma once
/// @file The files a tracking run writes from its records (docs/scenarios.md "armsight run",
/// docs/track.md "armsight track"): frames.csv (scored against truth), estimates.csv (streamed,
/// one row per finished frame), the summary's score keys, and the plots.

#include "harness/pipeline/frame_record.hpp"
#include "harness/pipeline/scoring.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace armsight::harness {

/// "%.{digits}f", or "nan".
std::string FixedOrNan(double v, int digits = 6);
/// The reports' note on the threads an update used: " (1 thread)", " (2 threads)".
std::string ThreadsNote(int threads);

/// frames.csv: t, q_true_*, q_est_*, err_* (deg), tcp_err_mm, tracker_ms (only when
/// `with_times`: lockstep runs leave it empty so that they are byte-identical), iterations,
/// converged, dropped, lost, no_observation, unconfirmed. Records without truth are skipped.
/// With `stale` (ScoreRecords of StaleRecords), also age_ms and err_stale_* (deg): the estimate
/// as it finished, not predicted to the time it was used. Last (so that scripts reading by name
/// keep working): std_* (deg, the tracker's own per-joint std of the estimate in force; "inf"
/// for a joint the data cannot fix), residual_mm and inliers of the update run on the frame (0
/// when dropped).
void WriteFramesCsv(const std::string& path, const std::vector<FrameRecord>& records,
                    const RunSummary& scores, bool with_times, const RunSummary* stale = nullptr);

/// joints_rad.csv: t, index, then per joint by its URDF name q_true_<name> (only `with_truth`;
/// "nan" for a record without truth), q_est_<name>, q_std_<name> ("inf": unobservable), in rad
/// (m for a prismatic joint), every record. frames.csv has the same in degrees. Throws
/// std::runtime_error naming the file for a joint name that cannot be a CSV column.
void WriteJointsRadCsv(const std::string& path, const std::vector<FrameRecord>& records,
                       const RobotModel& robot, bool with_truth);

/// Which joint values a TUM trajectory poses: the truth (records without one are skipped) or the
/// estimate.
enum class TcpPoses { kTruth, kEstimate };

/// A TUM trajectory file (as evo's `evo_ape tum` reads it): per record one line
/// `t x y z qx qy qz qw` of link `tcp_link`'s pose in the robot's base frame by
/// ForwardKinematics(robot, q), t in s, position in m, the unit quaternion with qw >= 0.
/// Throws std::runtime_error naming the file when it cannot write it, std::out_of_range for a
/// link `robot` does not have.
void WriteTcpTum(const std::string& path, const std::vector<FrameRecord>& records,
                 const RobotModel& robot, const std::string& tcp_link, TcpPoses which);

/// The records with q_est replaced by q_stale (the estimate as its update finished).
std::vector<FrameRecord> StaleRecords(std::vector<FrameRecord> records);

/// summary.json's stale_estimate: whether the scored estimate was predicted to its time of use
/// (`predicted`), the mean age of the estimates when used (age_ms_mean, over records with
/// truth), and the stale estimate's joint_rms_deg, joint_rms_deg_mean and tcp_rms_mm.
nlohmann::ordered_json StaleSummary(const std::vector<FrameRecord>& records,
                                    const RunSummary& stale, bool predicted);

/// The score keys of summary.json, appended to `j` in the contract's order: frames,
/// frames_tracked, frames_dropped, frames_no_observation, frames_lost, and, when
/// `with_truth`, joint_rms_deg, joint_max_deg, scored_joints (1-based), joint_rms_deg_mean,
/// tcp_rms_mm, tcp_max_mm; then tracker_ms_median/p95 (null unless `with_times`), lost_events.
void AppendScores(nlohmann::ordered_json& j, const RunSummary& scores,
                  const std::vector<int>& scored_joints, bool with_truth, bool with_times);

/// Writes `j` pretty-printed; throws std::runtime_error naming the file.
void WriteJson(const std::string& path, const nlohmann::ordered_json& j);

/// estimates.csv, written as the run goes: every row is flushed when its frame is finished, so
/// a run stopped by Ctrl-C or a failing source leaves every finished row intact.
/// Columns: t, index, q_est_* (deg), q_std_* (deg), iterations, residual_mm, inliers, points,
/// converged, dropped, lost, no_observation, tracker_ms.
class EstimatesCsv {
 public:
  EstimatesCsv(const std::string& path, int dof);  ///< throws std::runtime_error naming the file
  void Write(const FrameRecord& r);

 private:
  std::string path_;
  std::ofstream f_;
  int dof_;
};

struct PlotLabels {
  std::string run;      ///< the scenario's or the source's name, for titles
  std::string tracker;  ///< the tracker's name
  std::string mode;     ///< "lockstep", "realtime", "live"
};

/// plots/joint_error.png (scored joints) and plots/tcp_error.png, from records with truth.
void WriteErrorPlots(const std::string& dir, const std::vector<FrameRecord>& records,
                     const RunSummary& scores, const std::vector<int>& scored_joints,
                     const PlotLabels& labels);
/// plots/tracker_ms.png, when any frame was tracked (returns whether it wrote it).
bool WriteTimingPlot(const std::string& dir, const std::vector<FrameRecord>& records,
                     const PlotLabels& labels);
/// plots/joint_estimates.png (deg over time) and plots/joint_std.png (the tracker's per-joint
/// std, log scale; unobservable joints at the top).
void WriteEstimatePlots(const std::string& dir, const std::vector<FrameRecord>& records,
                        const PlotLabels& labels);

}  // namespace armsight::harness
