#pragma once
/// @file A YAML document as JSON, for the resolved scenario summary.json records
/// (Scenario::resolved).

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace armsight::harness {

/// A YAML document as JSON: maps as objects (keys in their order), lists as arrays, and scalars
/// as the YAML 1.2 core schema reads them unquoted: null (`~`, `null`, empty), true/false,
/// integers, finite decimal numbers; anything else, and every quoted scalar, a string.
nlohmann::ordered_json YamlToJson(const YAML::Node& node);

}  // namespace armsight::harness
