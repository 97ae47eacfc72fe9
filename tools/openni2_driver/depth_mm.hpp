#pragma once
/// @file Depth in metres to OpenNI2's PIXEL_FORMAT_DEPTH_1_MM: nearest millimetre, 0 = invalid
/// (0, NaN, negative, or beyond 65535 mm).

#include <cmath>
#include <cstdint>

namespace armsight::openni2_driver {

inline std::uint16_t DepthToMm(float z_m) {
  if (!(z_m > 0)) return 0;  // also NaN
  const double mm = std::round(static_cast<double>(z_m) * 1000.0);
  return mm > 65535.0 ? 0 : static_cast<std::uint16_t>(mm);
}

/// The same in PIXEL_FORMAT_DEPTH_100_UM: nearest 0.1 mm, 0 beyond 6.5535 m.
inline std::uint16_t DepthTo100Um(float z_m) {
  if (!(z_m > 0)) return 0;
  const double units = std::round(static_cast<double>(z_m) * 10000.0);
  return units > 65535.0 ? 0 : static_cast<std::uint16_t>(units);
}

}  // namespace armsight::openni2_driver
