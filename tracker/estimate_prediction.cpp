#include "tracker/estimate_prediction.hpp"

#include <cmath>

namespace armsight::tracker {

PredictedEstimate PredictEstimate(const TrackResult& r, double dt) {
  PredictedEstimate p{r.q, r.q_std};
  const auto n = r.q.size();
  if (!(dt > 0) || !std::isfinite(dt) || r.q_velocity.size() != n || r.q_velocity_std.size() != n || r.q_std.size() != n) return p;
  const double a = r.acceleration_std * dt * dt / 2;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!std::isfinite(r.q_velocity[j])) continue;
    p.q[j] += r.q_velocity[j] * dt;
    const double s = r.q_std[j] + dt * r.q_velocity_std[j];
    p.q_std[j] = std::sqrt(s * s + a * a);
  }
  return p;
}

}  // namespace armsight::tracker
