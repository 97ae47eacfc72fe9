#include "harness/sweep/merge.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

namespace armsight::harness {
namespace fs = std::filesystem;

std::vector<std::string> FixedColumns(const SweepSpec& spec) {
  std::vector<std::string> c = {"id"};
  for (const auto& a : spec.axes) c.push_back(a.name);
  c.push_back("seed");
  return c;
}

SweepTable SortInGridOrder(const SweepSpec& spec, SweepTable table, const std::string& what) {
  const auto grid = ExpandGrid(spec);
  std::map<std::string, int> order;
  for (const auto& r : grid) order[r.id] = r.index;
  std::map<int, std::vector<std::string>> by_index;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& id = table.Cell(r, "id");
    const auto it = order.find(id);
    if (it == order.end()) {
      throw std::runtime_error(what + ": run '" + id + "' is not in the grid of " + spec.file +
                               " (was the sweep file changed?)");
    }
    by_index.emplace(it->second, table.rows[r]);  // keeps the first row of an id
  }
  table.rows.clear();
  for (auto& [index, row] : by_index) table.rows.push_back(std::move(row));
  return table;
}

void CheckSweepHeader(const SweepSpec& spec, const SweepTable& t, const std::string& path) {
  const auto fixed = FixedColumns(spec);
  const bool ok = t.header.size() >= fixed.size() + 1 &&
                  std::equal(fixed.begin(), fixed.end(), t.header.begin()) &&
                  t.header.back() == "status";
  if (!ok) {
    std::string expected;
    for (const auto& c : fixed) expected += c + ",";
    throw std::runtime_error(path + ": not a sweep.csv of " + spec.file +
                             " (expected the columns " + expected +
                             "...,status; was the sweep file changed?)");
  }
}

SweepTable WithSummaryColumns(const SweepTable& t, size_t fixed,
                              const std::vector<std::string>& summary) {
  SweepTable out;
  out.header.assign(t.header.begin(), t.header.begin() + static_cast<long>(fixed));
  out.header.insert(out.header.end(), summary.begin(), summary.end());
  out.header.push_back("status");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<std::string> row;
    for (const auto& c : out.header) row.push_back(t.Cell(r, c));
    out.rows.push_back(row);
  }
  return out;
}

SweepTable MergeSweeps(const SweepSpec& spec, const std::vector<std::string>& shard_dirs,
                       const std::string& out_dir, std::vector<std::string>* missing) {
  const std::vector<std::string> fixed = FixedColumns(spec);
  SweepTable merged;
  merged.header = fixed;
  merged.header.push_back("status");
  std::vector<std::string> summary_cols;
  std::string summary_from;
  std::vector<SweepTable> tables;
  for (const auto& dir : shard_dirs) {
    const std::string path = (fs::path(dir) / "sweep.csv").string();
    if (!fs::exists(path)) throw std::runtime_error(dir + ": no sweep.csv (not a sweep folder?)");
    SweepTable t = ReadCsv(path);
    CheckSweepHeader(spec, t, path);
    const std::vector<std::string> cols(t.header.begin() + static_cast<long>(fixed.size()),
                                        t.header.end() - 1);
    if (!cols.empty()) {
      if (summary_cols.empty()) {
        summary_cols = cols;
        summary_from = path;
      } else if (cols != summary_cols) {
        throw std::runtime_error(path + ": other summary columns than " + summary_from +
                                 "; cannot merge");
      }
    }
    tables.push_back(std::move(t));
  }
  merged = WithSummaryColumns(merged, fixed.size(), summary_cols);
  for (const auto& t : tables) {
    const SweepTable full = WithSummaryColumns(t, fixed.size(), summary_cols);
    merged.rows.insert(merged.rows.end(), full.rows.begin(), full.rows.end());
  }
  merged = SortInGridOrder(spec, merged, "merge");
  if (missing) {
    missing->clear();
    std::set<std::string> have;
    for (size_t r = 0; r < merged.rows.size(); ++r) have.insert(merged.Cell(r, "id"));
    for (const auto& run : ExpandGrid(spec)) {
      if (!have.count(run.id)) missing->push_back(run.id);
    }
  }
  fs::create_directories(out_dir);
  WriteCsvAtomic((fs::path(out_dir) / "sweep.csv").string(), merged);
  return merged;
}

}  // namespace armsight::harness
