#pragma once
/// @file A run owns its `--out` (docs/architecture.md, "Output folders"): it writes into a fresh
/// sibling `<out>.partial-<pid>` and renames it onto `<out>` when complete, so `<out>` is either
/// the earlier result, untouched, or the whole new one, never a mix.
///  - A non-empty `<out>` is refused unless `force`; with `force` it is replaced only when the
///    new run completes (the old one renamed away, the new one renamed in, the old one deleted).
///  - A run that fails keeps what it wrote in `<out>.failed/` (an earlier one replaced), with a
///    file `FAILED` holding the error; `<out>` is left as it was. One that fails before writing
///    anything (a source that cannot be opened) leaves nothing.
///  - A run killed outright (SIGKILL, power) leaves `<out>.partial-<pid>/`, removed by the next
///    run into the same `<out>` once that process is gone.
/// And `SafeJoin`: every writer that makes a file or folder from a name (a camera, a link, a
/// curve) goes through it, so a name can never write outside its folder.

#include <filesystem>
#include <string>

namespace armsight::harness {

class OutputDir {
 public:
  /// Checks `out` and creates the partial folder. Throws std::runtime_error: `out` is a file;
  /// "--out 'X' is not empty (it holds N files); pass --force to replace it"; the partial
  /// folder cannot be made (an unwritable parent).
  OutputDir(const std::string& out, bool force);
  /// Neither committed nor failed: as Fail("the run did not finish").
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Where the run writes (the partial folder).
  const std::filesystem::path& path() const { return partial_; }
  std::string str() const { return partial_.string(); }
  /// `<out>` as the user gave it.
  const std::string& final_path() const { return out_given_; }
  /// `<out>.failed`.
  std::string failed_path() const { return out_.string() + ".failed"; }

  /// Renames the partial folder onto `<out>` (replacing an earlier one, and removing an earlier
  /// `<out>.failed`). Throws std::runtime_error when a rename fails.
  void Commit();
  /// Keeps the partial folder as `<out>.failed` with FAILED = `error` (an empty one is just
  /// removed). Never throws.
  void Fail(const std::string& error) noexcept;

 private:
  std::string out_given_;
  std::filesystem::path out_;      // normalised, no trailing separator
  std::filesystem::path partial_;  // <out>.partial-<pid>
  bool done_ = false;
};

/// Files (not folders) under `dir`, recursively; 0 for a missing folder.
long CountFiles(const std::filesystem::path& dir);

/// True when `dir` is missing or an empty folder.
bool IsMissingOrEmpty(const std::filesystem::path& dir);

/// `dir / name` where `name` is one safe path component (config::IsSafeName: letters, digits,
/// '_', '-', '.'); else throws std::invalid_argument("<what>: expected a name of ..., got '../x'").
std::filesystem::path SafeJoin(const std::filesystem::path& dir, const std::string& name,
                               const std::string& what);

}  // namespace armsight::harness
