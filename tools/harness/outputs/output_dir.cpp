#include "harness/outputs/output_dir.hpp"

#include "config/safe_name.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

fs::path Normalised(const std::string& out) {
  if (out.empty()) throw std::runtime_error("--out: expected a folder, got ''");
  fs::path p = fs::path(out).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "x/" -> "x"
  if (p.empty() || p == "." || p == ".." || p == p.root_path())
    p = fs::absolute(p).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p == p.root_path())
    throw std::runtime_error("--out '" + out + "': cannot write into the root folder");
  return p;
}

bool ProcessAlive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

/// Removes `<out>.partial-<pid>` folders of processes that are gone.
void RemoveStalePartials(const fs::path& out) {
  std::error_code ec;
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const std::string prefix = out.filename().string() + ".partial-";
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9)
      continue;
    if (!ProcessAlive(std::stol(pid))) fs::remove_all(it->path(), ec);
  }
}

}  // namespace

long CountFiles(const fs::path& dir) {
  std::error_code ec;
  long n = 0;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_directory(ec)) ++n;
  }
  return n;
}

bool IsMissingOrEmpty(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return true;
  return fs::is_directory(dir, ec) && fs::is_empty(dir, ec);
}

OutputDir::OutputDir(const std::string& out, bool force) : out_given_(out), out_(Normalised(out)) {
  std::error_code ec;
  const auto st = fs::status(out_, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw std::runtime_error("--out '" + out + "' is not a folder");
  if (fs::is_directory(st) && !fs::is_empty(out_, ec) && !force) {
    const long files = CountFiles(out_);
    throw std::runtime_error("--out '" + out + "' is not empty (it holds " + std::to_string(files) +
                             (files == 1 ? " file" : " files") + "); pass --force to replace it");
  }
  const fs::path parent = out_.parent_path().empty() ? fs::path(".") : out_.parent_path();
  fs::create_directories(parent, ec);
  if (ec)
    throw std::runtime_error("--out '" + out + "': cannot create " + parent.string() + ": " +
                             ec.message());
  RemoveStalePartials(out_);
  partial_ = out_.string() + ".partial-" + std::to_string(::getpid());
  fs::remove_all(partial_, ec);
  if (!fs::create_directory(partial_, ec) || ec) {
    throw std::runtime_error("--out '" + out + "': cannot create " + partial_.string() + ": " +
                             (ec ? ec.message() : std::string("it exists")));
  }
}

OutputDir::~OutputDir() {
  if (!done_) Fail("the run did not finish");
}

void OutputDir::Commit() {
  if (done_) return;
  std::error_code ec;
  const fs::path old = out_.string() + ".old-" + std::to_string(::getpid());
  const bool had_old = fs::exists(out_, ec);
  if (had_old) {
    fs::remove_all(old, ec);
    fs::rename(out_, old, ec);
    if (ec)
      throw std::runtime_error("cannot replace " + out_given_ + ": rename to " + old.string() +
                               ": " + ec.message());
  }
  fs::rename(partial_, out_, ec);
  if (ec) {
    std::error_code ec2;
    if (had_old) fs::rename(old, out_, ec2);  // put the earlier result back
    throw std::runtime_error("cannot rename " + partial_.string() + " to " + out_given_ + ": " +
                             ec.message());
  }
  done_ = true;
  if (had_old) fs::remove_all(old, ec);
  fs::remove_all(failed_path(), ec);  // an earlier failure is no longer the latest word
}

void OutputDir::Fail(const std::string& error) noexcept {
  if (done_) return;
  done_ = true;
  try {
    std::error_code ec;
    if (fs::is_empty(partial_, ec)) {  // failed before writing anything: nothing to keep
      fs::remove(partial_, ec);
      return;
    }
    std::ofstream(partial_ / "FAILED") << error << "\n";
    fs::remove_all(failed_path(), ec);
    fs::rename(partial_, failed_path(), ec);
  } catch (...) {  // best effort: the partial folder stays as it is
  }
}

fs::path SafeJoin(const fs::path& dir, const std::string& name, const std::string& what) {
  if (!config::IsSafeName(name))
    throw std::invalid_argument(what + ": " + config::UnsafeNameMessage(name));
  return dir / name;
}

}  // namespace armsight::harness
