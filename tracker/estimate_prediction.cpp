#include "tracker/estimate_prediction.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::tracker {

PredictedEstimate PredictEstimate(const TrackResult& r, double dt, const Eigen::VectorXd& lower,
                                  const Eigen::VectorXd& upper) {
  PredictedEstimate p{r.q, r.q_std};
  const auto n = r.q.size();
  if (!(dt > 0) || !std::isfinite(dt) || r.q_velocity.size() != n || r.q_velocity_std.size() != n ||
      r.q_std.size() != n)
    return p;
  const double a = r.acceleration_std * dt * dt / 2;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!std::isfinite(r.q_velocity[j])) continue;
    p.q[j] += r.q_velocity[j] * dt;
    if (lower.size() == n) p.q[j] = std::max(p.q[j], lower[j]);
    if (upper.size() == n) p.q[j] = std::min(p.q[j], upper[j]);
    const double s = r.q_std[j] + dt * r.q_velocity_std[j];
    p.q_std[j] = std::sqrt(s * s + a * a);
  }
  return p;
}

}  // namespace armsight::tracker
