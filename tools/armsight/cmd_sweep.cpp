#include "armsight/commands.hpp"
#include "armsight/cli_checks.hpp"
#include "armsight/progress_line.hpp"

#include "harness/pipeline/host_info.hpp"
#include "harness/sweep/regression.hpp"
#include "harness/sweep/collect.hpp"
#include "harness/sweep/report.hpp"
#include "harness/sweep/merge.hpp"
#include "harness/sweep/runner.hpp"
#include "harness/sweep/sweep_file.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace armsight::cli {
namespace {

std::string SelfExe() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0)
    throw std::runtime_error("cannot find the armsight executable (/proc/self/exe); pass --runner");
  return std::string(buf, static_cast<size_t>(n));
}

/// "sweep NAME: run 3/12 done, 2 running, 0 failed, 41 s elapsed, eta 2 min".
std::string SweepProgressText(const std::string& name, const harness::SweepProgress& p,
                              double elapsed_s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "sweep %s: run %d/%d done, %d running, %d failed, %.0f s elapsed",
                name.c_str(), p.done, p.total, p.running, p.failed, elapsed_s);
  std::string s = buf;
  if (p.eta_s >= 0 && p.done < p.total) {
    if (p.eta_s < 60) {
      std::snprintf(buf, sizeof(buf), ", eta %.0f s", std::ceil(p.eta_s));
    } else {
      std::snprintf(buf, sizeof(buf), ", eta %.0f min", std::ceil(p.eta_s / 60));
    }
    s += buf;
  }
  return s;
}

}  // namespace

// Long (over ~80 lines) on purpose: a flat list of the subcommand's flags and its one callback;
// split, its --help text would be scattered.
void AddSweep(CLI::App& app) {
  struct Args {
    std::string sweep;
    std::string out;
    int jobs = 1;
    std::string shard;
    bool resume = false;
    bool force = false;
    std::vector<std::string> merge;
    std::string baseline;
    bool update_baseline = false;
    std::string runner;
    bool list = false;
    bool collect = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("sweep",
                                     "Run a sweep (scenarios/sweeps/*.yaml): every combination of "
                                     "its axes and seeds as an `armsight run`, "
                                     "into DIR/sweep.csv (one row per run), DIR/<curve>.png and "
                                     "DIR/report.md. See docs/sweeps.md.");
  cmd->add_option("sweep", args->sweep,
                  "sweep YAML (e.g. scenarios/sweeps/paper_reproduction.yaml)")
      ->required()
      ->check(InputFile());
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--jobs", args->jobs, "runs at once (child processes)")
      ->capture_default_str()
      ->check(IntegerBetween(1, 256));
  cmd->add_option("--shard", args->shard,
                  "run only shard I of N (1-based; run k belongs to shard k mod N + 1)");
  cmd->add_flag("--resume", args->resume,
                "continue a sweep in --out: skip the runs that already have a row in sweep.csv");
  cmd->add_flag("--force", args->force,
                "replace a non-empty --out (without --resume: the earlier folder is deleted when "
                "this sweep completes)");
  cmd->add_option("--merge", args->merge,
                  "merge the sweep.csv of these shard folders into --out (runs nothing)")
      ->expected(1, -1);
  cmd->add_option("--baseline", args->baseline,
                  "compare with this baseline CSV (default: the sweep file's regression.baseline); "
                  "exit code 3 when worse");
  cmd->add_flag("--update-baseline", args->update_baseline,
                "write the baseline CSV from this sweep (on purpose)");
  cmd->add_option("--runner", args->runner, "executable for the runs (default: this armsight)")
      ->group("");
  cmd->add_flag("--list", args->list,
                "print one self-contained `armsight run` command per run (of --shard) and run "
                "nothing: for GNU parallel, "
                "a Slurm array or Snakemake; --jobs sets their LP_NUM_THREADS (cores / jobs)");
  cmd->add_flag("--collect", args->collect,
                "build --out/sweep.csv and the report from the run folders the --list commands "
                "filled (runs nothing)");
  cmd->callback([args] {
    const harness::SweepSpec spec = harness::LoadSweep(args->sweep);
    harness::Shard shard;
    if (!args->shard.empty()) shard = harness::ParseShard(args->shard);
    const bool sharded = shard.count > 1;
    harness::SweepTable table;
    const std::string csv = (std::filesystem::path(args->out) / "sweep.csv").string();
    if (args->list && args->collect)
      throw std::runtime_error("--list and --collect: give one of them");
    if ((args->list || args->collect) && (args->resume || !args->merge.empty())) {
      throw std::runtime_error(std::string(args->list ? "--list" : "--collect") +
                               " runs nothing: it takes no --resume or --merge");
    }
    if (args->list) {
      const std::string runner = args->runner.empty() ? SelfExe() : args->runner;
      for (const auto& line : harness::SweepCommands(spec, runner, args->out, shard,
                                                     harness::RenderThreadsPerRun(args->jobs))) {
        std::printf("%s\n", line.c_str());
      }
      return;
    }
    if (args->collect) {
      const harness::CollectResult r = harness::CollectSweep(spec, args->out);
      std::printf("collected %zu of %zu runs (%d failed) into %s\n", r.table.rows.size(),
                  r.table.rows.size() + r.missing.size(), r.failed, csv.c_str());
      if (!r.missing.empty()) {
        std::fprintf(stderr,
                     "armsight sweep: warning: %zu run(s) have no folder in %s/runs, e.g. %s\n",
                     r.missing.size(), args->out.c_str(), r.missing.front().c_str());
      }
      table = r.table;
    } else if (!args->merge.empty()) {
      if (sharded || args->resume)
        throw std::runtime_error("--merge runs nothing: it takes no --shard or --resume");
      if (!args->force && !harness::IsMissingOrEmpty(args->out)) {
        const long files = harness::CountFiles(args->out);
        throw std::runtime_error("--out '" + args->out + "' is not empty (it holds " +
                                 std::to_string(files) + (files == 1 ? " file" : " files") +
                                 "); pass --force to merge into it");
      }
      std::vector<std::string> missing;
      table = harness::MergeSweeps(spec, args->merge, args->out, &missing);
      std::printf("merged %zu folder(s): %zu of %zu runs into %s\n", args->merge.size(),
                  table.rows.size(), table.rows.size() + missing.size(), csv.c_str());
      if (!missing.empty()) {
        std::fprintf(stderr, "armsight sweep: warning: %zu run(s) in no shard, e.g. %s\n",
                     missing.size(), missing.front().c_str());
      }
    } else {
      harness::SweepOptions options;
      options.out_dir = args->out;
      options.runner = args->runner.empty() ? SelfExe() : args->runner;
      options.jobs = args->jobs;
      options.shard = shard;
      options.resume = args->resume;
      options.force = args->force;
      ProgressLine line;
      harness::SweepProgress last;
      options.progress = [&](const harness::SweepProgress& p) {
        last = p;
        line.Show(SweepProgressText(spec.name, p, line.ElapsedSeconds()));
      };
      const harness::SweepOutcome r = harness::RunSweep(spec, options);
      last.running = 0;
      line.Show(SweepProgressText(spec.name, last, line.ElapsedSeconds()), true);
      for (const auto& n : r.notes)
        std::fprintf(stderr, "armsight sweep: warning: %s\n", n.c_str());
      if (r.interrupted) {
        std::fprintf(stderr,
                     "armsight sweep: interrupted: %d of %d runs have a row in %s; run the same "
                     "command with --resume "
                     "to continue\n",
                     r.skipped + r.ok + r.failed, r.shard_runs, r.csv_path.c_str());
        throw CLI::RuntimeError(130);
      }
      std::printf("sweep %s%s: %d runs (%d ok, %d failed, %d already done) in %s\n",
                  spec.name.c_str(), sharded ? (" shard " + args->shard).c_str() : "", r.shard_runs,
                  r.ok, r.failed, r.skipped, r.csv_path.c_str());
      if (r.failed > 0) {
        std::fprintf(
            stderr,
            "armsight sweep: warning: %d run(s) failed, e.g. %s (log: %s/runs/%s/log.txt)\n",
            r.failed, r.failed_ids.front().c_str(), args->out.c_str(),
            r.failed_ids.front().c_str());
      }
      if (r.degraded > 0) {
        std::fprintf(stderr,
                     "armsight sweep: warning: %d run(s) degraded (status \"degraded\"), e.g. %s "
                     "(log: %s/runs/%s/log.txt)\n",
                     r.degraded, r.degraded_ids.front().c_str(), args->out.c_str(),
                     r.degraded_ids.front().c_str());
      }
      table = harness::ReadCsv(csv);
    }
    harness::WriteSweepReport(spec, table, args->out);
    std::printf("report: %s/report.md\n", args->out.c_str());

    // The regression check against the stored baseline.
    harness::RegressionSpec reg = spec.regression.value_or(harness::RegressionSpec{});
    if (!args->baseline.empty()) reg.baseline = args->baseline;
    if (args->update_baseline) {
      if (reg.baseline.empty())
        throw std::runtime_error(
            "--update-baseline: give --baseline FILE or regression.baseline in the sweep file");
      if (sharded)
        throw std::runtime_error(
            "--update-baseline: a shard is not a whole sweep; merge the shards first");
      const auto parent = std::filesystem::path(reg.baseline).parent_path();
      if (!parent.empty()) std::filesystem::create_directories(parent);
      harness::WriteCsvAtomic(reg.baseline, table);
      std::printf("baseline written: %s (%zu runs)\n", reg.baseline.c_str(), table.rows.size());
      return;
    }
    if (reg.baseline.empty()) return;
    if (sharded) {
      std::fprintf(
          stderr,
          "armsight sweep: regression check skipped for a shard; run it on the merged sweep\n");
      return;
    }
    if (!std::filesystem::exists(reg.baseline)) {
      throw std::runtime_error("baseline not found: " + reg.baseline +
                               " (write it on purpose with --update-baseline)");
    }
    const harness::RegressionResult result =
        harness::CompareToBaseline(table, harness::ReadCsv(reg.baseline), reg);
    std::printf("regression check against %s:\n%s", reg.baseline.c_str(), result.Table().c_str());
    if (!result.passed()) throw CLI::RuntimeError(3);
  });
}

}  // namespace armsight::cli
