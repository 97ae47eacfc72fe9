#pragma once
/// @file The allowed values of a number, in the units the user writes (a YAML key's units):
/// "> 0", ">= 1", "in [0, 90]", "in (0, 1]", or any finite number.

#include <limits>
#include <string>

namespace armsight::config {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range Finite() { return {}; }
  static Range Above(double lo) { return {lo, kInf, true, false}; }                ///< > lo
  static Range AtLeast(double lo) { return {lo, kInf, false, false}; }             ///< >= lo
  static Range AtMost(double hi) { return {-kInf, hi, false, false}; }             ///< <= hi
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }     ///< [lo, hi]
  static Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }  ///< (lo, hi]

  /// Whether `value` (in internal units, = user units x scale) is finite and inside.
  bool Contains(double value, double scale = 1) const;
  /// "> 0", ">= 1", "<= 5", "in [0, 90]", "in (0, 1]", "a finite number".
  std::string Describe() const;
  /// For an int: this range cut to what an int holds.
  Range ForInt() const;
  /// "an integer in [1, 16384]" (ForInt's range).
  std::string DescribeInt() const { return "an integer " + ForInt().Describe(); }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// A number as messages print it: whole numbers below 1e15 in full ("16384", "2147483647"),
/// others with 6 significant digits ("-0.0174533", "1e+308").
std::string FormatNumber(double v);

}  // namespace armsight::config
