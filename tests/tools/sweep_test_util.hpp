// What the sweep tests share (sweep_test.cpp, sweep_faults_test.cpp): a small sweep over the stub
// runner (armsight-stub-run), its options, and a row count.
#pragma once

#include "harness/sweep/runner.hpp"
#include "test_util.hpp"

#include <algorithm>
#include <sstream>
#include <string>

namespace armsight::sweep_test {

inline std::string Stub() { return test::BinDir() + "/armsight-stub-run"; }

inline const char* const kSweep = R"(name: test_sweep
base: base.yaml
set: {timing.mode: lockstep, stub.sleep_ms: SLEEP}
axes:
  - name: speed
    key: trajectory.segments.1.peak_speed_deg_s
    values: [0, 5, 30]
  - name: sensor
    values:
      sl: {rig: rigs/paper_2xr200.yaml}
      tof: {rig: rigs/tof_2x.yaml, tracker.method: articulated}
repetitions: 2
curves:
  - {x: speed, y: joint_rms_deg_mean, group: [sensor], x_scale: symlog}
  - {name: tcp, x: sensor, y: tcp_rms_mm}
)";

/// Writes base.yaml (seed 7) and sweep.yaml into `dir`; returns the sweep file's path.
inline std::string WriteSweep(const test::TempDir& dir, int sleep_ms = 20,
                              const std::string& extra = "") {
  test::WriteText(dir / "base.yaml", "name: base\nseed: 7\n");
  std::string text = kSweep;
  text.replace(text.find("SLEEP"), 5, std::to_string(sleep_ms));
  test::WriteText(dir / "sweep.yaml", text + extra);
  return dir / "sweep.yaml";
}

inline harness::SweepOptions Options(const std::string& out, int jobs = 2) {
  harness::SweepOptions o;
  o.out_dir = out;
  o.runner = Stub();
  o.jobs = jobs;
  return o;
}

/// `err` without the sweep's progress lines ("sweep test_sweep: run 3/12 done, ...").
inline std::string WithoutProgress(const std::string& err) {
  std::string out, line;
  std::istringstream s(err);
  while (std::getline(s, line)) {
    if (line.rfind("sweep test_sweep: run ", 0) != 0) out += line + "\n";
  }
  return out;
}

inline int DataRows(const std::string& csv) {
  const std::string text = test::ReadText(csv);
  return text.empty() ? 0 : static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 1;
}

}  // namespace armsight::sweep_test
