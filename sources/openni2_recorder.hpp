#pragma once
/// @file Recording OpenNI2 devices' depth streams into `.oni` files with OpenNI2's own
/// openni::Recorder (lossless), as `armsight record` does.
///
/// One device: `out`. Several (`any`): one file per device, `<out stem>/<camera>.oni` beside
/// `out` (so that `oni:` names each camera as the rig does: by the file's stem), because OpenNI2's
/// OniFile player opens only the first depth stream of a file (its PlayerDevice::createStream
/// takes the first source of the sensor type), so a second depth stream in one file could not be
/// played back.
///
/// One device per process: OpenNI2 2.2's lossless depth compressor
/// (XnStreamCompressDepth16ZWithEmbTable, run on each Recorder's own thread) keeps its value
/// table in a function-static array, so two Recorders of one process that compress at the same
/// moment corrupt each other's frames (and a corrupt file can crash the player that reads it).
/// RecordOni therefore records one device; PlanRecording says what a recording of several writes,
/// and `armsight record` runs one RecordOni process per device (docs/openni2.md).
///
/// Every frame the reader takes is recorded; with speed 0 (`--speed max`) the devices that
/// support a playback speed (the simulated device) run in OpenNI2's manual mode, one frame per
/// wait, so every frame they make ends up in the file.

#include <functional>
#include <string>
#include <vector>

namespace armsight::sources {

struct RecordOptions {
  std::string device;  ///< as after `openni2:`: "" first, "any" all, or a device URI
  std::string out;     ///< .oni file
  /// Frame sets to record; 0 = as many as the devices say their streams have (the simulated
  /// device), else until they stop delivering for timeout_s.
  long frames = 0;
  double speed = 1.0;    ///< devices with a playback speed: 1 real time, 0 every frame, fastest
  double timeout_s = 5;  ///< no frame for this long: the devices stopped (the end when frames = 0)
};

struct RecordSummary {
  long frames = 0;  ///< frame sets recorded (one frame per device each)
  std::vector<std::string> cameras;
  std::vector<std::string> files;  ///< one per camera
  double seconds = 0;              ///< wall time
};

/// One device of a recording: its URI, its camera name, and the file it is recorded into.
struct RecordTarget {
  std::string uri;
  std::string camera;
  std::string file;
};

/// The devices `options.device` selects, each opened once for its camera name, with its file
/// (one device: options.out; several: <out stem>/<camera>.oni). Throws std::runtime_error naming
/// the source (no device, an unknown URI, a device without a depth stream or in a mode that is
/// not depth) and std::invalid_argument for no output file or two devices of one camera name.
std::vector<RecordTarget> PlanRecording(const RecordOptions& options);

/// Records the one device `options.device` selects into options.out. Throws
/// std::invalid_argument when it selects several (see the file comment), std::runtime_error
/// naming the source or file otherwise. `progress(frames)` after each frame. With frames > 0, a
/// device that stops before is an error ("... no frame for N s ...").
RecordSummary RecordOni(const RecordOptions& options,
                        const std::function<void(long)>& progress = {});

}  // namespace armsight::sources
