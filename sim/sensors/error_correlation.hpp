#pragma once
/// @file The depth error a sensor actually produced on the robot, measured against the rendered
/// truth: its variance against the variance the Cramér–Rao bound assumes (PixelDepthSigma), and
/// its spatial correlation. A matcher correlates its error over its window, so a frame holds
/// fewer independent samples than pixels; the bound of cramer_rao.hpp, which takes every pixel as
/// independent, is then optimistic. For errors e with a stationary correlation rho over lags
/// Delta, and depth gradients g_i that change little over the correlation's reach, the Fisher
/// information of (2) in cramer_rao.hpp becomes
///
///     F_corr = G^T Sigma^-1 G  ~  F / (kappa A),   A = sum_Delta rho(Delta),
///     kappa = sum_i (e_i^2 / sigma_i^2) w_i / sum_i w_i,   w_i = 1 / sigma_i^2            (3)
///
/// (Whittle's large-sample approximation: Sigma's spectrum at the gradients' low frequencies is
/// sigma^2 A), so the bound of the errors as produced is sigma_q sqrt(kappa A). kappa is the
/// error's variance over the model's, each pixel weighted by the information it carries in F (a
/// grazing pixel whose model sigma is huge counts for little, as in F). A is the
/// correlation area in pixels: 1 for independent pixels; about the window's area for a box
/// matcher whose error is locked over the window.

#include "sim/render/depth_view.hpp"
#include "sim/sensors/sensor_model.hpp"

#include <vector>

namespace armsight::sim {

class DepthErrorStats {
 public:
  /// Correlation measured over lags |du|, |dv| <= max_lag_px. @pre in [1, 32]
  explicit DepthErrorStats(int max_lag_px = 8);

  /// Adds one camera frame: the robot pixels (labels of robot links) where both the truth and
  /// the report have a depth, errors within 10 cm (a wrong match is a gross outlier, not
  /// noise). Errors are taken as they are, biases included: a matcher's bias that changes over
  /// a surface (pixel locking, fattened edges) is error a tracker cannot average away.
  void Add(const DepthView& truth, const std::vector<float>& reported, const SensorModel& sensor);

  long pixels() const { return pixels_; }
  /// kappa of (3): 1 where the noise is what the model says; NaN without pixels or model noise.
  double VarianceRatio() const;
  /// rho at lag (du, dv) (1 at 0; NaN where no pair was seen).
  double Correlation(int du, int dv) const;
  /// A of (3): 1 plus the sum of rho over rings of lags around 0 (Chebyshev radius 1, 2, ...)
  /// while a ring's mean correlation is positive (Geyer's initial positive sequence); NaN
  /// without pixels.
  double CorrelationArea() const;
  /// The error's RMS about the truth, m (biases included; gross errors over 10 cm left out).
  double ErrorSigma() const;
  /// The share of the robot pixels the truth has that returned a depth at all; NaN without any.
  double RobotFill() const;

 private:
  int max_lag_;
  long pixels_ = 0, robot_truth_ = 0, robot_returned_ = 0;
  double e2_ = 0, weighted_ratio_ = 0, information_ = 0;
  std::vector<double> product_, pairs_;  ///< per lag, (2 L + 1)^2, row-major (dv, du)
};

}  // namespace armsight::sim
