#include "config/config_error.hpp"

namespace armsight::config {

std::string ConfigError::Message(const std::string& field, const std::string& expected,
                                 const std::string& got) {
  return field + ": expected " + expected + (got.empty() ? "" : ", got " + got);
}

ConfigError::ConfigError(std::string field, std::string expected, std::string got,
                         std::string other)
    : std::invalid_argument(Message(field, expected, got)), field_(std::move(field)),
      expected_(std::move(expected)), got_(std::move(got)), other_(std::move(other)) {}

ConfigError ConfigError::Prefixed(const std::string& prefix) const {
  if (other_.empty()) return ConfigError(prefix + field_, expected_, got_);
  std::string expected = expected_;
  const size_t at = expected.find(other_);
  if (at != std::string::npos) expected.replace(at, other_.size(), prefix + other_);
  return ConfigError(prefix + field_, expected, got_, prefix + other_);
}

}  // namespace armsight::config
