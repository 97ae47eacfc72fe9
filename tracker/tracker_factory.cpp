#include "tracker/tracker_factory.hpp"

#include "config/check.hpp"
#include "tracker/articulated_tracker.hpp"

#include <stdexcept>

namespace armsight::tracker {

const std::vector<std::string>& TrackerMethods() {
  static const std::vector<std::string> names = {"articulated", "paper"};
  return names;
}

void TrackerConfig::ValidateOrThrow() const {
  if (method == "articulated") return articulated.ValidateOrThrow();
  if (method == "paper") return paper.ValidateOrThrow();
  config::Check().Fail("method", config::OneOf(TrackerMethods()), "'" + method + "'");
}

std::unique_ptr<Tracker> MakeTracker(const RobotModel& robot, const TrackerConfig& config) {
  config.ValidateOrThrow();
  if (config.method == "paper") return std::make_unique<PaperIcpTracker>(robot, config.paper);
  return std::make_unique<ArticulatedTracker>(robot, config.articulated);
}

}  // namespace armsight::tracker
