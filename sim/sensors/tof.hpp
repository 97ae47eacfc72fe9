#pragma once
/// @file Internals of the time-of-flight model (the public entry is SimulateDepth in
/// sensor_model.hpp): the phasor pipeline, multipath, the flying-pixel filter.

#include "sim/sensors/sensor_model.hpp"

#include <cstdint>
#include <vector>

namespace armsight::sim::detail {

/// Speed of light, m/s.
constexpr double kSpeedOfLight = 299792458.0;

/// The ToF pipeline (tof.cpp). Inputs already checked.
std::vector<float> SimulateTof(const TofParams& p, const CameraIntrinsics& K,
                               const SensorInputs& in, std::uint64_t seed);

/// Single-bounce multipath range bias per output pixel (m, >= 0 for small extra paths), from the
/// view's centre sub-pixels (tof_multipath.cpp).
std::vector<float> MultipathBias(const TofParams& p, const DepthView& view, int supersample,
                                 const CameraIntrinsics& K);

/// libfreenect2's edge-aware flying-pixel test on a depth image (0 = invalid), in place
/// (tof_flying_pixel_filter.cpp).
void FlyingPixelFilter(std::vector<float>& depth, int width, int height, const TofParams& p);

}  // namespace armsight::sim::detail
