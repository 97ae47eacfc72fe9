// A stand-in for `armsight run` in the sweep engine's tests: the same command line
// (`run SCENARIO --out DIR [--set key=value ...] [--quiet]`), a short sleep, and a deterministic
// summary.json computed from the --set values. Keys under `stub.` steer it and are not hashed:
//   stub.sleep_ms=N   sleep N ms (default 50)
//   stub.fail=CODE    print an error on stderr and exit with CODE
//   stub.degraded=1   write the summary, then exit with 4 (armsight run: a degraded result)
// joint_rms_deg grows with any `*peak_speed_deg_s` value (0.2 + 0.01·speed) plus a hash-based
// offset, so curves have a shape.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <thread>

int main(int argc, char** argv) {
  if (argc < 3 || std::string(argv[1]) != "run") {
    std::fprintf(
        stderr,
        "usage: armsight-stub-run run SCENARIO --out DIR [--set key=value ...] [--quiet]\n");
    return 1;
  }
  std::string out;
  std::map<std::string, std::string> sets;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--set" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const size_t eq = kv.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "--set: expected key=value, got '%s'\n", kv.c_str());
        return 1;
      }
      sets[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else if (a != "--quiet") {
      std::fprintf(stderr, "unknown argument '%s'\n", a.c_str());
      return 1;
    }
  }
  if (out.empty()) {
    std::fprintf(stderr, "--out is required\n");
    return 1;
  }
  const int sleep_ms = sets.count("stub.sleep_ms") ? std::atoi(sets["stub.sleep_ms"].c_str()) : 50;
  std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));
  if (sets.count("stub.fail")) {
    std::fprintf(stderr, "stub: failing on purpose\n");
    return std::atoi(sets["stub.fail"].c_str());
  }
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the non-stub sets
  double speed = 0;
  for (const auto& [k, v] : sets) {
    if (k.rfind("stub.", 0) == 0) continue;
    for (char c : k + "=" + v + "\n") h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    if (k.size() >= 16 && k.compare(k.size() - 16, 16, "peak_speed_deg_s") == 0)
      speed = std::atof(v.c_str());
  }
  std::mt19937_64 rng(h);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  std::filesystem::create_directories(out);
  std::ofstream f(out + "/summary.json");
  char buf[256];
  f << "{\"frames\": 100, \"frames_tracked\": " << 100 - static_cast<int>(h % 3)
    << ", \"frames_dropped\": " << h % 3;
  f << ", \"joint_rms_deg\": [";
  for (int j = 0; j < 6; ++j) {
    std::snprintf(buf, sizeof(buf), "%s%.6f", j ? ", " : "", 0.2 + 0.01 * speed + u(rng));
    f << buf;
  }
  f << "], \"joint_max_deg\": [";
  for (int j = 0; j < 6; ++j) {
    std::snprintf(buf, sizeof(buf), "%s%.6f", j ? ", " : "", 0.5 + 0.03 * speed + u(rng));
    f << buf;
  }
  std::snprintf(buf, sizeof(buf),
                "], \"tcp_rms_mm\": %.6f, \"tcp_max_mm\": %.6f, \"tracker_ms_median\": %.6f, "
                "\"tracker_ms_p95\": %.6f, "
                "\"lost_events\": 0, \"mode\": \"stub\"}\n",
                1.0 + 0.05 * speed + u(rng), 3.0 + u(rng), 10 + u(rng), 12 + u(rng));
  f << buf;
  std::printf("stub run: wrote %s/summary.json\n", out.c_str());
  if (!f) return 1;
  return sets.count("stub.degraded") ? 4 : 0;
}
