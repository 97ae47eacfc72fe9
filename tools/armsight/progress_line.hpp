#pragma once
/// @file A progress line on stderr, as every long command shows it: rewritten in place on a
/// terminal; otherwise (CI and cluster logs) a plain line at most every 5 s, and always the last.
/// Commands say what, how far, the time elapsed and, where the total is known, an eta:
/// `run paper_2xr200: frame 120/450, 41 s elapsed, eta 113 s` (CountProgress).

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace armsight::cli {

class ProgressLine {
 public:
  using Clock = std::chrono::steady_clock;

  /// `interval`: the least time between two plain lines (not on a terminal); `out` and `now`
  /// are the stream and the clock (tests give their own).
  explicit ProgressLine(bool tty = isatty(STDERR_FILENO),
                        Clock::duration interval = std::chrono::seconds(5), std::FILE* out = stderr,
                        std::function<Clock::time_point()> now = &Clock::now)
      : tty_(tty), interval_(interval), out_(out), now_(std::move(now)), start_(now_()) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  /// Ends a terminal line left open.
  ~ProgressLine() {
    if (tty_ && open_) std::fprintf(out_, "\n");
  }

  /// `final`: the last line (ends the terminal line; always printed to a log).
  void Show(const std::string& line, bool final = false) {
    if (tty_) {
      std::fprintf(out_, "\r%s   %s", line.c_str(), final ? "\n" : "");
      std::fflush(out_);
      open_ = !final;
      return;
    }
    const Clock::time_point now = now_();
    if (!final && shown_ && now - last_ < interval_) return;
    std::fprintf(out_, "%s\n", line.c_str());
    std::fflush(out_);
    last_ = now;
    shown_ = true;
  }

  /// Seconds since the line was made (the command's work started).
  double ElapsedSeconds() const { return std::chrono::duration<double>(now_() - start_).count(); }

 private:
  bool tty_;
  Clock::duration interval_;
  std::FILE* out_;
  std::function<Clock::time_point()> now_;
  Clock::time_point start_;
  bool open_ = false, shown_ = false;
  Clock::time_point last_{};
};

/// "WHAT: UNIT DONE/TOTAL, E s elapsed, eta R s": the eta from the mean time per unit so far;
/// none before the first unit, at the end, or with TOTAL unknown (<= 0: "UNIT DONE").
inline std::string CountProgress(const std::string& what, const std::string& unit, long done,
                                 long total, double elapsed_s) {
  char buf[96];
  std::string s = what + ": " + unit + " " + std::to_string(done);
  if (total > 0) s += "/" + std::to_string(total);
  std::snprintf(buf, sizeof buf, ", %.0f s elapsed", elapsed_s);
  s += buf;
  if (total > 0 && done > 0 && done < total) {
    std::snprintf(
        buf, sizeof buf, ", eta %.0f s",
        std::ceil(elapsed_s * static_cast<double>(total - done) / static_cast<double>(done)));
    s += buf;
  }
  return s;
}

}  // namespace armsight::cli
