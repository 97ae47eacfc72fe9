#pragma once
/// @file The sensor parameters as a scenario spells them (`sensor: {structured_light: {...}}`,
/// `tof: {...}`): key, member, unit and range of each (config/field.hpp), for reading and for
/// ValidateOrThrow alike.

#include "config/field.hpp"
#include "sim/sensors/sensor_model.hpp"

#include <vector>

namespace armsight::sim {

const std::vector<config::Field<StructuredLightParams>>& StructuredLightFields();
const std::vector<config::Field<TofParams>>& TofFields();
/// `physical: {...}` (its emitter_position_m and tof_frequencies_mhz lists are read beside them).
const std::vector<config::Field<PhysicalParams>>& PhysicalFields();

}  // namespace armsight::sim
