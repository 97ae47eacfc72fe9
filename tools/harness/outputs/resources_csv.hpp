#pragma once
/// @file resources.csv of `armsight run` (docs/soak.md): the process's memory and the time per
/// frame sampled along the run, so that a leak or a slowdown that grows with run length shows.
/// One row per `every` records (one second of sim time in `run`) and one for the last record:
///   t (s), frame, rss_mb (resident set, /proc/self/statm), wall_ms_per_frame (wall time per
///   record since the previous row: rendering, tracking, writing), tracker_ms_mean,
///   iterations_mean, points_mean (over the records tracked since the previous row).
/// Measured, so never byte-identical: like timing.csv, not part of the lockstep guarantee.

#include "harness/pipeline/frame_record.hpp"

#include <chrono>
#include <fstream>
#include <string>
#include <vector>

namespace armsight::harness {

/// Resident set size of this process in MiB (/proc/self/statm); NaN when unknown.
double ResidentMb();

struct ResourceRow {
  double t = 0;
  long frame = 0;
  double rss_mb = 0;
  double wall_ms_per_frame = 0;
  double tracker_ms_mean = 0, iterations_mean = 0, points_mean = 0;  ///< NaN when none was tracked
};

class ResourceLog {
 public:
  /// `path` "" = keep the rows in memory only. Throws std::runtime_error naming a file it cannot
  /// write.
  ResourceLog(const std::string& path, long every);
  void Add(const FrameRecord& r);
  /// Writes the row of the last record (if not written yet).
  void Finish();
  const std::vector<ResourceRow>& rows() const { return rows_; }
  /// rss_mb of the last row minus that of the row at 10 % of the run (after the warm-up:
  /// renderer, caches, first allocations); NaN with fewer than 2 rows.
  double RssGrowthMb() const;
  /// Least-squares slope of wall_ms_per_frame over t after the same warm-up, in ms per minute
  /// of sim time; NaN with fewer than 3 rows.
  double FrameMsSlopePerMin() const;

 private:
  void Row(const FrameRecord& r);
  std::string path_;
  std::ofstream f_;
  long every_;
  long count_ = 0, since_ = 0, tracked_ = 0;
  double tracker_ms_ = 0, iterations_ = 0, points_ = 0;
  FrameRecord last_;
  std::chrono::steady_clock::time_point since_time_;
  std::vector<ResourceRow> rows_;
};

}  // namespace armsight::harness
