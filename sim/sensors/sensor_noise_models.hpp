#pragma once
/// @file The published noise formulas the sensor models apply, as plain functions so that tests
/// can compare measured statistics with them. Units: m, rad, px.

#include "sim/sensors/sensor_model.hpp"

namespace armsight::sim {

/// Stereo / structured-light axial noise for a constant disparity noise (Keselman et al. 2017):
/// sigma_z = z^2 sigma_d / (f B).
double StereoDepthSigma(double z_m, double focal_px, double baseline_m, double disparity_sigma_px);

/// Depth step of one disparity quantum at depth z: z^2 step / (f B) (to first order).
double DisparityQuantumDepth(double z_m, double focal_px, double baseline_m, double step_px);

/// Nguyen et al. 2012 Kinect v1 axial noise: a + b (z - z0)^2 + c / sqrt(z) theta^2 / (pi/2 -
/// theta)^2, with theta clamped to pi/2 - 1e-3.
double NguyenAxialSigma(const StructuredLightParams& p, double z_m, double theta_rad);

/// Nguyen et al. 2012 lateral noise in pixels: lateral_px + lateral_angle_px theta / (pi/2 -
/// theta).
double NguyenLateralSigmaPx(const StructuredLightParams& p, double theta_rad);

/// Fankhauser et al. 2015 Kinect v2 axial noise (coefficients from TofParams): c0 + c1 z + c2 z^2 +
/// c3 z^1.5 theta^2 / (pi/2 - theta)^2, never below 0. This is the sigma at the reference albedo;
/// TofSigma adds the amplitude scaling and the cap.
double TofAxialSigma(const TofParams& p, double z_m, double theta_rad);

/// The axial sigma of a ToF pixel with mixed amplitude `amplitude` (albedo cos(theta) / r^2 for an
/// unmixed pixel): TofAxialSigma * (a_ref / amplitude)^gamma with a_ref = noise_reference_albedo
/// cos(theta) / r^2, capped at max_sigma_m when that is > 0.
double TofSigma(const TofParams& p, double z_m, double range_m, double theta_rad, double amplitude);

/// Probability that a structured-light pixel is dropped for its incidence angle / albedo.
double ObliqueDropProbability(const StructuredLightParams& p, double theta_rad);
double AlbedoDropProbability(const StructuredLightParams& p, double albedo);

}  // namespace armsight::sim
