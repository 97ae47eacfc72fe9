#pragma once
/// @file Recording OpenNI2 devices' depth streams into `.oni` files with OpenNI2's own
/// openni::Recorder (lossless), as `armsight record` does.
///
/// One device: `out`. Several (`any`): one file per device, `<out stem>/<camera>.oni` beside
/// `out` (so that `oni:` names each camera as the rig does: by the file's stem), because OpenNI2's OniFile player opens only the first depth stream of a file (its
/// PlayerDevice::createStream takes the first source of the sensor type), so a second depth
/// stream in one file could not be played back.
///
/// Every frame the reader takes is recorded; with speed 0 (`--speed max`) the devices that
/// support a playback speed (the simulated device) run in OpenNI2's manual mode, one frame per
/// wait, so every frame they make ends up in the file.

#include <functional>
#include <string>
#include <vector>

namespace armsight::tracker {

struct RecordOptions {
  std::string device;   ///< as after `openni2:`: "" first, "any" all, or a device URI
  std::string out;      ///< .oni file
  /// Frame sets to record; 0 = as many as the devices say their streams have (the simulated
  /// device), else until they stop delivering for timeout_s.
  long frames = 0;
  double speed = 1.0;   ///< devices with a playback speed: 1 real time, 0 every frame, fastest
  double timeout_s = 5; ///< no frame for this long: the devices stopped (the end when frames = 0)
};

struct RecordSummary {
  long frames = 0;                  ///< frame sets recorded (one frame per device each)
  std::vector<std::string> cameras;
  std::vector<std::string> files;   ///< one per camera
  double seconds = 0;               ///< wall time
};

/// Throws std::runtime_error naming the source or file. `progress(sets)` after each set.
/// With frames > 0, a device that stops before is an error ("... no frame for N s ...").
RecordSummary RecordOni(const RecordOptions& options, const std::function<void(long)>& progress = {});

}  // namespace armsight::tracker
