// sweep.csv's columns, and the merge of shard folders: the fixed columns (id, axes, seed), the
// summary columns between them and status, grid order.
#pragma once

#include "harness/sweep/sweep_file.hpp"
#include "harness/sweep/sweep_csv.hpp"

#include <string>
#include <vector>

namespace armsight::harness {

/// The fixed leading columns of sweep.csv: id, the axis names, seed.
std::vector<std::string> FixedColumns(const SweepSpec& spec);

/// Whether `t` has summary columns between its `fixed` leading ones and status.
inline bool HasSummaryColumns(const SweepTable& t, size_t fixed) {
  return t.header.size() > fixed + 1;
}

/// Throws unless `t` (read from `path`) is a sweep.csv of `spec`: the fixed columns first,
/// status last.
void CheckSweepHeader(const SweepSpec& spec, const SweepTable& t, const std::string& path);

/// `t` with the summary columns `summary` between its `fixed` leading ones and status (cells
/// kept by name, empty where `t` has no such column).
SweepTable WithSummaryColumns(const SweepTable& t, size_t fixed,
                              const std::vector<std::string>& summary);

/// The table in grid order, one row per id (the first one seen), rows of ids outside the grid
/// are an error naming them.
SweepTable SortInGridOrder(const SweepSpec& spec, SweepTable table, const std::string& what);

/// Combines the sweep.csv of shard folders into `out_dir`/sweep.csv (grid order). Returns the
/// merged table; `missing` gets the grid ids no shard has.
SweepTable MergeSweeps(const SweepSpec& spec, const std::vector<std::string>& shard_dirs,
                       const std::string& out_dir, std::vector<std::string>* missing);

}  // namespace armsight::harness
