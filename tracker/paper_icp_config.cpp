/// @file PaperIcpConfig::ValidateOrThrow: the ranges of tracker/tracker_fields.cpp, named as the
/// scenario's `tracker.paper` section spells them.

#include "tracker/paper_icp_tracker.hpp"
#include "tracker/tracker_fields.hpp"

namespace armsight::tracker {

void PaperIcpConfig::ValidateOrThrow() const {
  const std::string prefix = "paper.";
  config::Validate(*this, PaperIcpFields(), prefix);
  back_projection.ValidateOrThrow(prefix);
  filter.ValidateOrThrow(prefix);
}

}  // namespace armsight::tracker
