#pragma once
/// @file The one check helper of the libraries' ValidateOrThrow() functions. Each throws a
/// ConfigError naming the field as the user writes it (with the section prefix given once):
///
///   const config::Check c("tof.");
///   c.InRange("supersample", supersample, config::Range::Closed(1, 16));
///   c.Compare("max_range_m", max_range_m, ">", "min_range_m", min_range_m);
///
/// Field declarations (config/field.hpp) check their own ranges with config::Validate; Check is
/// for what a single field's range cannot say (cross-field rules, vectors, odd/even, ...).

#include "config/config_error.hpp"
#include "config/range.hpp"

#include <string>
#include <vector>

namespace armsight::config {

class Check {
 public:
  /// `prefix`: the section, "articulated." or "" for none.
  explicit Check(std::string prefix = "") : prefix_(std::move(prefix)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& expected,
                         const std::string& got) const;
  [[noreturn]] void Fail(const std::string& field, const std::string& expected, double got) const;
  /// `value` (internal units) in `range` (user units; value = user value x scale).
  void InRange(const std::string& field, double value, const Range& range, double scale = 1) const;
  /// `value op other`, op one of "<", "<=", ">", ">=" (both in internal units, printed / scale):
  /// "max_range_m: expected > tof.min_range_m (0.5), got 0.3".
  void Compare(const std::string& field, double value, const std::string& op,
               const std::string& other_field, double other, double scale = 1) const;
  /// A condition with its own words ("expected an odd number >= 3, got 4").
  void Require(bool ok, const std::string& field, const std::string& expected, double got) const {
    if (!ok) Fail(field, expected, got);
  }

  const std::string& prefix() const { return prefix_; }

 private:
  std::string prefix_;
};

/// "a", "a or b", "a, b or c": the expected text of a choice.
std::string OneOf(const std::vector<std::string>& names);

}  // namespace armsight::config
