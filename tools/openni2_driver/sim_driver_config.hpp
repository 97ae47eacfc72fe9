#pragma once
/// @file The simulated OpenNI2 device's configuration, read from the environment when OpenNI2
/// initialises the driver (libArmsightSim.so.0; docs/openni2.md):
///
///   ARMSIGHT_SIM_SCENARIO=path.yaml   serve a scenario: one device per camera, frame k of camera i
///                                     exactly what `armsight run` tracks (in 1 mm steps)
///   ARMSIGHT_SIM_SET='k=v;k=v'        overrides of the scenario's keys, as `run --set k=v`
///   ARMSIGHT_SIM_DIR=path             serve a folder written by `armsight render` instead
///                                     (<dir>/<camera>/depth_NNNNNN.png, camera_info.yaml,
///                                     <dir>/cameras.yaml); ignored when a scenario is given
///   ARMSIGHT_SIM_FAIL_AFTER=N         every device stops delivering after N frames (tests)
///   ARMSIGHT_SIM_PIXEL_FORMAT=F       the depth stream's unit: depth_1_mm (default), depth_100_um
///                                     (as some PrimeSense modes; 0 beyond 6.55 m), or shift
///                                     (claims PIXEL_FORMAT_SHIFT_9_2: tests of a reader's
///                                     unknown-unit error)
///
/// Relative paths are resolved against $PWD (OpenNI2 changes the working directory while it loads
/// drivers); give absolute paths where $PWD is not the program's directory (tools/openni2-env.sh
/// does). Device URIs carry the absolute path.
///
/// Neither variable set: the driver offers no device (OpenNI2 lists the other drivers' devices).

#include <string>
#include <vector>

namespace armsight::openni2_driver {

struct SimDriverConfig {
  std::string scenario;                ///< ARMSIGHT_SIM_SCENARIO; "" = none
  std::vector<std::string> overrides;  ///< ARMSIGHT_SIM_SET split at ';'
  std::string dir;                     ///< ARMSIGHT_SIM_DIR; "" = none
  long fail_after = -1;                ///< ARMSIGHT_SIM_FAIL_AFTER; -1 = never
  bool shift_format = false;           ///< ARMSIGHT_SIM_PIXEL_FORMAT=shift
  bool format_100um = false;           ///< ARMSIGHT_SIM_PIXEL_FORMAT=depth_100_um
};

/// Reads the variables above. Throws std::invalid_argument naming the variable for a malformed
/// value (ARMSIGHT_SIM_FAIL_AFTER not a non-negative integer, an unknown pixel format).
SimDriverConfig ConfigFromEnvironment();

}  // namespace armsight::openni2_driver
