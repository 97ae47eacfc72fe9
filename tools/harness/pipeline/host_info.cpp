#include "harness/pipeline/host_info.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace armsight::harness {

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string model;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  if (model.empty()) return "unknown";
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? model + " (" + std::to_string(cores) + (cores == 1 ? " core)" : " cores)")
                   : model;
}

std::string RenderThreads() {
  const char* v = std::getenv("LP_NUM_THREADS");
  return v && *v ? v : "auto";
}

int CoresPerRun() {
  int n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const char* lp = std::getenv("LP_NUM_THREADS"); lp != nullptr && *lp != '\0') {
    char* end = nullptr;
    const long v = std::strtol(lp, &end, 10);
    if (end != lp && *end == '\0') n = static_cast<int>(std::clamp(v, 1L, 256L));
  }
  return std::clamp(n, 1, 256);
}

int TrackerThreadsPerRun(int wanted) { return std::min(wanted, CoresPerRun()); }

int RenderThreadsPerRun(int jobs) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, jobs));
}

}  // namespace armsight::harness
