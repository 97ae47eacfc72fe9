#pragma once
/// @file A scenario's `servo:` and `safety:` sections (control/servo_config.hpp,
/// control/safety_config.hpp; docs/servo.md, docs/safety.md) read into the control library's
/// plain config structs. Errors name the file, line and key.

#include "config/yaml_reader.hpp"
#include "control/safety_config.hpp"
#include "control/servo_config.hpp"
#include "robots/robot_model.hpp"

#include <optional>

namespace armsight::harness {

/// `servo:` (absent: nullopt, the trajectory is played open loop as always). `robot` is the
/// tracker's model (joint count, TCP link names).
std::optional<control::ServoConfig> ServoFromYaml(const YAML::Node& node,
                                                  const config::YamlReader& reader,
                                                  const RobotModel& robot);

/// `safety:` (absent: disabled).
control::SafetyConfig SafetyFromYaml(const YAML::Node& node, const config::YamlReader& reader);

}  // namespace armsight::harness
