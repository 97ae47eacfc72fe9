#pragma once
/// @file Where and how a result was made: summary.json's `provenance` object (docs/architecture.md
/// "Outputs (contract)"). The one part of a lockstep summary.json that may differ between two
/// runs of the same scenario and seed (the command line holds the `--out` path, the host its name).

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace armsight::harness {

/// The project's version (CMake `project(armsight VERSION ...)`), "0.1.0".
std::string ArmsightVersion();
/// The commit the binary was built from (`git rev-parse HEAD`, "-dirty" appended when the
/// checkout had changes), or "unknown" outside a git checkout. Only the generated
/// build_info.cpp defines it (cmake/GitCommit.cmake).
std::string GitCommit();

/// Quotes `arg` for a POSIX shell (as it is when it holds only safe characters).
std::string ShellQuote(const std::string& arg);

/// Records the process's argv (main() calls it once); CommandLine() returns it as one string.
void SetCommandLine(int argc, const char* const* argv);
/// The recorded argv joined by spaces, each argument quoted for a POSIX shell where needed
/// (ShellQuote); "" when never set (a test calling the library directly).
std::string CommandLine();

/// The provenance keys every command shares: command_line, armsight_version, git_commit, host,
/// cpu, threads (llvmpipe's LP_NUM_THREADS, "auto" when unset; harness/pipeline/host_info.hpp).
nlohmann::ordered_json BaseProvenance();

}  // namespace armsight::harness
