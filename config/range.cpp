#include "config/range.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace armsight::config {

bool Range::Contains(double value, double scale) const {
  if (!std::isfinite(value)) return false;
  const double l = lo * scale, h = hi * scale;  // the bounds scaled exactly as the value was
  return (lo_open ? value > l : value >= l) && (hi_open ? value < h : value <= h);
}

std::string Range::Describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + FormatNumber(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + FormatNumber(hi);
  return "a finite number";
}

Range Range::ForInt() const {
  Range r = *this;
  r.lo = std::max(lo, -2147483648.0);
  r.hi = std::min(hi, 2147483647.0);
  return r;
}

std::string FormatNumber(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15)
    return std::to_string(static_cast<long long>(v));
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace armsight::config
