#include "harness/sweep/report.hpp"

#include "harness/outputs/output_dir.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

struct Stats {
  int n = 0;
  double mean = std::nan("");
  double std = std::nan("");
};

Stats MeanStd(const std::vector<double>& v) {
  Stats s;
  double sum = 0;
  for (double x : v) {
    if (std::isfinite(x)) sum += x, ++s.n;
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  double ss = 0;
  for (double x : v) {
    if (std::isfinite(x)) ss += (x - s.mean) * (x - s.mean);
  }
  s.std = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;  // sample standard deviation
  return s;
}

int AxisIndex(const SweepSpec& spec, const std::string& name) {
  for (size_t i = 0; i < spec.axes.size(); ++i) {
    if (spec.axes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

bool IsOk(const SweepTable& t, size_t r) {
  return t.Column("status") < 0 || t.Cell(r, "status") == "ok";
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

}  // namespace

std::vector<PlotSeries> CurveSeries(const SweepSpec& spec, const SweepCurve& curve,
                                    const SweepTable& table, PlotOptions* options) {
  if (table.Column(curve.y) < 0) {
    throw std::runtime_error("curve '" + curve.name + "': y '" + curve.y +
                             "' is not a column of sweep.csv");
  }
  const int xa = AxisIndex(spec, curve.x);
  if (xa < 0)
    throw std::runtime_error("curve '" + curve.name + "': x '" + curve.x + "' is not an axis");
  const SweepAxis& x_axis = spec.axes[static_cast<size_t>(xa)];
  std::vector<int> group_axes;
  for (const auto& g : curve.group) group_axes.push_back(AxisIndex(spec, g));

  bool numeric = true;
  for (const auto& v : x_axis.values) numeric = numeric && std::isfinite(CellNumber(v.label));
  XScale scale = XScale::kLinear;
  if (curve.x_scale == "symlog") scale = XScale::kSymlog;
  if (curve.x_scale == "categorical" || !numeric) scale = XScale::kCategorical;

  // Series in grid order of the group values; points in axis order.
  std::vector<std::string> series_keys;
  std::map<std::string, std::vector<std::string>> series_labels;
  for (const auto& run : ExpandGrid(spec)) {
    if (std::any_of(curve.where.begin(), curve.where.end(), [&](const auto& w) {
          return run.axis_values[static_cast<size_t>(AxisIndex(spec, w.first))] != w.second;
        })) {
      continue;
    }
    std::vector<std::string> labels;
    for (int g : group_axes) labels.push_back(run.axis_values[static_cast<size_t>(g)]);
    const std::string key = Join(labels, "\x1f");
    if (!series_labels.count(key)) {
      series_keys.push_back(key);
      series_labels[key] = labels;
    }
  }
  std::map<std::string, std::vector<std::vector<double>>> samples;  // key -> per x value
  for (const auto& k : series_keys) samples[k].resize(x_axis.values.size());
  for (size_t r = 0; r < table.rows.size(); ++r) {
    if (!IsOk(table, r)) continue;
    if (std::any_of(curve.where.begin(), curve.where.end(),
                    [&](const auto& w) { return table.Cell(r, w.first) != w.second; })) {
      continue;
    }
    std::vector<std::string> labels;
    for (const auto& g : curve.group) labels.push_back(table.Cell(r, g));
    const auto it = samples.find(Join(labels, "\x1f"));
    if (it == samples.end()) continue;
    const std::string& x = table.Cell(r, curve.x);
    for (size_t i = 0; i < x_axis.values.size(); ++i) {
      if (x_axis.values[i].label == x) it->second[i].push_back(CellNumber(table.Cell(r, curve.y)));
    }
  }
  std::vector<PlotSeries> series;
  for (const auto& k : series_keys) {
    PlotSeries s;
    s.name = series_labels[k].empty() ? curve.y : Join(series_labels[k], ", ");
    for (size_t i = 0; i < x_axis.values.size(); ++i) {
      const Stats st = MeanStd(samples[k][i]);
      s.x.push_back(scale == XScale::kCategorical ? static_cast<double>(i)
                                                  : CellNumber(x_axis.values[i].label));
      s.y.push_back(st.mean);
      s.spread.push_back(st.std);
    }
    series.push_back(std::move(s));
  }
  if (options) {
    options->title = curve.title;
    options->x_label = curve.x;
    options->y_label = curve.y + (spec.repetitions > 1 ? " (mean +- std over seeds)" : "");
    options->x_scale = scale;
    options->y_log = curve.y_log;
    options->x_categories.clear();
    if (scale == XScale::kCategorical) {
      for (const auto& v : x_axis.values) options->x_categories.push_back(v.label);
    }
  }
  return series;
}

// Long (over ~80 lines) on purpose: report.md's sections in the order they are read (table, curves,
// failed runs).
std::vector<std::string> WriteSweepReport(const SweepSpec& spec, const SweepTable& table,
                                          const std::string& out_dir) {
  fs::create_directories(out_dir);
  std::vector<std::string> pngs;
  for (const auto& curve : spec.curves) {
    PlotOptions options;
    const auto series = CurveSeries(spec, curve, table, &options);
    const std::string png =
        SafeJoin(out_dir, curve.name + ".png", "curve '" + curve.name + "'").string();
    WriteLinePlot(png, series, options);
    pngs.push_back(png);
  }

  std::string md = "# Sweep " + spec.name + "\n\n";
  int ok = 0, degraded = 0;
  std::vector<std::string> failed;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    if (IsOk(table, r)) {
      ++ok;
    } else {
      degraded += table.Cell(r, "status") == "degraded";
      failed.push_back(table.Cell(r, "id") + ": " + table.Cell(r, "status"));
    }
  }
  const size_t grid = ExpandGrid(spec).size();
  md += "Sweep file `" + spec.file + "`, base scenario `" + spec.base_scenario + "`; " +
        std::to_string(grid) + " runs in the grid, " + std::to_string(table.rows.size()) +
        " in sweep.csv (" + std::to_string(ok) + " ok, " +
        (degraded > 0 ? std::to_string(degraded) + " degraded, " : std::string()) +
        std::to_string(failed.size() - static_cast<size_t>(degraded)) + " failed).\n\n";

  // One table row per axis combination: mean ± std over the seeds' successful runs.
  std::vector<std::string> metrics;
  for (const char* m :
       {"joint_rms_deg_mean", "tcp_rms_mm", "tracker_ms_median", "frames_dropped", "lost_events"}) {
    if (table.Column(m) >= 0) metrics.push_back(m);
  }
  std::vector<std::string> header;
  for (const auto& a : spec.axes) header.push_back(a.name);
  header.push_back("runs ok");
  header.insert(header.end(), metrics.begin(), metrics.end());
  md += "| " + Join(header, " | ") + " |\n|";
  for (size_t i = 0; i < header.size(); ++i) md += (i < spec.axes.size() ? "---|" : "---:|");
  md += "\n";
  std::vector<std::string> combos;
  std::map<std::string, std::vector<std::string>> combo_labels;
  for (const auto& run : ExpandGrid(spec)) {
    const std::string key = Join(run.axis_values, "\x1f");
    if (!combo_labels.count(key)) combos.push_back(key), combo_labels[key] = run.axis_values;
  }
  for (const auto& key : combos) {
    std::vector<size_t> rows;
    int n_all = 0, n_degraded = 0;
    for (size_t r = 0; r < table.rows.size(); ++r) {
      std::vector<std::string> labels;
      for (const auto& a : spec.axes) labels.push_back(table.Cell(r, a.name));
      if (Join(labels, "\x1f") != key) continue;
      ++n_all;
      if (IsOk(table, r)) rows.push_back(r);
      n_degraded += table.Cell(r, "status") == "degraded";
    }
    std::vector<std::string> cells = combo_labels[key];
    cells.push_back(std::to_string(rows.size()) + "/" + std::to_string(n_all));
    for (const auto& m : metrics) {
      std::vector<double> v;
      for (size_t r : rows) v.push_back(CellNumber(table.Cell(r, m)));
      const Stats st = MeanStd(v);
      char buf[64];
      if (st.n == 0) {
        // Degraded: the run finished but cannot be trusted (the track lost throughout, a
        // camera that never saw the robot); its figures are in sweep.csv.
        std::snprintf(buf, sizeof(buf), "%s", n_degraded > 0 ? "degraded" : "-");
      } else {
        std::snprintf(buf, sizeof(buf), "%.3g ± %.2g", st.mean, st.std);
      }
      cells.push_back(buf);
    }
    md += "| " + Join(cells, " | ") + " |\n";
  }
  md +=
      "\nMean ± sample standard deviation over the successful runs (seeds) of each combination; "
      "the "
      "curves average the same runs. `degraded`: no run of the combination could be trusted (the "
      "track "
      "lost throughout, or a camera never saw the robot); sweep.csv has their figures.\n";
  if (!spec.curves.empty()) {
    md += "\n## Curves\n\n";
    for (const auto& c : spec.curves) md += "![" + c.title + "](" + c.name + ".png)\n\n";
  }
  if (!failed.empty()) {
    md += degraded > 0 ? "\n## Degraded and failed runs\n\nLogs: `runs/<id>/log.txt`; warnings: "
                         "`runs/<id>/summary.json`.\n\n"
                       : "\n## Failed runs\n\nLogs: `runs/<id>/log.txt`.\n\n";
    for (const auto& f : failed) md += "- " + f + "\n";
  }
  const std::string path = (fs::path(out_dir) / "report.md").string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << md;
  if (!out) throw std::runtime_error("cannot write " + path);
  return pngs;
}

}  // namespace armsight::harness
