#pragma once
/// @file Sweep axes with ranges and derived values (docs/sweeps.md):
///
///   - name: joint_speed_deg_s
///     range: {from: 1, to: 180, steps: 8, spacing: log}   # or step: 10 (linear only)
///     sets:                                               # keys set from the value x
///       trajectory.segments.0.peak_speed_deg_s: "[x, x, x, x, x, 0]"
///       trajectory.segments.0.amplitude_deg: "[x/pi, x/pi, x/pi, x/pi, x/pi, 0]"
///
/// A formula is arithmetic in x: numbers, x, pi, e, + - * / ^ (power), parentheses, and
/// sqrt, exp, log (natural), log10, sin, cos, tan, abs, min(a, b), max(a, b).

#include <string>
#include <vector>

namespace armsight::harness {

/// The value of `formula` at x. Throws std::invalid_argument naming the problem and its
/// position: "unknown name 'y' at column 3 (use x, pi, e, or a function: ...)".
double EvalFormula(const std::string& formula, double x);

/// A number as the value of a `--set` (shortest text that reads back to the same double).
std::string FormulaNumber(double v);

/// The values of a `range:`: `steps` values from `from` to `to` (both included), evenly spaced
/// (linear) or evenly spaced in log (log: from, to > 0); or from `from` by `step` while <= to
/// (plus a rounding allowance). Throws std::invalid_argument for an empty or endless range.
std::vector<double> RangeValues(double from, double to, int steps, double step, bool log_spacing);

}  // namespace armsight::harness
