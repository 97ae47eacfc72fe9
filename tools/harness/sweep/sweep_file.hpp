#pragma once
/// @file Sweep files (scenarios/sweeps/*.yaml, format in docs/sweeps.md) and their grid: the
/// cartesian product of the axes and the repetitions, in a fixed order, each run with a stable id.

#include "harness/sweep/regression.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace armsight::harness {

/// `--set` overrides for `armsight run`: (dotted key, value as YAML text).
using SetList = std::vector<std::pair<std::string, std::string>>;

struct SweepAxisValue {
  std::string label;  ///< the text in sweep.csv's column (the value, or the name of a named value)
  SetList sets;       ///< what it sets
};

struct SweepAxis {
  std::string name;  ///< sweep.csv column
  std::vector<SweepAxisValue> values;
};

/// A line plot of a sweep.csv column against an axis, one line per combination of `group` axes;
/// each point is the mean ± std over the runs sharing x and group (seeds and any other axes).
struct SweepCurve {
  std::string name;                ///< PNG file stem (default "<y>_vs_<x>")
  std::string x;                   ///< an axis name
  std::string y;                   ///< a sweep.csv column
  std::vector<std::string> group;  ///< axis names
  bool y_log = false;              ///< y_scale: log (else linear)
  std::string x_scale = "auto";    ///< auto (linear when every x is a number, else categorical),
                                   ///< linear, symlog, categorical
  std::string title;
  /// Only the runs with these axis values (axis name -> value label), e.g. {tracker: articulated}.
  std::vector<std::pair<std::string, std::string>> where;
};

struct SweepSpec {
  std::string file;           ///< the sweep file
  std::string name;           ///< default: the file's stem
  std::string base_scenario;  ///< resolved against the sweep file's folder
  SetList set;                ///< fixed overrides for every run
  std::vector<SweepAxis> axes;
  int repetitions = 1;  ///< @pre >= 1; repetition r runs with seed base_seed + r
  int base_seed = 1;    ///< default: the base scenario's `seed`, else 1
  std::vector<SweepCurve> curves;
  std::optional<RegressionSpec> regression;
};

/// Loads and validates a sweep file; errors are "FILE:LINE: key: what".
SweepSpec LoadSweep(const std::string& path);

struct SweepRun {
  int index = 0;                         ///< position in the grid, 0-based
  std::string id;                        ///< "<index>-<values>-s<seed>", e.g. "007-5-paper-tof-s2"
  std::vector<std::string> axis_values;  ///< labels, in axis order
  int seed = 1;
  SetList sets;  ///< spec.set, then each axis value's sets, then seed
};

/// The grid: the first axis varies slowest, repetitions fastest.
std::vector<SweepRun> ExpandGrid(const SweepSpec& spec);

/// `--shard I/N`: run k belongs to shard (k mod N) + 1.
struct Shard {
  int index = 1;  ///< 1-based
  int count = 1;
  bool Contains(const SweepRun& run) const { return run.index % count + 1 == index; }
};
/// Parses "I/N" with 1 <= I <= N; throws std::invalid_argument otherwise.
Shard ParseShard(const std::string& text);

}  // namespace armsight::harness
