#pragma once
/// @file An estimate predicted to the time it is used. A controller reads the estimate later
/// than its frame was captured (the tracker's own time, the transport, a queue): by then a
/// moving joint is elsewhere. The tracker's motion model (TrackResult::q_velocity) predicts
///
///   q(t0 + dt) = q + q̇ dt,
///   σ(t0 + dt) = sqrt((σ_q + dt σ_q̇)² + σ_a² dt⁴ / 4)
///
/// (σ_a: the model's white-noise acceleration). The exact variance is σ_q² + 2 dt cov(q, q̇) +
/// dt² σ_q̇² + σ_a² dt⁴/4; |cov| <= σ_q σ_q̇, so the first term is its upper bound: the
/// predicted std never understates what the model knows.

#include "tracker/tracker.hpp"

#include <Eigen/Core>

namespace armsight::tracker {

struct PredictedEstimate {
  Eigen::VectorXd q;      ///< rad
  Eigen::VectorXd q_std;  ///< rad
};

/// `r` predicted `dt` seconds past its frame set's time, within the joint limits `lower` and
/// `upper` when given (rad; empty: none). Without a velocity (a tracker without a motion model,
/// a lost or unseen estimate), or for dt <= 0 or non-finite, `r` as it is.
PredictedEstimate PredictEstimate(const TrackResult& r, double dt,
                                  const Eigen::VectorXd& lower = {},
                                  const Eigen::VectorXd& upper = {});

}  // namespace armsight::tracker
