#pragma once
// Range checks for command-line numbers with readable messages: CLI11's own Range /
// PositiveNumber print their bounds in full (a 309-digit double maximum). A validator sees the
// text before it is converted, so a value too large for the option's type is caught here too.
//   --duration: expected > 0, got -1
//   --jobs: expected an integer in 1..256, got 1e9
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace armsight::cli {
namespace detail {

inline std::string Trimmed(double v) {
  std::string s = std::to_string(v);
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

/// Parses a whole number text (strtod); false when it is not one.
inline bool ParseNumber(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end && *end == '\0';
}

}  // namespace detail

/// A finite number > 0.
inline CLI::Validator Positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!detail::ParseNumber(text, v) || !(v > 0) || !std::isfinite(v))
          return "expected a number > 0, got " + text;
        return "";
      },
      "> 0", "POSITIVE");
}

/// A finite number >= 0.
inline CLI::Validator NonNegative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!detail::ParseNumber(text, v) || !(v >= 0) || !std::isfinite(v))
          return "expected a number >= 0, got " + text;
        return "";
      },
      ">= 0", "NONNEGATIVE");
}

/// A number in [lo, hi].
inline CLI::Validator Between(double lo, double hi) {
  const std::string range = detail::Trimmed(lo) + ".." + detail::Trimmed(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0;
        if (!detail::ParseNumber(text, v) || !(v >= lo && v <= hi))
          return "expected a number in " + range + ", got " + text;
        return "";
      },
      range, "RANGE");
}

/// An integer (digits only, an optional sign) in [lo, hi].
inline CLI::Validator IntegerBetween(long long lo, long long hi) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const size_t start = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
        const bool digits = text.size() > start && text.size() - start <= 18 &&
                            text.find_first_not_of("0123456789", start) == std::string::npos;
        const long long v = digits ? std::strtoll(text.c_str(), nullptr, 10) : 0;
        if (!digits || v < lo || v > hi) return "expected an integer in " + range + ", got " + text;
        return "";
      },
      range, "INT");
}

/// A file to read: a folder is refused here (its readers would report a bare read error); a
/// missing file is left to the reader, which names it.
inline CLI::Validator InputFile() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::error_code ec;
        if (std::filesystem::is_directory(text, ec))
          return "expected a file, got the folder '" + text + "'";
        return "";
      },
      "FILE", "INPUT_FILE");
}

/// `--set KEY=VALUE` (repeatable): a scenario key overridden, as `run`, `render` and `calibrate`
/// take it.
inline CLI::Option* AddSetOption(CLI::App* cmd, std::vector<std::string>& set) {
  return cmd
      ->add_option(
          "--set", set,
          "override a scenario key, KEY=VALUE with dotted keys and list indices, the value as "
          "YAML (--set tracker.method=paper --set sensor.physics=true --set "
          "'joints_deg=[0,10,0,0,0,0]'); repeatable")
      ->take_all();
}

}  // namespace armsight::cli
