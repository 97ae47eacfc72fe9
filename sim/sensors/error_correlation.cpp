#include "sim/sensors/error_correlation.hpp"

#include "sim/render/scene.hpp"
#include "sim/sensors/cramer_rao.hpp"
#include "sim/sensors/sensor_noise_util.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace armsight::sim {

DepthErrorStats::DepthErrorStats(int max_lag_px) : max_lag_(max_lag_px) {
  if (max_lag_px < 1 || max_lag_px > 32)
    throw std::invalid_argument("DepthErrorStats: max_lag_px: expected in [1, 32], got " +
                                std::to_string(max_lag_px));
  const size_t n = static_cast<size_t>(2 * max_lag_ + 1) * (2 * max_lag_ + 1);
  product_.assign(n, 0.0);
  pairs_.assign(n, 0.0);
}

void DepthErrorStats::Add(const DepthView& truth, const std::vector<float>& reported,
                          const SensorModel& sensor) {
  const int W = truth.width(), H = truth.height();
  const size_t n = static_cast<size_t>(W) * H;
  if (reported.size() != n)
    throw std::invalid_argument("DepthErrorStats::Add: expected " + std::to_string(n) +
                                " reported pixels, got " + std::to_string(reported.size()));
  constexpr double kGross = 0.10;
  std::vector<double> e(n, std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < n; ++i) {
    const std::uint16_t l = truth.label[i];
    if (l < kFirstLinkLabel || l >= kFirstObstacleLabel) continue;
    const double z = truth.depth[i], d = reported[i];
    if (!(z > 0)) continue;
    ++robot_truth_;
    if (!(d > 0)) continue;
    ++robot_returned_;
    if (std::abs(d - z) > kGross) continue;
    e[i] = d - z;
  }
  const detail::PixelRays rays(truth.intrinsics);
  for (size_t i = 0; i < n; ++i) {
    if (std::isnan(e[i])) continue;
    const int u = static_cast<int>(i % W), v = static_cast<int>(i / W);
    const Eigen::Vector3d ray = rays.Ray(u, v);
    const double z = truth.depth[i];
    const double theta = std::acos(detail::IncidenceCos(truth.normal[i], ray));
    const double s =
        PixelDepthSigma(sensor, truth.intrinsics.fx, z, z * ray.norm(), theta, truth.albedo[i]);
    e2_ += e[i] * e[i];
    if (s > 0) {
      // kappa, weighted by each pixel's information 1 / sigma^2 (what its weight in F is).
      weighted_ratio_ += e[i] * e[i] / (s * s * s * s);
      information_ += 1 / (s * s);
    }
    ++pixels_;
  }
  const int L = max_lag_, side = 2 * L + 1;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double a = e[static_cast<size_t>(v) * W + u];
      if (std::isnan(a)) continue;
      for (int dv = -L; dv <= L; ++dv) {
        const int y = v + dv;
        if (y < 0 || y >= H) continue;
        for (int du = -L; du <= L; ++du) {
          const int x = u + du;
          if (x < 0 || x >= W) continue;
          const double b = e[static_cast<size_t>(y) * W + x];
          if (std::isnan(b)) continue;
          const size_t k = static_cast<size_t>(dv + L) * side + (du + L);
          product_[k] += a * b;
          pairs_[k] += 1;
        }
      }
    }
}

double DepthErrorStats::VarianceRatio() const {
  if (pixels_ == 0 || !(information_ > 0)) return std::numeric_limits<double>::quiet_NaN();
  return weighted_ratio_ / information_;
}

double DepthErrorStats::Correlation(int du, int dv) const {
  const int L = max_lag_;
  if (std::abs(du) > L || std::abs(dv) > L) return std::numeric_limits<double>::quiet_NaN();
  const size_t centre = static_cast<size_t>(L) * (2 * L + 1) + L;
  const size_t k = static_cast<size_t>(dv + L) * (2 * L + 1) + (du + L);
  if (pairs_[k] == 0 || !(product_[centre] > 0)) return std::numeric_limits<double>::quiet_NaN();
  return (product_[k] / pairs_[k]) / (product_[centre] / pairs_[centre]);
}

double DepthErrorStats::CorrelationArea() const {
  if (pixels_ == 0) return std::numeric_limits<double>::quiet_NaN();
  // Rings of Chebyshev radius r (8 r lags each), summed while their mean correlation stays
  // positive (Geyer's initial positive sequence): summing every lag of the window would add up
  // the estimation noise of hundreds of near-zero correlations.
  double area = 1;
  for (int r = 1; r <= max_lag_; ++r) {
    double sum = 0;
    int n = 0;
    for (int dv = -r; dv <= r; ++dv)
      for (int du = -r; du <= r; ++du) {
        if (std::max(std::abs(du), std::abs(dv)) != r) continue;
        const double c = Correlation(du, dv);
        if (!std::isfinite(c)) continue;
        sum += c;
        ++n;
      }
    if (n == 0 || !(sum > 0)) break;
    area += sum * (8.0 * r) / n;
  }
  return area;
}

double DepthErrorStats::RobotFill() const {
  return robot_truth_ > 0 ? static_cast<double>(robot_returned_) / robot_truth_
                          : std::numeric_limits<double>::quiet_NaN();
}

double DepthErrorStats::ErrorSigma() const {
  return pixels_ > 0 ? std::sqrt(e2_ / static_cast<double>(pixels_))
                     : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace armsight::sim
