#pragma once
/// @file A scenario's camera as a CameraFeed: a harness::SimFrameSource restricted to that camera,
/// so frame k is exactly the depth `armsight run` tracks for it (same seeds, same frame clock).

#include "harness/scenario/scenario.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "openni2_driver/camera_feed.hpp"

#include <memory>

namespace armsight::openni2_driver {

class ScenarioFeed : public CameraFeed {
 public:
  /// `scenario` is shared by the feeds of all its cameras (read only); `camera` indexes
  /// scenario->cameras.
  ScenarioFeed(std::shared_ptr<const harness::Scenario> scenario, int camera);
  const sources::SourceCamera& Camera() const override { return source_->Cameras().front(); }
  std::string Uri() const override { return UriOf(*scenario_, camera_); }
  /// armsight-sim://<scenario file>#<camera name>
  static std::string UriOf(const harness::Scenario& scenario, int camera);
  std::optional<tracker::DepthFrame> Next() override;

 private:
  std::shared_ptr<const harness::Scenario> scenario_;
  int camera_;
  std::unique_ptr<harness::SimFrameSource> source_;
};

}  // namespace armsight::openni2_driver
