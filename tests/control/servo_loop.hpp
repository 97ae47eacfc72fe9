#pragma once
/// @file The servo controller's test rig: a simulated plant (a robot whose encoders are off its
/// true joints by a fixed offset and whose joint servo follows the reference), a "tracker" that
/// reports the true joints (plus seeded noise) some frames late, and a fixture that runs the loop
/// at EGM's 250 Hz (tests/control/servo_controller_test.cpp, servo_stops_test.cpp).

#include "bundled_kinematics.hpp"
#include "control/servo_controller.hpp"
#include "robots/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>
#include <random>
#include <vector>

namespace armsight::control {

constexpr double kDeg = M_PI / 180;
constexpr double kDt = 0.004;  // 250 Hz, as EGM streams

inline Eigen::VectorXd Deg(std::initializer_list<double> d) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(d.size()));
  Eigen::Index i = 0;
  for (double x : d) v[i++] = x * kDeg;
  return v;
}

/// The robot: encoders = true joints + offset; the encoders follow the reference one cycle late
/// (tau = 0) or as a first-order servo with time constant tau.
struct Plant {
  Eigen::VectorXd encoder, offset;
  double tau = 0;
  void Step(const JointReference& ref) {
    if (tau <= 0) {
      encoder = ref.q;
    } else {
      encoder += (ref.q - encoder) * (1 - std::exp(-kDt / tau));
    }
  }
  Eigen::VectorXd True() const { return encoder - offset; }
};

/// The tracker: a frame of the true joints every `frame_every` cycles, out `latency` s later,
/// with Gaussian noise of `noise` rad (seeded).
struct FakeTracker {
  int frame_every = 8;  // 32 ms
  double latency = 0.1;
  double noise = 0;
  std::mt19937 rng{7};
  std::deque<std::pair<double, Eigen::VectorXd>> pending;
  bool has = false;
  double time = 0;
  Eigen::VectorXd q;

  void Capture(double t, const Eigen::VectorXd& q_true) {
    std::normal_distribution<double> n(0, noise);
    Eigen::VectorXd z = q_true;
    if (noise > 0)
      for (Eigen::Index j = 0; j < z.size(); ++j) z[j] += n(rng);
    pending.emplace_back(t, z);
  }
  void Advance(double t) {
    while (!pending.empty() && pending.front().first + latency <= t + 1e-9) {
      has = true;
      time = pending.front().first;
      q = pending.front().second;
      pending.pop_front();
    }
  }
};

struct Cycle {
  double t = 0;
  ServoInput in;
  ServoCommand cmd;
  Eigen::VectorXd q_true;  // after the cycle's reference was followed
};

class ServoControllerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = &test::BundledKinematics(); }

  static Eigen::VectorXd Start() { return Deg({0, 10, -10, 0, 30, 0}); }
  static Eigen::VectorXd Offset() { return Deg({2, -2, 1.5, -1, 2, -2}); }

  ServoConfig Config(const Eigen::VectorXd& target) const {
    ServoConfig c;
    c.target_q = target;
    return c;
  }

  /// Runs `cycles` control cycles from rest at Start(); `hook` may edit each input.
  std::vector<Cycle> Run(ServoController& ctrl, Plant& plant, FakeTracker& tracker, int cycles,
                         const std::function<void(int, ServoInput&)>& hook = {}) const {
    plant.encoder = Start();
    if (plant.offset.size() == 0) plant.offset = Offset();
    JointFeedback start{0, plant.encoder, Eigen::VectorXd::Zero(6)};
    ctrl.Reset(start);
    std::vector<Cycle> log;
    for (int k = 1; k <= cycles; ++k) {
      Cycle c;
      c.t = k * kDt;
      if (k % tracker.frame_every == 0) tracker.Capture(c.t, plant.True());
      tracker.Advance(c.t);
      c.in.time = c.t;
      c.in.feedback = {c.t, plant.encoder, Eigen::VectorXd::Zero(6)};
      c.in.has_estimate = tracker.has;
      if (tracker.has) {
        c.in.q_estimate = tracker.q;
        c.in.q_std = Eigen::VectorXd::Constant(6, 0.1 * kDeg);
        c.in.estimate_time = tracker.time;
      }
      if (hook) hook(k, c.in);
      c.cmd = ctrl.Update(c.in);
      plant.Step(c.cmd.reference);
      c.q_true = plant.True();
      log.push_back(std::move(c));
    }
    return log;
  }

  static inline const RobotModel* robot_ = nullptr;
};

}  // namespace armsight::control
