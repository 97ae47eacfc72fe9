#pragma once
/// @file The error every ValidateOrThrow() throws: which field, what was expected, what it got.
/// The field is named as the user writes it (the YAML key within its section, in the YAML's
/// units: "articulated.max_step_deg"), so that the YAML reader only has to add the file, line
/// and the section's path (YamlReader::Rethrow).

#include <stdexcept>
#include <string>

namespace armsight::config {

class ConfigError : public std::invalid_argument {
 public:
  /// `other`: for a check against another field ("expected > structured_light.min_range_m
  /// (0.5)"), that field's name as it appears in `expected`, so the reader can rename it too.
  ConfigError(std::string field, std::string expected, std::string got, std::string other = "");

  /// "FIELD: expected EXPECTED, got GOT" (", got ..." left out when `got` is empty).
  static std::string Message(const std::string& field, const std::string& expected,
                             const std::string& got);

  const std::string& field() const { return field_; }
  const std::string& expected() const { return expected_; }
  const std::string& got() const { return got_; }
  const std::string& other() const { return other_; }

  /// The same error with `prefix` put before the field names ("intrinsics." + "width").
  ConfigError Prefixed(const std::string& prefix) const;

 private:
  std::string field_, expected_, got_, other_;
};

}  // namespace armsight::config
