#pragma once
/// @file Temporal fusion of the articulated tracker's per-frame fits: per joint, a constant-
/// velocity Kalman filter (state q, q̇; white-noise acceleration), its measurement the frame's
/// fitted angle with the fit's own std. The prediction starts the next fit.
///
/// A measurement whose innovation ν = z - q̂ fails the gate ν² > g² (pqq + r) contradicts the
/// constant-velocity model (the joint accelerated far more than the process noise allows): the
/// joint is restarted from the measurement, its velocity from the finite difference to the
/// previous estimate, instead of letting the filter lag behind a fast manoeuvre.
///
/// Optionally (set_still_model) each joint runs two such filters, an interacting multiple model
/// (IMM; Bar-Shalom, Li & Kirubarajan, "Estimation with Applications to Tracking and
/// Navigation", 2001, Sec. 11.6): the one above and a "still" one with a much smaller process
/// noise, mixed by their likelihoods. A joint at rest (or moving steadily) is then averaged over
/// many frames; one that starts to move makes the still model's innovations unlikely, and the
/// moving model takes over within a frame or two.

#include <Eigen/Core>

#include <vector>

namespace armsight::tracker {

class JointFilter {
 public:
  /// `acceleration_std`: rad/s², the white-noise acceleration (process noise);
  /// `initial_velocity_std`: rad/s, the velocity uncertainty after a (re)start.
  /// `gate_sigma`: the innovation gate g in standard deviations (+inf: never restart).
  JointFilter(double acceleration_std = 3.0, double initial_velocity_std = 3.0,
              double gate_sigma = 4.0)
      : accel_std_(acceleration_std), v0_std_(initial_velocity_std), gate_(gate_sigma) {}

  /// A joint that gets no information (an infinite std or a NaN measurement: a joint the data
  /// cannot see) does not keep its velocity for ever: it decays as exp(-dt / tau) (the joint
  /// comes to rest where the motion model last saw it going; a velocity held across a long blind
  /// spell runs the estimate into the joint limit). tau <= 0 or +inf: no decay.
  void set_unobserved_velocity_decay(double tau_s) { tau_ = tau_s; }
  /// Adds the still model: white-noise acceleration `acceleration_std` (rad/s², below the
  /// moving model's), each model kept with probability exp(-dt / switch_time_s) per step.
  /// acceleration_std <= 0: one model (the default). Takes effect at the next Reset.
  void set_still_model(double acceleration_std, double switch_time_s) {
    still_std_ = acceleration_std;
    switch_s_ = switch_time_s;
  }
  /// Joint speed limits, rad/s (≤ 0 or +inf: none): a restart's velocity is clamped to them.
  void set_max_velocity(const Eigen::VectorXd& max_velocity) { vmax_ = max_velocity; }
  /// Starts at q (std `q_std` per joint), velocity 0 ± initial_velocity_std.
  void Reset(const Eigen::VectorXd& q, const Eigen::VectorXd& q_std, double t);
  bool initialised() const { return out_.q.size() > 0; }
  /// Predicted angles and their std at time t (t before the last update: no motion).
  Eigen::VectorXd PredictedQ(double t) const;
  Eigen::VectorXd PredictedStd(double t) const;
  /// Fuses a measurement z (std per joint; +inf or a NaN z: no information, prediction only) at
  /// time t (a joint without information is predicted, its velocity decaying: see
  /// set_unobserved_velocity_decay). A t before the last update (or NaN) fuses as at the last time,
  /// without motion; a step so long that the prediction's covariance overflows restarts the joint
  /// at z, at rest. A joint whose innovation fails the gate is restarted from z (a manoeuvre).
  void Update(const Eigen::VectorXd& z, const Eigen::VectorXd& z_std, double t);
  /// Restarts joint j alone at q (std q_std), velocity 0 ± initial_velocity_std: a jump that
  /// is not motion (the joint found again by a scan) must not leave a velocity behind.
  void RestartJoint(int j, double q, double q_std);
  const Eigen::VectorXd& q() const { return out_.q; }
  const Eigen::VectorXd& velocity() const { return out_.v; }
  /// Posterior std of the velocities.
  Eigen::VectorXd velocity_std() const { return out_.Pvv.cwiseSqrt(); }
  /// The process noise (rad/s²): the moving model's, or with the still model the RMS of the two
  /// weighted by their probabilities, over the joints.
  double acceleration_std() const;
  /// Per joint, the probability of the still model (0 without one).
  Eigen::VectorXd still_probability() const;
  /// Posterior std of the angles.
  Eigen::VectorXd q_std() const { return out_.Pqq.cwiseSqrt(); }
  double time() const { return t_; }

 private:
  /// Per joint: angle, velocity and the 2x2 covariance's entries.
  struct State {
    Eigen::VectorXd q, v, Pqq, Pqv, Pvv;
  };
  void Combine();  // out_ from the models and their probabilities
  double accel_std_, v0_std_, gate_;
  double still_std_ = 0, switch_s_ = 0.5;
  std::vector<double> sigma_;  // per model, the acceleration std (the moving model first)
  std::vector<State> models_;
  std::vector<Eigen::VectorXd> mu_;  // per model, per joint, its probability
  State out_;                        // the combined estimate
  Eigen::VectorXd vmax_;
  double tau_ = 0;
  double t_ = 0;
};

}  // namespace armsight::tracker
