#pragma once
// The simulated OpenNI2 device's environment for a test. ctest runs every test in its own
// process, and the driver reads ARMSIGHT_SIM_* when OpenNI2 initialises, so each test sets its
// environment first (Use...) and then opens OpenNI2.

#include "harness/scenario/scenario.hpp"
#include "openni2_driver/depth_mm.hpp"
#include "test_util.hpp"

#include <cstdlib>
#include <string>

namespace armsight::test {

/// The short scenario of these tests: the paper's two R200s (60 Hz), 0.1 s = 7 frames.
inline std::string SimScenario() { return SourceDir() + "/scenarios/paper_2xr200.yaml"; }
inline const char* kSimSet = "duration_s=0.1";
constexpr long kSimFrames = 7;

inline void UseSimDevice(const char* fail_after = nullptr, const char* pixel_format = nullptr) {
  ::setenv("ARMSIGHT_SIM_SCENARIO", SimScenario().c_str(), 1);
  ::setenv("ARMSIGHT_SIM_SET", kSimSet, 1);
  ::unsetenv("ARMSIGHT_SIM_DIR");
  if (fail_after)
    ::setenv("ARMSIGHT_SIM_FAIL_AFTER", fail_after, 1);
  else
    ::unsetenv("ARMSIGHT_SIM_FAIL_AFTER");
  if (pixel_format)
    ::setenv("ARMSIGHT_SIM_PIXEL_FORMAT", pixel_format, 1);
  else
    ::unsetenv("ARMSIGHT_SIM_PIXEL_FORMAT");
}

inline void UseNoSimDevice() {
  for (const char* v : {"ARMSIGHT_SIM_SCENARIO", "ARMSIGHT_SIM_SET", "ARMSIGHT_SIM_DIR",
                        "ARMSIGHT_SIM_FAIL_AFTER", "ARMSIGHT_SIM_PIXEL_FORMAT"}) {
    ::unsetenv(v);
  }
}

inline harness::Scenario LoadSimScenario() {
  return harness::LoadScenario(SimScenario(), {kSimSet});
}

/// The device URI of a scenario camera.
inline std::string SimUri(const std::string& camera) {
  return "armsight-sim://" + SimScenario() + "#" + camera;
}

/// Shell prefix for a child process (armsight record) with the same environment.
inline std::string SimEnvPrefix() {
  return "ARMSIGHT_SIM_SCENARIO='" + SimScenario() + "' ARMSIGHT_SIM_SET='" + kSimSet + "' ";
}

}  // namespace armsight::test
