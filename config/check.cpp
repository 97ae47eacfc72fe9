#include "config/check.hpp"

#include <cmath>

namespace armsight::config {

void Check::Fail(const std::string& field, const std::string& expected,
                 const std::string& got) const {
  throw ConfigError(prefix_ + field, expected, got);
}

void Check::Fail(const std::string& field, const std::string& expected, double got) const {
  Fail(field, expected, FormatNumber(got));
}

void Check::InRange(const std::string& field, double value, const Range& range,
                    double scale) const {
  if (!range.Contains(value, scale)) Fail(field, range.Describe(), value / scale);
}

void Check::Compare(const std::string& field, double value, const std::string& op,
                    const std::string& other_field, double other, double scale) const {
  const bool ok = op == "<"    ? value < other
                  : op == "<=" ? value <= other
                  : op == ">"  ? value > other
                               : value >= other;
  if (ok && std::isfinite(value)) return;
  const std::string other_name = prefix_ + other_field;
  throw ConfigError(prefix_ + field,
                    op + " " + other_name + " (" + FormatNumber(other / scale) + ")",
                    FormatNumber(value / scale), other_name);
}

std::string OneOf(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return s;
}

}  // namespace armsight::config
