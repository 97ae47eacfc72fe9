#include "tracker/tracker_factory.hpp"

#include "config/check.hpp"
#include "tracker/articulated_tracker.hpp"

#include <algorithm>
#include <stdexcept>

namespace armsight::tracker {

const std::vector<std::string>& TrackerMethods() {
  static const std::vector<std::string> names = {"articulated", "paper"};
  return names;
}

void TrackerConfig::ValidateOrThrow() const {
  const auto& methods = TrackerMethods();
  if (std::find(methods.begin(), methods.end(), method) == methods.end()) {
    config::Check().Fail("method", config::OneOf(methods), "'" + method + "'");
  }
  if (method == "articulated") articulated.ValidateOrThrow();
  if (method == "paper") paper.ValidateOrThrow();
}

std::unique_ptr<Tracker> MakeTracker(const RobotModel& robot, const TrackerConfig& config) {
  config.ValidateOrThrow();
  if (config.method == "paper") return std::make_unique<PaperIcpTracker>(robot, config.paper);
  return std::make_unique<ArticulatedTracker>(robot, config.articulated);
}

}  // namespace armsight::tracker
