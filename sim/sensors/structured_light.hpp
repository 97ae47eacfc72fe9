#pragma once
/// @file Internals of the structured-light model (the public entry is SimulateDepth in
/// sensor_model.hpp): the pipeline, the projector visibility test, the edge-window dropout.

#include "sim/sensors/sensor_model.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace armsight::sim::detail {

/// The structured-light pipeline (structured_light.cpp). Inputs already checked.
std::vector<float> SimulateStructuredLight(const StructuredLightParams& p,
                                           const CameraIntrinsics& K, const SensorInputs& in,
                                           std::uint64_t seed);

enum class ProjectorSight { kLit, kShadowed, kOutside };

/// Whether the view `projector` (rendered from the projector / second imager) sees the point
/// `p_projector` (in that view's optical frame): kOutside when it projects outside the image or
/// behind the view; kShadowed when all of the (up to) 2x2 projector pixels around its projection
/// hold a surface nearer than p.z - tolerance; kLit otherwise (projector_visibility.cpp).
ProjectorSight SeenFrom(const DepthView& projector, const Eigen::Vector3d& p_projector,
                        double tolerance_m);

/// simkinect-style window test on a disparity image (0 = invalid), in place: a pixel survives
/// when at least edge_valid_fraction of its window (clipped to the image) is valid and at least
/// that fraction are inliers |d_i - mean| < edge_inlier_px * w_i (structured_light_dropout.cpp).
void EdgeDropout(std::vector<float>& disparity, int width, int height,
                 const StructuredLightParams& p);

}  // namespace armsight::sim::detail
