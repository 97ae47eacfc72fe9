#pragma once
/// @file The CI regression check: a sweep.csv against a stored baseline sweep.csv, run by run.
/// All metrics are errors or costs (lower is better). A metric fails when
/// current > baseline + max(abs, rel·|baseline|); a run that had lost_events 0 and now has more
/// fails whatever the tolerances; a baseline run missing (or failed) in the current sweep fails.

#include "harness/sweep/sweep_csv.hpp"

#include <string>
#include <utility>
#include <vector>

namespace armsight::harness {

struct Tolerance {
  double abs = 0;  ///< allowed increase in the metric's unit, @pre >= 0
  double rel = 0;  ///< allowed increase as a fraction of the baseline value, @pre >= 0
};

/// The `regression:` section of a sweep file.
struct RegressionSpec {
  std::string baseline;  ///< baseline CSV path (resolved against the sweep file's folder)
  std::vector<std::pair<std::string, Tolerance>>
      tolerances;  ///< metric column -> tolerance, in file order
};

struct RegressionItem {
  enum class Verdict { kPass, kImproved, kWorse, kNewlyLost, kMissing, kNew };
  std::string run_id;
  std::string metric;  ///< column name ("" for kMissing / kNew)
  double baseline = 0;
  double current = 0;
  double limit = 0;  ///< the largest passing value
  Verdict verdict = Verdict::kPass;
  std::string note;  ///< for kMissing: why ("not in the sweep", "failed (exit 2)")
};

struct RegressionResult {
  std::vector<RegressionItem> items;  ///< baseline run order, then tolerance order
  bool passed() const;
  int Count(RegressionItem::Verdict v) const;
  /// A readable report: the failures and improvements as a table, then a one-line verdict.
  std::string Table() const;
};

/// Compares `current` against `baseline`. Throws std::runtime_error when a tolerance names a
/// metric that is not a column of the baseline.
RegressionResult CompareToBaseline(const SweepTable& current, const SweepTable& baseline,
                                   const RegressionSpec& spec);

}  // namespace armsight::harness
