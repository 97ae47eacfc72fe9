#include "sim/sensors/sensor_noise_models.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::sim {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;
/// theta^2 / (pi/2 - theta)^2, the angle factor shared by Nguyen 2012 and Fankhauser 2015.
double AngleFactor(double theta) {
  const double t = std::clamp(theta, 0.0, kHalfPi - 1e-3);
  return t * t / ((kHalfPi - t) * (kHalfPi - t));
}
}  // namespace

double StereoDepthSigma(double z, double f, double B, double sigma_d) {
  return z * z * sigma_d / (f * B);  // Keselman et al. 2017
}

double DisparityQuantumDepth(double z, double f, double B, double step) {
  return z * z * step / (f * B);  // d = f B / z  =>  |dz/dd| = z^2 / (f B)
}

double NguyenAxialSigma(const StructuredLightParams& p, double z, double theta) {
  const double dz = z - p.nguyen_z0_m;
  return p.nguyen_a_m + p.nguyen_b_per_m * dz * dz +
         p.nguyen_angle_m / std::sqrt(std::max(z, 1e-6)) * AngleFactor(theta);
}

double NguyenLateralSigmaPx(const StructuredLightParams& p, double theta) {
  const double t = std::clamp(theta, 0.0, kHalfPi - 1e-3);
  return p.nguyen_lateral_px + p.nguyen_lateral_angle_px * t / (kHalfPi - t);
}

double TofAxialSigma(const TofParams& p, double z, double theta) {
  const double zc = std::max(z, 0.0);
  const double s = p.axial_c0_m + p.axial_c1 * zc + p.axial_c2_per_m * zc * zc +
                   p.axial_angle_c3 * std::pow(zc, 1.5) * AngleFactor(theta);  // Fankhauser 2015
  return std::max(s, 0.0);
}

double TofSigma(const TofParams& p, double z, double range, double theta, double amplitude) {
  double s = TofAxialSigma(p, z, theta);
  if (p.amplitude_noise_exponent > 0) {
    const double a_ref = p.noise_reference_albedo * std::cos(theta) / (range * range);
    const double ratio = amplitude > 0 ? a_ref / amplitude : 1e12;
    s *= std::pow(ratio, p.amplitude_noise_exponent);
  }
  if (p.max_sigma_m > 0) s = std::min(s, p.max_sigma_m);
  return s * p.noise_scale;
}

double ObliqueDropProbability(const StructuredLightParams& p, double theta) {
  const double c0 = std::cos(p.oblique_start_rad), c1 = std::cos(p.oblique_full_rad);
  return std::clamp((c0 - std::cos(theta)) / (c0 - c1), 0.0, 1.0);
}

double AlbedoDropProbability(const StructuredLightParams& p, double albedo) {
  if (albedo <= p.albedo_full_drop) return 1.0;
  if (albedo >= p.albedo_no_drop) return 0.0;
  return (p.albedo_no_drop - albedo) / (p.albedo_no_drop - p.albedo_full_drop);
}

}  // namespace armsight::sim
