#pragma once
/// @file Choosing a tracker by name: a scenario's `tracker.method` ("paper" or "articulated")
/// with the settings of each method in one struct, so a run can switch methods without
/// touching anything else.

#include "robots/robot_model.hpp"
#include "tracker/articulated_config.hpp"
#include "tracker/paper_icp_tracker.hpp"
#include "tracker/tracker.hpp"

#include <memory>
#include <string>
#include <vector>

namespace armsight::tracker {

/// Every method's settings; only the selected one is used.
struct TrackerConfig {
  std::string method = "articulated";  ///< one of TrackerMethods()
  ArticulatedConfig articulated;
  PaperIcpConfig paper;
  /// Throws config::ConfigError (a std::invalid_argument) for an unknown method (listing the
  /// valid ones) or a bad setting of the selected method ("articulated.max_step_deg: expected > 0,
  /// got -1").
  void ValidateOrThrow() const;
};

/// The names MakeTracker accepts: {"articulated", "paper"}.
const std::vector<std::string>& TrackerMethods();

/// Builds the tracker `config.method` for `robot` (link models are sampled here: about a second).
/// Throws std::invalid_argument as TrackerConfig::ValidateOrThrow does.
std::unique_ptr<Tracker> MakeTracker(const RobotModel& robot, const TrackerConfig& config);

}  // namespace armsight::tracker
