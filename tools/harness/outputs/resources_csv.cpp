#include "harness/outputs/resources_csv.hpp"

#include "harness/outputs/run_outputs.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace armsight::harness {

double ResidentMb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return std::nan("");
  long size = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  if (n != 2) return std::nan("");
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) /
         (1024.0 * 1024.0);
}

ResourceLog::ResourceLog(const std::string& path, long every)
    : path_(path), every_(every < 1 ? 1 : every), since_time_(std::chrono::steady_clock::now()) {
  if (!path_.empty()) {
    f_.open(path_);
    f_ << "t,frame,rss_mb,wall_ms_per_frame,tracker_ms_mean,iterations_mean,points_mean\n";
    if (!f_) throw std::runtime_error("cannot write " + path_);
  }
}

void ResourceLog::Add(const FrameRecord& r) {
  ++count_;
  ++since_;
  if (r.tracker_ms) {
    ++tracked_;
    tracker_ms_ += *r.tracker_ms;
    iterations_ += r.iterations;
    points_ += r.points;
  }
  last_ = r;
  if (count_ == 1 || count_ % every_ == 0) Row(r);
}

void ResourceLog::Finish() {
  if (since_ > 0) Row(last_);
}

void ResourceLog::Row(const FrameRecord& r) {
  const auto now = std::chrono::steady_clock::now();
  ResourceRow row;
  row.t = r.t;
  row.frame = r.index;
  row.rss_mb = ResidentMb();
  row.wall_ms_per_frame = std::chrono::duration<double, std::milli>(now - since_time_).count() /
                          static_cast<double>(since_);
  const double nan = std::nan("");
  row.tracker_ms_mean = tracked_ ? tracker_ms_ / tracked_ : nan;
  row.iterations_mean = tracked_ ? iterations_ / tracked_ : nan;
  row.points_mean = tracked_ ? points_ / tracked_ : nan;
  rows_.push_back(row);
  if (f_.is_open()) {
    f_ << FixedOrNan(row.t, 3) << "," << row.frame << "," << FixedOrNan(row.rss_mb, 3) << ","
       << FixedOrNan(row.wall_ms_per_frame, 3) << "," << FixedOrNan(row.tracker_ms_mean, 3) << ","
       << FixedOrNan(row.iterations_mean, 2) << "," << FixedOrNan(row.points_mean, 1) << "\n";
    f_.flush();
    if (!f_) throw std::runtime_error("cannot write " + path_);
  }
  since_ = 0;
  tracked_ = 0;
  tracker_ms_ = iterations_ = points_ = 0;
  since_time_ = now;
}

namespace {
size_t WarmUp(size_t rows) { return rows / 10; }
}  // namespace

double ResourceLog::RssGrowthMb() const {
  if (rows_.size() < 2) return std::nan("");
  return rows_.back().rss_mb - rows_[WarmUp(rows_.size())].rss_mb;
}

double ResourceLog::FrameMsSlopePerMin() const {
  const size_t first = WarmUp(rows_.size()) + 1;  // the first row after the warm-up row
  if (rows_.size() < first + 3) return std::nan("");
  double st = 0, sy = 0, stt = 0, sty = 0, n = 0;
  for (size_t i = first; i < rows_.size(); ++i) {
    const double t = rows_[i].t / 60.0, y = rows_[i].wall_ms_per_frame;
    st += t, sy += y, stt += t * t, sty += t * y, n += 1;
  }
  const double d = n * stt - st * st;
  return d > 0 ? (n * sty - st * sy) / d : std::nan("");
}

}  // namespace armsight::harness
