#pragma once
/// @file Reading declared fields (config/field.hpp) from a YAML map, and validating what was read
/// with the messages naming the user's keys:
///
///   config::ReadFields(node, reader, "tracker.articulated", ArticulatedFields(), c);
///   config::ValidateAt(reader, node, "tracker", [&] { tracker_config.ValidateOrThrow(); });

#include "config/field.hpp"
#include "config/yaml_reader.hpp"

#include <string>
#include <vector>

namespace armsight::config {

/// Reads one field's value from `n` (kind, finiteness and range checked; x scale applied):
/// numbers, integers, flags and choices as a double.
double ReadValue(const YAML::Node& n, const YamlReader& reader, const std::string& path,
                 const FieldSpec& spec);
/// kText (one) and kTextList values.
std::vector<std::string> ReadTexts(const YAML::Node& n, const YamlReader& reader,
                                   const std::string& path, const FieldSpec& spec);

/// Sets the members of `c` whose keys `map` has; unknown keys (other than `extra_keys`, which
/// the caller reads) and missing required ones are errors.
template <typename C>
void ReadFields(const YAML::Node& map, const YamlReader& reader, const std::string& path,
                const std::vector<Field<C>>& fields, C& c,
                const std::vector<std::string>& extra_keys = {}) {
  std::vector<std::string> keys = Keys(fields);
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  reader.CheckKeys(map, path, keys);
  for (const Field<C>& f : fields) {
    const YAML::Node n = map[f.key];
    if (!n) {
      if (f.required) reader.Fail(map, path, "missing key '" + f.key + "'");
      continue;
    }
    const std::string key_path = path.empty() ? f.key : path + "." + f.key;
    if (f.kind == FieldKind::kText || f.kind == FieldKind::kTextList) {
      f.set_texts(c, ReadTexts(n, reader, key_path, f));
    } else {
      f.set(c, ReadValue(n, reader, key_path, f));
    }
  }
}

/// Runs `validate` (a ValidateOrThrow() of what was read from `section`); a ConfigError it
/// throws is rethrown naming the key below `key_path`, with its file and line
/// (YamlReader::Rethrow).
template <typename F>
void ValidateAt(const YamlReader& reader, const YAML::Node& section, const std::string& key_path,
                F&& validate, const std::string& strip = "") {
  try {
    validate();
  } catch (const ConfigError& e) { reader.Rethrow(e, section, key_path, strip); }
}

}  // namespace armsight::config
