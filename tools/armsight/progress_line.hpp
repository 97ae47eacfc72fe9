#pragma once
/// @file A progress line on stderr, as every long command shows it: rewritten in place on a
/// terminal; otherwise (CI and cluster logs) a plain line at most every 5 s, and always the last.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace armsight::cli {

class ProgressLine {
 public:
  explicit ProgressLine(bool tty = isatty(STDERR_FILENO)) : tty_(tty) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  /// Ends a terminal line left open.
  ~ProgressLine() {
    if (tty_ && open_) std::fprintf(stderr, "\n");
  }

  /// `final`: the last line (ends the terminal line; always printed to a log).
  void Show(const std::string& line, bool final = false) {
    if (tty_) {
      std::fprintf(stderr, "\r%s   %s", line.c_str(), final ? "\n" : "");
      open_ = !final;
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (!final && shown_ && now - last_ < std::chrono::seconds(5)) return;
    std::fprintf(stderr, "%s\n", line.c_str());
    last_ = now;
    shown_ = true;
  }

 private:
  bool tty_;
  bool open_ = false, shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace armsight::cli
