#pragma once
/// @file The tracker settings as a scenario's `tracker:` section spells them (angles as *_deg):
/// key, member, unit and range of each (config/field.hpp), for reading (tracker/tracker_yaml.hpp)
/// and for the configs' ValidateOrThrow alike. The back-projection (and, for the paper tracker,
/// filter) settings sit in the same map as the tracker's own.

#include "config/field.hpp"
#include "tracker/articulated_config.hpp"
#include "tracker/paper_icp_tracker.hpp"

#include <vector>

namespace armsight::tracker {

const std::vector<config::Field<BackProjectionConfig>>& BackProjectionFields();
const std::vector<config::Field<CloudFilterConfig>>& CloudFilterFields();
/// Keyed refine_* in the tracker's map (refine_model, refine_voxel_m, ...).
const std::vector<config::Field<ModelRefinementConfig>>& ModelRefinementFields();
/// With the back-projection and refinement fields.
const std::vector<config::Field<ArticulatedConfig>>& ArticulatedFields();
/// With the back-projection and filter fields.
const std::vector<config::Field<PaperIcpConfig>>& PaperIcpFields();

}  // namespace armsight::tracker
