#include "harness/sweep/runner.hpp"

#include "harness/pipeline/host_info.hpp"
#include "harness/sweep/collect.hpp"

#include "harness/outputs/output_dir.hpp"
#include "harness/pipeline/run_health.hpp"
#include "harness/sweep/merge.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

volatile sig_atomic_t g_stop = 0;
void OnStopSignal(int) { g_stop = 1; }

/// Installs SIGINT/SIGTERM handlers for the sweep's lifetime (no SA_RESTART), restores the old
/// ones.
class StopSignals {
 public:
  StopSignals() {
    g_stop = 0;
    struct sigaction sa {};
    sa.sa_handler = OnStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

/// Starts `argv[0] argv[1..]` with stdout/stderr into `log`, stdin from /dev/null, in its own
/// process group (a terminal's Ctrl-C reaches only the sweep, which then stops the children),
/// killed when the sweep dies.
pid_t Spawn(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot write " + log + ": " + std::strerror(errno));
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(126);
    if (null_fd >= 0) ::dup2(null_fd, 0);
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(SIGINT, &dfl, nullptr);
    ::sigaction(SIGTERM, &dfl, nullptr);
    ::execv(argv[0], argv.data());
    const std::string msg =
        std::string("sweep: cannot start ") + argv[0] + ": " + std::strerror(errno) + "\n";
    (void)!::write(2, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(log_fd);
  if (null_fd >= 0) ::close(null_fd);
  if (pid < 0)
    throw std::runtime_error(std::string("cannot start a run: fork: ") + std::strerror(errno));
  return pid;
}

/// Appends one whole line, or nothing: a failed or short write (a full disk, a file size limit)
/// is cut back to the old length before the error is thrown.
void AppendLine(const std::string& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot append to " + path + ": " + std::strerror(errno));
  struct stat st {};
  const off_t old_size = ::fstat(fd, &st) == 0 ? st.st_size : -1;
  size_t off = 0;
  while (off < line.size()) {
    const ssize_t n = ::write(fd, line.data() + off, line.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      if (old_size >= 0) (void)!::ftruncate(fd, old_size);
      ::close(fd);
      throw std::runtime_error(
          "cannot append a row to " + path + ": " + std::strerror(err) +
          " (the sweep stopped; sweep.csv holds every finished run: free space and --resume)");
    }
    off += static_cast<size_t>(n);
  }
  if (::fdatasync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    if (old_size >= 0) (void)!::ftruncate(fd, old_size);
    ::close(fd);
    throw std::runtime_error("cannot append a row to " + path + ": " + std::strerror(err));
  }
  ::close(fd);
}

/// Removes what an earlier attempt left of run `id` in `runs`: the folder, its partial and
/// failed folders, its log.
void ClearRun(const fs::path& runs, const std::string& id) {
  std::error_code ec;
  fs::remove_all(runs / id, ec);
  fs::remove_all(runs / (id + ".failed"), ec);
  fs::remove(runs / (id + ".log"), ec);
  const std::string partial = id + ".partial-";
  for (fs::directory_iterator it(runs, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().rfind(partial, 0) == 0) fs::remove_all(it->path(), ec);
  }
}

/// After a run ended: its failed folder (if that is all there is) becomes runs/ID, and its log
/// moves to runs/ID/log.txt.
void SettleRun(const fs::path& runs, const std::string& id) {
  std::error_code ec;
  const fs::path dir = runs / id;
  if (!fs::exists(dir, ec) && fs::exists(runs / (id + ".failed"), ec))
    fs::rename(runs / (id + ".failed"), dir, ec);
  fs::create_directories(dir, ec);
  fs::rename(runs / (id + ".log"), dir / "log.txt", ec);
}

std::string StatusText(int wait_status) {
  if (WIFEXITED(wait_status)) {
    if (WEXITSTATUS(wait_status) == 0) return "ok";
    if (WEXITSTATUS(wait_status) == kDegradedExitCode) return "degraded";
    return "failed (exit " + std::to_string(WEXITSTATUS(wait_status)) + ")";
  }
  if (WIFSIGNALED(wait_status))
    return "failed (signal " + std::to_string(WTERMSIG(wait_status)) + ")";
  return "failed";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

namespace {

/// Makes `--out` ready: an earlier sweep there is continued (`resume`) or moved aside to be
/// replaced (`force`: the returned folder, deleted when this sweep completes); a non-empty
/// folder is refused otherwise. Also bounds the renderer threads of each run, so that N
/// parallel runs do not fight over the cores (llvmpipe starts a thread per core otherwise);
/// the user's own LP_NUM_THREADS wins.
fs::path PrepareOutDir(const SweepOptions& o) {
  fs::path replaced;
  if (!o.resume && !IsMissingOrEmpty(o.out_dir)) {
    if (!fs::is_directory(o.out_dir))
      throw std::runtime_error("--out '" + o.out_dir + "' is not a folder");
    if (!o.force) {
      const long files = CountFiles(o.out_dir);
      throw std::runtime_error(
          "--out '" + o.out_dir + "' is not empty (it holds " + std::to_string(files) +
          (files == 1 ? " file" : " files") +
          "); pass --resume to continue the sweep in it, or --force to replace it");
    }
    fs::path out = fs::path(o.out_dir).lexically_normal();
    if (out.filename().empty()) out = out.parent_path();
    replaced = out.string() + ".old-" + std::to_string(::getpid());
    fs::remove_all(replaced);
    fs::rename(out, replaced);
  }
  fs::create_directories(fs::path(o.out_dir) / "runs");
  fs::remove(fs::path(o.out_dir) / "report.md");  // written when the sweep completes, never stale
  if (const char* lp = std::getenv("LP_NUM_THREADS"); lp == nullptr || *lp == '\0') {
    ::setenv("LP_NUM_THREADS", std::to_string(RenderThreadsPerRun(o.jobs)).c_str(), 1);
  }
  return replaced;
}

/// The rows an earlier sweep left in `csv` (resume), put in grid order without duplicates or a
/// cut-short last line; their ids into `done`. An empty table when there is none.
SweepTable ReadEarlierRows(const SweepSpec& spec, const std::string& csv, SweepOutcome& outcome,
                           std::set<std::string>& done) {
  SweepTable table;
  if (!fs::exists(csv)) return table;
  const std::string text = ReadText(csv);
  if (!text.empty() && text.back() != '\n') {
    const long line = std::count(text.begin(), text.end(), '\n') + 1;
    outcome.notes.push_back(csv + ":" + std::to_string(line) +
                            ": a cut-short last line was dropped (a sweep killed while writing "
                            "it?); its run is redone");
  }
  table = ReadCsv(csv, /*drop_unterminated_last_line=*/true);
  if (!table.header.empty()) {
    CheckSweepHeader(spec, table, csv);
    table = SortInGridOrder(spec, table, csv);  // also drops duplicates and a cut-short last line
    WriteCsvAtomic(csv, table);
    for (size_t r = 0; r < table.rows.size(); ++r) done.insert(table.Cell(r, "id"));
  }
  return table;
}

/// sweep.csv as runs finish: one appended row each, or the whole file rewritten at once for the
/// first row (and for the first with summary columns, which fix the header).
class RowWriter {
 public:
  RowWriter(std::string csv, std::vector<std::string> fixed, SweepTable table)
      : csv_(std::move(csv)), fixed_(std::move(fixed)), table_(std::move(table)) {}

  void Write(const SweepRun& run, const std::string& status, const nlohmann::json& summary) {
    std::vector<std::string> summary_cols;
    if (table_.header.empty() || !HasSummaryColumns(table_, fixed_.size())) {
      summary_cols = SummaryColumns(summary);
    } else {
      summary_cols.assign(table_.header.begin() + static_cast<long>(fixed_.size()),
                          table_.header.end() - 1);
    }
    const std::vector<std::string> row = SweepRow(run, summary, summary_cols, status);
    if (table_.header.empty() ||
        (!HasSummaryColumns(table_, fixed_.size()) && !summary_cols.empty())) {
      SweepTable t = table_.header.empty() ? SweepTable{} : ReadCsv(csv_, true);
      if (table_.header.empty()) {
        t.header = fixed_;
        t.header.push_back("status");
      }
      t = WithSummaryColumns(t, fixed_.size(), summary_cols);
      t.rows.push_back(row);
      WriteCsvAtomic(csv_, t);
      table_.header = t.header;
    } else {
      AppendLine(csv_, CsvLine(row));
    }
  }

 private:
  const std::string csv_;
  const std::vector<std::string> fixed_;
  SweepTable table_;  // its header as written so far
};

/// The runs as child processes, at most `jobs` at once: started, reaped as they end (each one's
/// row written and counted), reported, and killed when the sweep is interrupted or fails.
class RunPool {
 public:
  RunPool(const SweepSpec& spec, const SweepOptions& o, const std::vector<const SweepRun*>& todo,
          RowWriter& rows, SweepOutcome& outcome)
      : spec_(spec), o_(o), todo_(todo), rows_(rows), outcome_(outcome),
        runs_(fs::path(o.out_dir) / "runs") {}

  /// Runs every run to the end, or until a stop signal (g_stop).
  void RunAll() {
    Report(true);
    while (true) {
      while (!g_stop && running_.size() < static_cast<size_t>(o_.jobs) && next_ < todo_.size())
        Launch(*todo_[next_++]);
      if (running_.empty() || g_stop) break;
      if (!ReapFinished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        Report(false);
      }
    }
  }

  void KillAll() {
    for (const auto& [pid, r] : running_) ::kill(-pid, SIGTERM), ::kill(pid, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (!running_.empty()) {
      for (auto it = running_.begin(); it != running_.end();) {
        int st = 0;
        it = ::waitpid(it->first, &st, WNOHANG) == it->first ? running_.erase(it) : std::next(it);
      }
      if (running_.empty()) break;
      if (std::chrono::steady_clock::now() > deadline) {
        for (const auto& [pid, r] : running_) ::kill(-pid, SIGKILL), ::kill(pid, SIGKILL);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

 private:
  struct Running {
    const SweepRun* run;
    std::chrono::steady_clock::time_point start;
  };

  void Launch(const SweepRun& run) {
    ClearRun(runs_, run.id);
    running_[Spawn(RunArguments(spec_, run, o_.runner, o_.out_dir),
                   (runs_ / (run.id + ".log")).string())] = {&run,
                                                             std::chrono::steady_clock::now()};
    Report(true);
  }

  /// Reaps the runs that ended; false when none had.
  bool ReapFinished() {
    bool reaped = false;
    for (auto it = running_.begin(); it != running_.end();) {
      int st = 0;
      const pid_t r = ::waitpid(it->first, &st, WNOHANG);
      if (r != it->first) {
        ++it;
        continue;
      }
      reaped = true;
      const SweepRun& run = *it->second.run;
      run_seconds_ +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.start)
              .count();
      ++runs_timed_;
      it = running_.erase(it);
      if (g_stop) break;  // interrupted: no row, a resume redoes it
      Finished(run, st);
      Report(true);
    }
    return reaped;
  }

  /// A run that ended with `wait_status`: its folder settled, its row written, it counted.
  void Finished(const SweepRun& run, int wait_status) {
    SettleRun(runs_, run.id);
    std::string status = StatusText(wait_status);
    nlohmann::json summary;
    if (status == "ok" || status == "degraded") {
      std::ifstream in(runs_ / run.id / "summary.json");
      try {
        summary = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception&) {
        status = in ? "failed (bad summary.json)" : "failed (no summary.json)";
      }
    }
    rows_.Write(run, status, summary);
    if (status == "ok" || status == "degraded") {
      ++outcome_.ok;
      outcome_.degraded += status == "degraded";
      if (status == "degraded") outcome_.degraded_ids.push_back(run.id);
    } else {
      ++outcome_.failed;
      ++failed_now_;
      outcome_.failed_ids.push_back(run.id);
    }
  }

  /// The progress callback, at most once a second unless `force`.
  void Report(bool force) {
    if (!o_.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_report_ < std::chrono::seconds(1)) return;
    last_report_ = now;
    SweepProgress p;
    p.total = outcome_.shard_runs;
    p.done = outcome_.skipped + outcome_.ok + outcome_.failed;
    p.running = static_cast<int>(running_.size());
    p.failed = failed_now_;
    if (runs_timed_ > 0) {
      const double left =
          static_cast<double>(todo_.size() - next_) + 0.5 * static_cast<double>(running_.size());
      p.eta_s = run_seconds_ / runs_timed_ * left / o_.jobs;
    }
    o_.progress(p);
  }

  const SweepSpec& spec_;
  const SweepOptions& o_;
  const std::vector<const SweepRun*>& todo_;
  RowWriter& rows_;
  SweepOutcome& outcome_;
  const fs::path runs_;
  std::map<pid_t, Running> running_;
  size_t next_ = 0;
  int failed_now_ = 0;
  double run_seconds_ = 0;
  int runs_timed_ = 0;
  std::chrono::steady_clock::time_point last_report_ =
      std::chrono::steady_clock::now() - std::chrono::seconds(10);
};

}  // namespace

SweepOutcome RunSweep(const SweepSpec& spec, const SweepOptions& o) {
  if (o.jobs < 1)
    throw std::invalid_argument("--jobs: expected >= 1, got " + std::to_string(o.jobs));
  const std::vector<SweepRun> grid = ExpandGrid(spec);
  SweepOutcome outcome;
  outcome.grid_runs = static_cast<int>(grid.size());
  outcome.csv_path = (fs::path(o.out_dir) / "sweep.csv").string();
  const std::string& csv = outcome.csv_path;
  const std::vector<std::string> fixed = FixedColumns(spec);

  const fs::path replaced = PrepareOutDir(o);
  std::set<std::string> done;
  RowWriter rows(csv, fixed, ReadEarlierRows(spec, csv, outcome, done));
  std::vector<const SweepRun*> todo;
  for (const auto& run : grid) {
    if (!o.shard.Contains(run)) continue;
    ++outcome.shard_runs;
    if (done.count(run.id)) {
      ++outcome.skipped;
    } else {
      todo.push_back(&run);
    }
  }

  StopSignals signals;
  RunPool pool(spec, o, todo, rows, outcome);
  try {
    pool.RunAll();
  } catch (...) {
    pool.KillAll();
    throw;
  }
  if (g_stop) {
    pool.KillAll();
    outcome.interrupted = true;
    return outcome;
  }
  if (fs::exists(csv)) {
    WriteCsvAtomic(csv, SortInGridOrder(spec, ReadCsv(csv), csv));
  } else {
    SweepTable empty;
    empty.header = fixed;
    empty.header.push_back("status");
    WriteCsvAtomic(csv, empty);
  }
  if (!replaced.empty()) fs::remove_all(replaced);
  return outcome;
}

}  // namespace armsight::harness
