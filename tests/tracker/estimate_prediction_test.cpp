// tracker/estimate_prediction.hpp: an estimate carried to the time it is used.
#include "tracker/estimate_prediction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace armsight::tracker {
namespace {

TrackResult Moving() {
  TrackResult r;
  r.q = Eigen::Vector3d(0.1, -0.2, 0.3);
  r.q_std = Eigen::Vector3d(0.01, 0.02, 0.03);
  r.q_velocity = Eigen::Vector3d(1.0, -2.0, 0.0);
  r.q_velocity_std = Eigen::Vector3d(0.1, 0.2, 0.3);
  r.acceleration_std = 3.0;
  return r;
}

TEST(PredictEstimate, CarriesTheAnglesAlongTheVelocityAndGrowsTheStd) {
  const TrackResult r = Moving();
  const double dt = 0.05;
  const PredictedEstimate p = PredictEstimate(r, dt);
  for (int j = 0; j < 3; ++j) {
    EXPECT_DOUBLE_EQ(p.q[j], r.q[j] + r.q_velocity[j] * dt) << j;
    const double s = r.q_std[j] + dt * r.q_velocity_std[j], a = r.acceleration_std * dt * dt / 2;
    EXPECT_DOUBLE_EQ(p.q_std[j], std::sqrt(s * s + a * a)) << j;
    EXPECT_GT(p.q_std[j], r.q_std[j]) << j;
  }
  // The bound holds for any correlation of angle and velocity: it is at least the exact std
  // with the largest correlation the two stds allow, sqrt(σq² + 2 dt σq σv + dt² σv² + a²).
  const double worst = std::sqrt(std::pow(0.01 + dt * 0.1, 2) + std::pow(3.0 * dt * dt / 2, 2));
  EXPECT_GE(p.q_std[0], worst - 1e-15);
}

TEST(PredictEstimate, StaysWithinTheJointLimits) {
  const TrackResult r = Moving();
  const Eigen::VectorXd lower = Eigen::Vector3d(-1, -0.25, -1), upper = Eigen::Vector3d(0.12, 1, 1);
  const PredictedEstimate p = PredictEstimate(r, 0.05, lower, upper);
  EXPECT_DOUBLE_EQ(p.q[0], 0.12);   // 0.1 + 0.05 past the upper limit
  EXPECT_DOUBLE_EQ(p.q[1], -0.25);  // -0.2 - 0.1 past the lower one
  EXPECT_DOUBLE_EQ(p.q[2], 0.3);
  EXPECT_GT(p.q_std[0], r.q_std[0]);  // the std still grows
}

TEST(PredictEstimate, WithoutAVelocityOrATimeStepTheEstimateIsAsItIs) {
  TrackResult r = Moving();
  for (const double dt : {0.0, -0.1, std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity()}) {
    const PredictedEstimate p = PredictEstimate(r, dt);
    EXPECT_EQ(p.q, r.q) << dt;
    EXPECT_EQ(p.q_std, r.q_std) << dt;
  }
  r.q_velocity.resize(0);  // a tracker without a motion model (the paper's)
  const PredictedEstimate p = PredictEstimate(r, 0.1);
  EXPECT_EQ(p.q, r.q);
  EXPECT_EQ(p.q_std, r.q_std);
}

}  // namespace
}  // namespace armsight::tracker
