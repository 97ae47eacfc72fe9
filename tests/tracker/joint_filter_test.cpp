// The per-joint constant-velocity Kalman filter (tracker/joint_filter.hpp) on its own: against a
// hand-computed update, against a textbook matrix Kalman filter (x' = F x, P' = F P Fᵀ + Q,
// K = P Hᵀ (H P Hᵀ + R)⁻¹) on seeded random sequences, the closed form of constant-velocity
// prediction, measurements without information, Reset, and time steps of 0, backwards, NaN and
// huge.
#include "tracker/joint_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>

namespace armsight::tracker {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::VectorXd V(std::initializer_list<double> x) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double e : x) v[i++] = e;
  return v;
}

/// The oracle: one joint's filter written with 2x2 matrices, as in the textbooks.
struct MatrixKalman {
  double accel_std;
  Eigen::Vector2d x;
  Eigen::Matrix2d P;
  double t;
  static Eigen::Matrix2d F(double dt) { return (Eigen::Matrix2d() << 1, dt, 0, 1).finished(); }
  Eigen::Matrix2d Q(double dt) const {
    // White-noise acceleration: Q = σa² G Gᵀ, G = [dt²/2, dt]ᵀ.
    const Eigen::Vector2d G(dt * dt / 2, dt);
    return accel_std * accel_std * G * G.transpose();
  }
  Eigen::Matrix2d PredictedP(double t_new) const {
    const double dt = std::max(0.0, t_new - t);
    return F(dt) * P * F(dt).transpose() + Q(dt);
  }
  void Update(double z, double z_std, double t_new) {
    const double dt = std::max(0.0, t_new - t);
    x = F(dt) * x;
    P = PredictedP(t_new);
    const Eigen::RowVector2d H(1, 0);
    const double S = H * P * H.transpose() + z_std * z_std;
    const Eigen::Vector2d K = P * H.transpose() / S;
    x += K * (z - H * x);
    P = (Eigen::Matrix2d::Identity() - K * H) * P;
    t = std::max(t, t_new);
  }
};

TEST(JointFilter, ResetStartsAtRestWithTheGivenStd) {
  JointFilter f(2.0, 0.7);
  EXPECT_FALSE(f.initialised());
  f.Reset(V({0.1, -0.2}), V({0.01, -0.03}), 4.0);  // a negative std counts by its size
  EXPECT_TRUE(f.initialised());
  EXPECT_EQ(f.q(), V({0.1, -0.2}));
  EXPECT_EQ(f.velocity(), V({0, 0}));
  EXPECT_NEAR(f.q_std()[0], 0.01, 1e-17);
  EXPECT_NEAR(f.q_std()[1], 0.03, 1e-17);
  EXPECT_EQ(f.time(), 4.0);
  // At rest: the prediction does not move; its std grows with the velocity std 0.7 rad/s and
  // the acceleration noise: sqrt(σq² + dt² σv² + σa² dt⁴ / 4).
  EXPECT_EQ(f.PredictedQ(4.5), f.q());
  EXPECT_NEAR(f.PredictedStd(4.5)[0], std::sqrt(1e-4 + 0.25 * 0.49 + 4.0 * std::pow(0.5, 4) / 4),
              1e-15);
  // A second Reset forgets everything of the first (velocity included).
  f.Update(V({0.2, -0.1}), V({0.01, 0.01}), 4.1);
  ASSERT_NE(f.velocity()[0], 0.0);
  f.Reset(V({1.0, 2.0}), V({0.5, 0.5}), kNaN);  // a NaN time starts the clock at 0
  EXPECT_EQ(f.q(), V({1.0, 2.0}));
  EXPECT_EQ(f.velocity(), V({0, 0}));
  EXPECT_EQ(f.q_std(), V({0.5, 0.5}));
  EXPECT_EQ(f.time(), 0.0);
}

TEST(JointFilter, OneUpdateMatchesTheHandComputedKalmanStep) {
  // σa = 2 rad/s², v0 std 3 rad/s; q = 1 ± 2 at t = 0.
  JointFilter f(2.0, 3.0);
  f.Reset(V({1.0}), V({2.0}), 0.0);
  // dt = 0, z = 3 ± 1: S = 4 + 1, K = [4/5, 0]: q = 1 + 0.8 * 2 = 2.6, Pqq = 4 (1 - 0.8) = 0.8;
  // the velocity (uncorrelated with q) neither moves nor gets more certain.
  f.Update(V({3.0}), V({1.0}), 0.0);
  EXPECT_NEAR(f.q()[0], 2.6, 1e-15);
  EXPECT_EQ(f.velocity()[0], 0.0);
  EXPECT_NEAR(f.q_std()[0], std::sqrt(0.8), 1e-15);
  // dt = 0.5: F P Fᵀ = [0.8 + 0.25 * 9, 0.5 * 9; 4.5, 9] = [3.05 4.5; 4.5 9];
  // Q = 4 [dt⁴/4 dt³/2; dt³/2 dt²] = [0.0625 0.25; 0.25 1]: P⁻ = [3.1125 4.75; 4.75 10].
  EXPECT_NEAR(f.PredictedStd(0.5)[0], std::sqrt(3.1125), 1e-15);
  EXPECT_NEAR(f.PredictedQ(0.5)[0], 2.6, 1e-15);
  // z = 5 ± 0.5: S = 3.3625, innovation 2.4.
  f.Update(V({5.0}), V({0.5}), 0.5);
  const double S = 3.1125 + 0.25, kq = 3.1125 / S, kv = 4.75 / S;
  EXPECT_NEAR(f.q()[0], 2.6 + kq * 2.4, 1e-14);
  EXPECT_NEAR(f.velocity()[0], kv * 2.4, 1e-14);
  EXPECT_NEAR(f.q_std()[0], std::sqrt((1 - kq) * 3.1125), 1e-15);
  EXPECT_EQ(f.time(), 0.5);
  // The posterior Pqv and Pvv show in the next prediction: Pqv = (1 - kq) 4.75,
  // Pvv = 10 - kv 4.75; after dt = 1: Pqq + 2 Pqv + Pvv + σa²/4.
  const double pqq = (1 - kq) * 3.1125, pqv = (1 - kq) * 4.75, pvv = 10 - kv * 4.75;
  EXPECT_NEAR(f.PredictedStd(1.5)[0], std::sqrt(pqq + 2 * pqv + pvv + 1.0), 1e-14);
  EXPECT_NEAR(f.PredictedQ(1.5)[0], f.q()[0] + f.velocity()[0], 1e-14);
}

TEST(JointFilter, MatchesAMatrixKalmanFilterOnRandomSequences) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1), dt_of(0.0, 0.1), std_of(1e-3, 0.1);
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double accel = 0.5 + 4 * std::abs(u(rng)), v0 = 0.2 + 3 * std::abs(u(rng));
    // No manoeuvre gate: the textbook filter has none (the gate has its own test).
    JointFilter f(accel, v0, std::numeric_limits<double>::infinity());
    const int n = 3;
    std::vector<MatrixKalman> oracle;
    Eigen::VectorXd q0(n), s0(n);
    for (int j = 0; j < n; ++j) {
      q0[j] = u(rng);
      s0[j] = std_of(rng);
      oracle.push_back({accel, Eigen::Vector2d(q0[j], 0),
                        Eigen::Vector2d(s0[j] * s0[j], v0 * v0).asDiagonal(), 1.0});
    }
    f.Reset(q0, s0, 1.0);
    double t = 1.0;
    for (int k = 0; k < 30; ++k) {
      t += dt_of(rng);
      Eigen::VectorXd z(n), zs(n);
      for (int j = 0; j < n; ++j) {
        z[j] = std::sin(t + j) + 0.01 * u(rng);
        zs[j] = std_of(rng);
      }
      const double t_ahead = t + 0.05;
      for (int j = 0; j < n; ++j) {  // the prediction before the update
        const Eigen::Matrix2d P = oracle[j].PredictedP(t_ahead);
        const Eigen::Vector2d x = MatrixKalman::F(t_ahead - oracle[j].t) * oracle[j].x;
        EXPECT_NEAR(f.PredictedQ(t_ahead)[j], x[0], 1e-12);
        EXPECT_NEAR(f.PredictedStd(t_ahead)[j], std::sqrt(P(0, 0)), 1e-12);
      }
      f.Update(z, zs, t);
      for (int j = 0; j < n; ++j) {
        oracle[j].Update(z[j], zs[j], t);
        // Relative to the size of each quantity (velocities reach ~10 rad/s here).
        const auto rel = [](double a, double b) {
          return std::abs(a - b) / std::max(1.0, std::abs(b));
        };
        worst =
            std::max({worst, rel(f.q()[j], oracle[j].x[0]), rel(f.velocity()[j], oracle[j].x[1]),
                      rel(f.q_std()[j], std::sqrt(oracle[j].P(0, 0)))});
      }
    }
  }
  // Measured: 3.5e-14 (rounding; mostly the oracle's own (I - K H) P, which cancels when the
  // measurement is much surer than the prediction); the bound is about 10x that.
  EXPECT_LT(worst, 3e-13);
}

TEST(JointFilter, ConstantVelocityIsPredictedExactly) {
  // Exact measurements of q = 0.3 + 1.5 t: the filter learns the velocity and then predicts
  // along the line (the closed form q(t) = q + v (t - t_last)).
  JointFilter f(3.0, 3.0);
  f.Reset(V({0.3}), V({1e-3}), 0.0);
  for (int k = 1; k <= 60; ++k) f.Update(V({0.3 + 1.5 * k / 30.0}), V({1e-5}), k / 30.0);
  EXPECT_NEAR(f.velocity()[0], 1.5,
              2.5e-5);  // measured 2.4e-6 rad/s off (the start at rest decays)
  EXPECT_NEAR(f.q()[0], 0.3 + 1.5 * 2.0, 3e-11);  // measured 2.9e-12 rad
  for (double dt : {0.01, 0.1, 1.0}) {
    EXPECT_NEAR(f.PredictedQ(2.0 + dt)[0], f.q()[0] + f.velocity()[0] * dt, 1e-15) << dt;
    EXPECT_NEAR(f.PredictedQ(2.0 + dt)[0], 0.3 + 1.5 * (2.0 + dt), 2.5e-5 * (1 + dt)) << dt;
  }
  // A filter that ignored the velocity would be 0.15 rad off at dt = 0.1.
}

TEST(JointFilter, AMeasurementWithoutInformationOnlyPredicts) {
  JointFilter f(3.0, 1.0);
  f.Reset(V({0.0, 0.0, 0.0}), V({0.1, 0.1, 0.1}), 0.0);
  f.Update(V({0.1, 0.1, 0.1}), V({0.01, 0.01, 0.01}), 0.1);
  const Eigen::VectorXd q_pred = f.PredictedQ(0.2), std_pred = f.PredictedStd(0.2);
  // Joint 1: infinite std; joint 2: NaN angle; joint 3: a real measurement.
  f.Update(V({5.0, kNaN, 0.3}), V({kInf, 0.01, 0.01}), 0.2);
  EXPECT_EQ(f.q()[0], q_pred[0]);
  EXPECT_EQ(f.q_std()[0], std_pred[0]);
  EXPECT_EQ(f.q()[1], q_pred[1]);
  EXPECT_EQ(f.q_std()[1], std_pred[1]);
  EXPECT_GT(f.q()[2], q_pred[2] + 0.1);  // pulled well towards 0.3
  EXPECT_LT(f.q_std()[2], std_pred[2]);
  EXPECT_TRUE(f.q().allFinite());
}

TEST(JointFilter, AJointWithoutInformationComesToRestWithTheDecayTime) {
  // Velocity decay without information (set_unobserved_velocity_decay): over dt the velocity
  // falls by e = exp(-dt/tau) and the angle moves by v tau (1 - e), the integral of v e^(-t/tau);
  // the covariance goes through the same F = [1 tau(1-e); 0 e] plus the white-noise term.
  const double tau = 0.2, dt = 0.15;
  JointFilter f(3.0, 1.0);
  f.set_unobserved_velocity_decay(tau);
  f.Reset(V({0.0, 0.0}), V({0.01, 0.01}), 0.0);
  for (int k = 1; k <= 20; ++k)
    f.Update(V({0.05 * k, 0.05 * k}), V({0.001, 0.001}), 0.05 * k);  // 1 rad/s
  const double q0 = f.q()[0], v0 = f.velocity()[0];
  ASSERT_NEAR(v0, 1.0, 0.01);
  const Eigen::VectorXd std_cv = f.PredictedStd(1.0 + dt);
  f.Update(V({kNaN, 1.0 + dt}), V({0.001, 0.001}), 1.0 + dt);  // joint 1: no information
  const double e = std::exp(-dt / tau);
  EXPECT_NEAR(f.q()[0], q0 + v0 * tau * (1 - e), 1e-12);
  EXPECT_NEAR(f.velocity()[0], v0 * e, 1e-12);
  EXPECT_LT(f.q_std()[0], std_cv[0]);  // a decaying velocity carries less of its uncertainty
  EXPECT_GT(f.q_std()[0], 0.0);
  EXPECT_NEAR(f.velocity()[1], 1.0, 0.01);  // joint 2 had a measurement: no decay
  // Many steps without information: at rest, q - q0 -> v0 tau.
  for (int k = 1; k <= 40; ++k) f.Update(V({kNaN, kNaN}), V({kInf, kInf}), 1.0 + dt + 0.05 * k);
  EXPECT_NEAR(f.q()[0], q0 + v0 * tau, 1e-4);
  EXPECT_NEAR(f.velocity()[0], 0.0, 1e-4);
  // RestartJoint: a jump that is not motion leaves no velocity.
  f.RestartJoint(1, 2.0, 0.02);
  EXPECT_EQ(f.q()[1], 2.0);
  EXPECT_EQ(f.velocity()[1], 0.0);
  EXPECT_NEAR(f.q_std()[1], 0.02, 1e-15);
}

TEST(JointFilter, TimeStepsOfZeroBackwardsNaNAndHuge) {
  JointFilter f(3.0, 1.0);
  f.Reset(V({0.0}), V({0.1}), 1.0);
  f.Update(V({0.05}), V({0.01}), 1.1);
  const double v = f.velocity()[0];
  ASSERT_GT(v, 0.0);
  const double q = f.q()[0], s = f.q_std()[0];
  // Zero, backwards and NaN: no motion and no process noise (documented: t before the last
  // update predicts no motion); the clock does not go back.
  for (double t : {1.1, 0.5, -1e9, kNaN}) {
    EXPECT_EQ(f.PredictedQ(t)[0], q) << t;
    EXPECT_EQ(f.PredictedStd(t)[0], s) << t;
  }
  JointFilter g = f;
  g.Update(V({0.05}), V({0.01}), 0.5);  // a late measurement fuses as one at the last time
  JointFilter h = f;
  h.Update(V({0.05}), V({0.01}), 1.1);
  EXPECT_EQ(g.q(), h.q());
  EXPECT_EQ(g.q_std(), h.q_std());
  EXPECT_EQ(g.time(), 1.1);
  JointFilter n = f;
  n.Update(V({0.05}), V({0.01}), kNaN);
  EXPECT_EQ(n.q(), h.q());
  EXPECT_EQ(n.time(), 1.1);
  // Huge steps: the prediction carries on and is uncertain accordingly; a measurement then
  // decides alone. 1e300 s overflows the covariance: documented as a restart at the measurement.
  EXPECT_NEAR(f.PredictedQ(1.1 + 1e6)[0], q + v * 1e6, 1e-9 * std::abs(v * 1e6));
  EXPECT_GT(f.PredictedStd(1.1 + 1e6)[0], 1e11);
  for (double dt : {1e6, 1e300}) {
    JointFilter b = f;
    b.Update(V({0.7}), V({0.01}), 1.1 + dt);
    EXPECT_NEAR(b.q()[0], 0.7, 1e-9) << dt;
    EXPECT_NEAR(b.q_std()[0], 0.01, 1e-9) << dt;
    EXPECT_TRUE(std::isfinite(b.velocity()[0])) << dt;
    EXPECT_TRUE(std::isfinite(b.PredictedStd(1.2 + dt)[0])) << dt;
  }
}

// The two-model filter (set_still_model). Two routes: with both models alike it is the one-model
// filter, to rounding; on a joint at rest it averages far more frames; when the joint starts to
// move it hands over within a few frames and then lags no more than the one model does.
TEST(JointFilter, TwoAlikeModelsAreTheOneModelFilter) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  JointFilter one(2.0, 3.0), two(2.0, 3.0);
  two.set_still_model(2.0, 0.5);
  const Eigen::VectorXd sd = V({0.01, 0.02});
  one.Reset(V({0.1, -0.2}), sd, 0.0);
  two.Reset(V({0.1, -0.2}), sd, 0.0);
  for (int k = 1; k <= 200; ++k) {
    const double t = k / 30.0;
    const Eigen::VectorXd z =
        V({0.1 + 0.3 * t + 0.01 * noise(rng), -0.2 + 0.5 * std::sin(t) + 0.02 * noise(rng)});
    one.Update(z, sd, t);
    two.Update(z, sd, t);
    ASSERT_LT((one.q() - two.q()).cwiseAbs().maxCoeff(), 1e-12) << "frame " << k;
    ASSERT_LT((one.q_std() - two.q_std()).cwiseAbs().maxCoeff(), 1e-12) << "frame " << k;
    ASSERT_LT((one.velocity() - two.velocity()).cwiseAbs().maxCoeff(), 1e-10) << "frame " << k;
    ASSERT_LT((one.PredictedStd(t + 0.05) - two.PredictedStd(t + 0.05)).cwiseAbs().maxCoeff(),
              1e-12);
  }
  EXPECT_NEAR(two.still_probability()[0], 0.5, 1e-12);  // alike models: the likelihoods are equal
  EXPECT_DOUBLE_EQ(one.still_probability()[0], 0.0);
}

/// RMS error of the filtered angle against the truth q_of_t over frames [from, to), 30 Hz,
/// measurements with std `sd`.
template <typename QofT>
double FilteredRms(JointFilter& f, QofT q_of_t, double sd, int from, int to, std::uint64_t seed,
                   double* still_at_end = nullptr) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sd);
  const Eigen::VectorXd z_sd = V({sd});
  f.Reset(V({q_of_t(0.0)}), z_sd, 0.0);
  double e2 = 0;
  for (int k = 1; k < to; ++k) {
    const double t = k / 30.0;
    f.Update(V({q_of_t(t) + noise(rng)}), z_sd, t);
    if (k >= from) e2 += std::pow(f.q()[0] - q_of_t(t), 2);
  }
  if (still_at_end) *still_at_end = f.still_probability()[0];
  return std::sqrt(e2 / (to - from));
}

TEST(JointFilter, TheStillModelAveragesAJointAtRestAndHandsOverWhenItMoves) {
  const double sd = 0.005;  // rad: about one frame's fit of the IRB 120's wrist
  auto still = [](double) { return 0.3; };
  // At rest for 2 s, then swinging smoothly: 0.2 (1 - cos 5(t - 2)) rad, up to 1 rad/s and
  // 5 rad/s² (more than the moving model's 3): neither a step the gate catches nor a still joint.
  auto starts = [](double t) { return t < 2 ? 0.3 : 0.3 + 0.2 * (1 - std::cos(5 * (t - 2))); };
  JointFilter one(3.0, 3.0), two(3.0, 3.0);
  two.set_still_model(0.03, 5.0);
  double p_still = 0;
  const double rest_one = FilteredRms(one, still, sd, 30, 120, 5);
  const double rest_two = FilteredRms(two, still, sd, 30, 120, 5, &p_still);
  std::printf("at rest: %.4f vs %.4f rad RMS (one vs two models), still model %.3f\n", rest_one,
              rest_two, p_still);
  EXPECT_LT(rest_two, 0.5 * rest_one);  // measured: 0.41x
  EXPECT_GT(p_still, 0.9);
  // The first 0.3 s of the swing, and the next 1.7 s.
  const double onset_one = FilteredRms(one, starts, sd, 60, 69, 6),
               onset_two = FilteredRms(two, starts, sd, 60, 69, 6);
  const double moving_one = FilteredRms(one, starts, sd, 69, 120, 6);
  const double moving_two = FilteredRms(two, starts, sd, 69, 120, 6, &p_still);
  std::printf(
      "swing: %.4f vs %.4f rad RMS over its first 0.3 s, then %.4f vs %.4f (still model %.3f)\n",
      onset_one, onset_two, moving_one, moving_two, p_still);
  EXPECT_LT(onset_two, 1.5 * onset_one);    // measured: 1.23x (the hand-over)
  EXPECT_LT(moving_two, 1.1 * moving_one);  // measured: 1.00x
}

}  // namespace
}  // namespace armsight::tracker

// A fit far outside the gate (a manoeuvre the process noise cannot explain) restarts the joint
// at the fit, with the finite-difference velocity clamped to the speed limit; one inside the
// gate is fused as a plain Kalman update.
TEST(JointFilter, AManoeuvreRestartsTheJointWithinItsSpeedLimit) {
  armsight::tracker::JointFilter f(/*acceleration_std=*/3.0, /*initial_velocity_std=*/3.0,
                                   /*gate_sigma=*/4.0);
  f.set_max_velocity(Eigen::VectorXd::Constant(2, 2.0));
  const Eigen::VectorXd sd = Eigen::VectorXd::Constant(2, 1e-3);
  f.Reset(Eigen::VectorXd::Zero(2), sd, 0.0);
  f.Update(Eigen::VectorXd::Zero(2), sd, 0.01);
  // Joint 0 jumps 0.1 rad (far beyond 4 sigma); joint 1 moves 1e-4 rad (well inside).
  Eigen::VectorXd z(2);
  z << 0.1, 1e-4;
  const double s1 = f.PredictedStd(0.02)[1];
  const double pred1 = f.PredictedQ(0.02)[1];
  f.Update(z, sd, 0.02);
  EXPECT_DOUBLE_EQ(f.q()[0], 0.1);              // restarted at the fit
  EXPECT_DOUBLE_EQ(f.velocity()[0], 2.0);       // 0.1 / 0.01 = 10 rad/s, clamped to 2
  EXPECT_NEAR(f.q_std()[0], 1e-3, 1e-15);       // the fit's own std
  const double k = s1 * s1 / (s1 * s1 + 1e-6);  // Kalman gain of the fused joint
  EXPECT_NEAR(f.q()[1], pred1 + k * (1e-4 - pred1), 1e-15);
}
