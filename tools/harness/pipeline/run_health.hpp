#pragma once
/// @file Whether a finished run's result can be trusted as a whole (docs/cli.md "Honest failure"):
/// what every camera saw, and whether the tracker ever held the robot. A run is `degraded`
/// when a camera never saw the robot (the simulator's labels: no pixel of a robot link with a
/// valid depth in any of its frames), a camera never delivered a valid depth pixel, the
/// tracker had no observation on every frame, or the track was lost in half of the frames or
/// more. Partial gaps (a camera without the robot in some frames, the track lost in 10 % of the
/// frames or more) are warnings only. summary.json gets `status` and `warnings`; the CLI
/// prints the warnings and exits with 4 when degraded.

#include "harness/pipeline/scoring.hpp"
#include "tracker/depth_frame.hpp"

#include <string>
#include <vector>

namespace armsight::harness {

/// The exit code of `armsight run` / `track` for a completed but degraded result.
constexpr int kDegradedExitCode = 4;

/// Per camera, over the frames the tracker ran on (dropped frames are not captured).
struct CameraCoverage {
  std::string camera;
  long frames = 0;
  long no_valid_pixel = 0;   ///< frames with no valid depth pixel at all
  long no_robot_pixel = 0;   ///< frames with no valid pixel on the robot (only when robot_known)
  bool robot_known = false;  ///< the source knows which pixels are the robot's (the simulator)
};

class CoverageCounter {
 public:
  /// Counts one tracked set; `robot_pixels`: per frame of the set, the valid pixels on the
  /// robot (empty: not known, as for recordings and cameras).
  void Add(const tracker::FrameSet& set, const std::vector<long>& robot_pixels = {});
  const std::vector<CameraCoverage>& cameras() const { return cameras_; }

 private:
  std::vector<CameraCoverage> cameras_;
};

struct RunHealth {
  std::string status = "ok";          ///< "ok" or "degraded"
  std::vector<std::string> warnings;  ///< one line each, naming the camera and the frame counts
  bool degraded() const { return status == "degraded"; }
};

RunHealth AssessRun(const std::vector<CameraCoverage>& cameras, const RunSummary& scores);

}  // namespace armsight::harness
