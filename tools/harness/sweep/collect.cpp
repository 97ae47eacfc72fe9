#include "harness/sweep/collect.hpp"

#include "harness/outputs/provenance.hpp"
#include "harness/sweep/merge.hpp"

#include <filesystem>
#include <fstream>

namespace armsight::harness {
namespace fs = std::filesystem;

std::vector<std::string> RunArguments(const SweepSpec& spec, const SweepRun& run,
                                      const std::string& runner, const std::string& out_dir) {
  std::vector<std::string> args = {runner, "run", spec.base_scenario, "--out",
                                   (fs::path(out_dir) / "runs" / run.id).string()};
  for (const auto& [k, v] : run.sets) args.insert(args.end(), {"--set", k + "=" + v});
  args.push_back("--quiet");
  return args;
}

std::vector<std::string> SweepCommands(const SweepSpec& spec, const std::string& runner,
                                       const std::string& out_dir, const Shard& shard,
                                       int render_threads) {
  SweepSpec absolute = spec;
  absolute.base_scenario = fs::absolute(spec.base_scenario).lexically_normal().string();
  const std::string out = fs::absolute(out_dir).lexically_normal().string();
  std::vector<std::string> lines;
  for (const SweepRun& run : ExpandGrid(spec)) {
    if (!shard.Contains(run)) continue;
    std::string line = "env LP_NUM_THREADS=" + std::to_string(render_threads);
    for (const auto& a : RunArguments(absolute, run, fs::absolute(runner).string(), out))
      line += " " + ShellQuote(a);
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> SweepRow(const SweepRun& run, const nlohmann::json& summary,
                                  const std::vector<std::string>& summary_columns,
                                  const std::string& status) {
  std::vector<std::string> row = {run.id};
  row.insert(row.end(), run.axis_values.begin(), run.axis_values.end());
  row.push_back(std::to_string(run.seed));
  const auto cells = SummaryCells(summary, summary_columns);
  row.insert(row.end(), cells.begin(), cells.end());
  row.push_back(status);
  return row;
}

CollectResult CollectSweep(const SweepSpec& spec, const std::string& out_dir) {
  CollectResult out;
  const fs::path runs = fs::path(out_dir) / "runs";
  if (!fs::is_directory(runs)) {
    throw std::runtime_error("--collect: no run folders in '" + out_dir + "' (expected " +
                             runs.string() +
                             "/<id>/summary.json, written by the commands of --list)");
  }
  struct Found {
    const SweepRun* run;
    nlohmann::json summary;
    std::string status;
  };
  const std::vector<SweepRun> grid = ExpandGrid(spec);
  std::vector<Found> found;
  std::vector<std::string> summary_columns;
  for (const SweepRun& run : grid) {
    const fs::path summary_path = runs / run.id / "summary.json";
    Found f{&run, nlohmann::json(), ""};
    if (fs::exists(summary_path)) {
      std::ifstream in(summary_path);
      try {
        f.summary = nlohmann::json::parse(in);
        const auto it = f.summary.find("status");
        f.status =
            it != f.summary.end() && it->is_string() && *it == "degraded" ? "degraded" : "ok";
      } catch (const nlohmann::json::exception&) {
        f.summary = nlohmann::json();
        f.status = "failed (bad summary.json)";
      }
    } else if (fs::exists(runs / (run.id + ".failed")) || fs::exists(runs / run.id)) {
      f.status = "failed (no summary.json)";
    } else {
      out.missing.push_back(run.id);
      continue;
    }
    if (summary_columns.empty() && f.summary.is_object())
      summary_columns = SummaryColumns(f.summary);
    out.failed += f.status.rfind("failed", 0) == 0;
    found.push_back(std::move(f));
  }
  out.table.header = FixedColumns(spec);
  out.table.header.insert(out.table.header.end(), summary_columns.begin(), summary_columns.end());
  out.table.header.push_back("status");
  for (const Found& f : found)
    out.table.rows.push_back(SweepRow(*f.run, f.summary, summary_columns, f.status));
  WriteCsvAtomic((fs::path(out_dir) / "sweep.csv").string(), out.table);
  return out;
}

}  // namespace armsight::harness
