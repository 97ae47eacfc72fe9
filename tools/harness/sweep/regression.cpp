#include "harness/sweep/regression.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

namespace armsight::harness {
namespace {
using Verdict = RegressionItem::Verdict;

const char* VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kPass:
      return "ok";
    case Verdict::kImproved:
      return "improved";
    case Verdict::kWorse:
      return "WORSE";
    case Verdict::kNewlyLost:
      return "LOST (was 0)";
    case Verdict::kMissing:
      return "MISSING";
    case Verdict::kNew:
      return "new run";
  }
  return "";
}

bool Fails(Verdict v) {
  return v == Verdict::kWorse || v == Verdict::kNewlyLost || v == Verdict::kMissing;
}

std::map<std::string, size_t> RowsById(const SweepTable& t) {
  std::map<std::string, size_t> rows;
  const int id = t.Column("id");
  if (id < 0) return rows;
  for (size_t r = 0; r < t.rows.size(); ++r) rows.emplace(t.rows[r][static_cast<size_t>(id)], r);
  return rows;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

}  // namespace

bool RegressionResult::passed() const {
  return std::none_of(items.begin(), items.end(),
                      [](const RegressionItem& i) { return Fails(i.verdict); });
}

int RegressionResult::Count(Verdict v) const {
  return static_cast<int>(std::count_if(items.begin(), items.end(),
                                        [v](const RegressionItem& i) { return i.verdict == v; }));
}

RegressionResult CompareToBaseline(const SweepTable& current, const SweepTable& baseline,
                                   const RegressionSpec& spec) {
  if (baseline.Column("id") < 0)
    throw std::runtime_error("baseline " + spec.baseline + ": no 'id' column");
  for (const auto& [metric, tol] : spec.tolerances) {
    if (baseline.Column(metric) < 0) {
      throw std::runtime_error("regression.tolerances." + metric +
                               ": no such column in the baseline " + spec.baseline);
    }
  }
  const auto cur_rows = RowsById(current);
  const auto base_rows = RowsById(baseline);
  RegressionResult result;
  for (size_t b = 0; b < baseline.rows.size(); ++b) {
    const std::string id = baseline.Cell(b, "id");
    if (baseline.Cell(b, "status") != "ok" && baseline.Column("status") >= 0)
      continue;  // failed in the baseline too
    const auto it = cur_rows.find(id);
    if (it == cur_rows.end() ||
        (current.Column("status") >= 0 && current.Cell(it->second, "status") != "ok")) {
      RegressionItem item;
      item.run_id = id;
      item.verdict = Verdict::kMissing;
      item.note = it == cur_rows.end() ? "not in the sweep" : current.Cell(it->second, "status");
      result.items.push_back(item);
      continue;
    }
    const size_t c = it->second;
    bool lost_checked = false;
    for (const auto& [metric, tol] : spec.tolerances) {
      RegressionItem item;
      item.run_id = id;
      item.metric = metric;
      item.baseline = CellNumber(baseline.Cell(b, metric));
      item.current = CellNumber(current.Cell(c, metric));
      const double slack = std::max(tol.abs, tol.rel * std::abs(item.baseline));
      item.limit = item.baseline + slack;
      if (std::isnan(item.baseline)) {
        item.verdict = Verdict::kPass;  // nothing to compare against
      } else if (std::isnan(item.current) || item.current > item.limit) {
        item.verdict = Verdict::kWorse;
      } else if (item.current < item.baseline - slack) {
        item.verdict = Verdict::kImproved;
      }
      if (metric == "lost_events") {
        lost_checked = true;
        if (item.baseline == 0 && !(item.current <= 0)) item.verdict = Verdict::kNewlyLost;
      }
      result.items.push_back(item);
    }
    if (!lost_checked && baseline.Column("lost_events") >= 0) {
      RegressionItem item;
      item.run_id = id;
      item.metric = "lost_events";
      item.baseline = CellNumber(baseline.Cell(b, "lost_events"));
      item.current = CellNumber(current.Cell(c, "lost_events"));
      item.limit = item.baseline == 0 ? 0 : std::numeric_limits<double>::infinity();
      if (item.baseline == 0 && !(item.current <= 0)) item.verdict = Verdict::kNewlyLost;
      result.items.push_back(item);
    }
  }
  for (size_t c = 0; c < current.rows.size(); ++c) {
    const std::string id = current.Cell(c, "id");
    if (base_rows.count(id)) continue;
    RegressionItem item;
    item.run_id = id;
    item.verdict = Verdict::kNew;
    item.note = "not in the baseline";
    result.items.push_back(item);
  }
  return result;
}

std::string RegressionResult::Table() const {
  std::vector<std::vector<std::string>> rows = {
      {"run", "metric", "baseline", "now", "limit", "verdict"}};
  for (const auto& i : items) {
    if (i.verdict == Verdict::kPass) continue;
    if (i.metric.empty()) {
      rows.push_back({i.run_id, "-", "-", "-", "-",
                      std::string(VerdictText(i.verdict)) + " (" + i.note + ")"});
    } else {
      rows.push_back({i.run_id, i.metric, Num(i.baseline), Num(i.current), Num(i.limit),
                      VerdictText(i.verdict)});
    }
  }
  std::string out;
  if (rows.size() > 1) {
    std::vector<size_t> w(rows[0].size(), 0);
    for (const auto& r : rows)
      for (size_t k = 0; k < r.size(); ++k) w[k] = std::max(w[k], r[k].size());
    for (const auto& r : rows) {
      std::string line;
      for (size_t k = 0; k < r.size(); ++k) {
        line += r[k] + (k + 1 < r.size() ? std::string(w[k] - r[k].size() + 2, ' ') : "");
      }
      out += line + "\n";
    }
  }
  const int worse = Count(Verdict::kWorse) + Count(Verdict::kNewlyLost) + Count(Verdict::kMissing);
  out += passed() ? "regression check passed"
                  : "regression check FAILED: " + std::to_string(worse) + " problem(s)";
  out += " (" + std::to_string(Count(Verdict::kImproved)) + " improved)\n";
  return out;
}

}  // namespace armsight::harness
