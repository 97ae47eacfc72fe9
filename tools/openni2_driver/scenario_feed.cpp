#include "openni2_driver/scenario_feed.hpp"

namespace armsight::openni2_driver {

ScenarioFeed::ScenarioFeed(std::shared_ptr<const harness::Scenario> scenario, int camera)
    : scenario_(std::move(scenario)), camera_(camera),
      source_(std::make_unique<harness::SimFrameSource>(*scenario_, std::vector<int>{camera})) {}

std::string ScenarioFeed::UriOf(const harness::Scenario& s, int camera) {
  return "armsight-sim://" + s.file + "#" + s.cameras.at(static_cast<size_t>(camera)).name;
}

std::optional<tracker::DepthFrame> ScenarioFeed::Next() {
  std::optional<tracker::FrameSet> set = source_->Next();
  if (!set) return std::nullopt;
  return std::move(set->frames.front());
}

}  // namespace armsight::openni2_driver
