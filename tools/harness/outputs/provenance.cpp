#include "harness/outputs/provenance.hpp"

#include "harness/pipeline/host_info.hpp"

namespace armsight::harness {
namespace {

std::vector<std::string>& Argv() {
  static std::vector<std::string> argv;
  return argv;
}

}  // namespace

void SetCommandLine(int argc, const char* const* argv) { Argv().assign(argv, argv + argc); }

std::string ShellQuote(const std::string& arg) {
  const bool safe = !arg.empty() && arg.find_first_not_of(
                                        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=./:,@%") == std::string::npos;
  if (safe) return arg;
  std::string q = "'";
  for (const char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string CommandLine() {
  std::string line;
  for (const std::string& a : Argv()) line += (line.empty() ? "" : " ") + ShellQuote(a);
  return line;
}

nlohmann::ordered_json BaseProvenance() {
  nlohmann::ordered_json p;
  p["command_line"] = CommandLine();
  p["armsight_version"] = ArmsightVersion();
  p["git_commit"] = GitCommit();
  p["host"] = HostName();
  p["cpu"] = CpuModel();
  p["threads"] = RenderThreads();
  return p;
}

}  // namespace armsight::harness
