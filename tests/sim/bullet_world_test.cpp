#include "sim/physics/bullet_world.hpp"

#include "bullet_test_fixture.hpp"
#include "sim/physics/body_layout.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>

namespace armsight::sim::test_bullet {
namespace {

// ---- the body layout (merging fixed frames, principal frames) ----

TEST_F(BulletWorldTest, LayoutMergesFixedFramesAndKeepsMassProperties) {
  const RobotModel& r = WithGripper();
  const BodyLayout L = MakeBodyLayout(r);
  ASSERT_EQ(L.bodies.size(), 7u);  // base + one per moving joint
  const int b6 = L.body_of_link[r.LinkIndex("link_6")];
  for (const char* name : {"flange", "tool0", "gripper_base", "gripper_tcp"}) {
    EXPECT_EQ(L.body_of_link[r.LinkIndex(name)], b6) << name;
  }
  double total = 0;
  for (const RigidBody& b : L.bodies) total += b.mass;
  EXPECT_NEAR(total, r.TotalMass(), 1e-12);
  const LinkPoses T = ForwardKinematics(r, Eigen::VectorXd::Zero(6));
  for (size_t bi = 0; bi < L.bodies.size(); ++bi) {
    const RigidBody& b = L.bodies[bi];
    // Independent route: inertia about the body frame origin, summed from the URDF links via
    // their FK poses, against the principal frame's diag inertia moved to that origin.
    Eigen::Matrix3d I_origin = Eigen::Matrix3d::Zero();
    double mass = 0;
    for (size_t l = 0; l < r.links.size(); ++l) {
      if (L.body_of_link[l] != static_cast<int>(bi)) continue;
      const Eigen::Isometry3d T_body_link = T[b.link].inverse() * T[l];
      EXPECT_LT((T_body_link.matrix() - L.T_body_link[l].matrix()).norm(), 1e-12);
      const Inertial& in = r.links[l].inertial;
      const Eigen::Vector3d c = T_body_link * in.com;
      const Eigen::Matrix3d R = T_body_link.linear();
      I_origin += R * in.inertia * R.transpose() +
                  in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      mass += in.mass;
    }
    const Eigen::Matrix3d R = b.T_body_principal.linear();
    const Eigen::Vector3d C = b.T_body_principal.translation();
    EXPECT_NEAR(R.determinant(), 1, 1e-12);
    const Eigen::Matrix3d I_check =
        R * b.principal_inertia.asDiagonal() * R.transpose() +
        mass * (C.squaredNorm() * Eigen::Matrix3d::Identity() - C * C.transpose());
    EXPECT_LT((I_check - I_origin).norm(), 1e-12) << r.links[b.link].name;
  }
  // The gripper's shells belong to the link_6 body and are labelled with the gripper link.
  int gripper_shells = 0;
  for (const CollisionShell& s : L.bodies[b6].shells)
    gripper_shells += s.link == r.LinkIndex("gripper_base");
  EXPECT_EQ(gripper_shells,
            static_cast<int>(SplitShells(r.links[r.LinkIndex("gripper_base")].collision).size()));
  EXPECT_GT(gripper_shells, 0);
}

TEST_F(BulletWorldTest, DiagonaliseGivesARotationAndAscendingMoments) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    Eigen::Matrix3d A;
    for (int k = 0; k < 9; ++k) A(k / 3, k % 3) = u(rng);
    const Eigen::Matrix3d I = A * A.transpose();
    Eigen::Matrix3d R;
    Eigen::Vector3d m;
    Diagonalise(I, &R, &m);
    EXPECT_NEAR(R.determinant(), 1, 1e-12);
    EXPECT_LT((R * m.asDiagonal() * R.transpose() - I).norm(), 1e-12);
    EXPECT_LE(m[0], m[1]);
    EXPECT_LE(m[1], m[2]);
  }
}

// ---- kinematic mode ----

TEST_F(BulletWorldTest, KinematicModePlaysCommandsBackExactly) {
  const RobotModel& r = WithGripper();
  Environment env;
  env.table.enabled = false;  // random poses would dip into it; contacts are not the point here
  BulletWorld w(r, env, Kinematic());
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  double bullet_error = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::VectorXd q = RandomConfiguration(r, rng);
    Eigen::VectorXd qd(6);
    for (int k = 0; k < 6; ++k) qd[k] = n(rng);
    w.Step(q, qd);
    ASSERT_EQ(w.steps(), i + 1);
    EXPECT_EQ(w.time(), (i + 1) * 0.001);
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(w.JointPositions()[k], q[k]);  // bit for bit
      EXPECT_EQ(w.JointVelocities()[k], qd[k]);
    }
    EXPECT_EQ(w.JointTorques(), Zero());
    const LinkPoses fk = ForwardKinematics(r, q);
    ASSERT_LE(MaxPoseError(w.LinkPosesWorld(), fk), 1e-9);
    // Bullet's own link frames, through the principal-frame offsets and merged fixed frames,
    // are the URDF frames to double precision (bullet-float64): the multibody is built right.
    bullet_error = std::max(bullet_error, MaxPoseError(w.BulletLinkPosesWorld(), fk));
  }
  std::printf("[ measured ] Bullet link frames vs FK, 300 random q: max |dT| %.2e\n", bullet_error);
  EXPECT_LT(bullet_error, 2e-14);  // measured 1.7e-15
}

// ---- dynamics ----

TEST_F(BulletWorldTest, PositionControlTracksUnderGravity) {
  const RobotModel& r = Robot();
  BulletWorld w(r, Environment{}, WorldConfig{});
  const double dt = w.config().physics_dt;
  // Slow sine on every joint (0.5 rad, 0.16 Hz), reference given for the end of each step.
  double ramp_error = 0;
  for (int i = 1; i <= 3000; ++i) {
    const double t = i * dt;
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.5 * std::sin(t));
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(6, 0.5 * std::cos(t));
    w.Step(q, qd);
    if (t > 0.2) ramp_error = std::max(ramp_error, (w.JointPositions() - q).cwiseAbs().maxCoeff());
  }
  // A step of every joint to a gravity-loaded pose (upper arm forward, forearm level).
  Eigen::VectorXd target(6);
  target << 0.4, 1.0, -0.8, 0.3, 0.9, -0.5;
  for (int i = 0; i < 1500; ++i) w.Step(target, Zero());
  const double steady_error = (w.JointPositions() - target).cwiseAbs().maxCoeff();
  std::printf(
      "[ measured ] tracking: sine max |e| %.2e rad, step steady state %.2e rad, "
      "holding torque joint 2 %.1f N m\n",
      ramp_error, steady_error, w.JointTorques()[1]);
  // Physics, not rounding: the motors' tracking lag and what is left of the step after 1.5 s.
  EXPECT_LT(ramp_error, 2.5e-5);                                // measured 2.25e-6 rad
  EXPECT_LT(steady_error, 6e-9);                                // measured 5.6e-10 rad
  EXPECT_GT(std::abs(w.JointTorques()[1]), 10);                 // gravity is really being held
  EXPECT_LT(w.JointVelocities().cwiseAbs().maxCoeff(), 6e-13);  // measured 5.5e-14 rad/s
  // The reported link poses are FK of the reported joint positions (measured: exactly), and
  // Bullet's own link frames agree to rounding (measured 7.8e-16).
  EXPECT_LE(MaxPoseError(w.LinkPosesWorld(), ForwardKinematics(r, w.JointPositions())), 1e-14);
  EXPECT_LE(MaxPoseError(w.BulletLinkPosesWorld(), w.LinkPosesWorld()), 1e-14);
  EXPECT_TRUE(w.TakeContacts().empty());
}

TEST_F(BulletWorldTest, HoldingTorquesEqualGravityTorquesFromTheUrdf) {
  const RobotModel& r = WithGripper();
  BulletWorld w(r, Environment{}, WorldConfig{});
  Eigen::VectorXd q(6);
  q << 0.3, 0.9, -0.6, 0.7, 1.1, 0.4;
  w.Reset(q);
  for (int i = 0; i < 300; ++i) w.Step(q, Zero());
  // Static equilibrium: tau = -sum_i J_com_i^T m_i g, from FK and the URDF inertials.
  const LinkPoses T = ForwardKinematics(r, q);
  const Eigen::Vector3d g = w.config().gravity;
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(6);
  for (size_t l = 0; l < r.links.size(); ++l) {
    const Inertial& in = r.links[l].inertial;
    if (in.mass <= 0) continue;
    const Eigen::Vector3d c = T[l] * in.com;
    expected -= PointJacobian(r, T, static_cast<int>(l), c).transpose() * (in.mass * g);
  }
  const Eigen::VectorXd tau = w.JointTorques();
  std::printf("[ measured ] holding torque error %.2e N m (expected joint 2: %.3f N m)\n",
              (tau - expected).cwiseAbs().maxCoeff(), expected[1]);
  // Measured 5.1e-9 N m after 300 steps of settling (the motor solver's residual, not rounding).
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(tau[k], expected[k], 5e-8) << k;
}

TEST_F(BulletWorldTest, SpeedAndTorqueStayWithinTheLimits) {
  const RobotModel& r = Robot();
  Environment env;
  env.table.enabled = false;
  BulletWorld w(r, env, WorldConfig{});
  const Eigen::VectorXd vmax = Speed(r), effort = Effort(r);
  Eigen::VectorXd from = 0.8 * r.LowerLimits(), to = 0.8 * r.UpperLimits();
  from[1] = -0.5;  // shoulder and elbow stay near upright: no self-contact on the way
  to[1] = 0.5;
  from[2] = to[2] = 0;
  w.Reset(from);
  double speed_ratio = 0, torque_ratio = 0;
  for (int i = 0; i < 2500; ++i) {
    // A far target with a feed-forward three times the limit, then the target alone.
    w.Step(to, i < 1500 ? Eigen::VectorXd(3 * vmax) : Zero());
    speed_ratio =
        std::max(speed_ratio, w.JointVelocities().cwiseAbs().cwiseQuotient(vmax).maxCoeff());
    torque_ratio =
        std::max(torque_ratio, w.JointTorques().cwiseAbs().cwiseQuotient(effort).maxCoeff());
  }
  std::printf("[ measured ] max |qd|/limit %.6f, max |tau|/effort %.9f\n", speed_ratio,
              torque_ratio);
  // The clamps hold to rounding (measured: speed 1 + 1.5e-12, torque exactly 1).
  EXPECT_LE(speed_ratio, 1 + 1.5e-11);
  EXPECT_GE(speed_ratio, 0.999);  // the clamp was reached
  EXPECT_LE(torque_ratio, 1 + 1e-14);
  EXPECT_GE(torque_ratio, 0.999);                                     // and the torque saturated
  EXPECT_LT((w.JointPositions() - to).cwiseAbs().maxCoeff(), 5e-12);  // measured 5.3e-13 rad
}

TEST_F(BulletWorldTest, VelocityControlStopsAtTheJointLimits) {
  const RobotModel& r = Robot();
  Environment env;
  env.table.enabled = false;
  BulletWorld w(r, env, WorldConfig{});
  Eigen::VectorXd qd = Eigen::VectorXd::Constant(6, 10.0);
  qd[1] = qd[2] = 0;
  double overshoot = 0, speed_ratio = 0;
  for (int i = 0; i < 2000; ++i) {
    w.StepVelocity(qd);
    overshoot = std::max(overshoot, (w.JointPositions() - r.UpperLimits()).maxCoeff());
    speed_ratio =
        std::max(speed_ratio, w.JointVelocities().cwiseAbs().cwiseQuotient(Speed(r)).maxCoeff());
  }
  std::printf("[ measured ] joint limit overshoot %.2e rad\n", overshoot);
  // The motor stops at the limit when its torque can brake in one step; joint 1 (whole arm,
  // 100 N m) cannot at 4.4 rad/s and the limit constraint catches it: measured 0.66 mrad.
  EXPECT_LT(overshoot, 2e-3);
  EXPECT_LE(speed_ratio, 1.01);  // measured 1 + 9e-4: the limit constraint's impulse, physics
  // Then held at the limit to rounding (measured 1.8e-15 rad).
  for (int k : {0, 3, 4, 5}) EXPECT_NEAR(w.JointPositions()[k], r.UpperLimits()[k], 2e-14) << k;
  // Kinematic mode integrates and stops at the limits too.
  BulletWorld k(r, env, Kinematic());
  for (int i = 0; i < 2000; ++i) k.StepVelocity(qd);
  for (int j : {0, 3, 4, 5}) EXPECT_EQ(k.JointPositions()[j], r.UpperLimits()[j]) << j;
}

TEST_F(BulletWorldTest, RunsAreDeterministicBitForBitAlsoAfterReset) {
  const RobotModel& r = Robot();
  Environment env;
  const Obstacle box = BoxInThePath();
  env.obstacles.push_back(box);
  const auto run = [&](BulletWorld& w) {
    std::vector<double> trace;
    for (int i = 1; i <= 1500; ++i) {
      Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3 * std::sin(i * 0.002));
      q[0] = std::min(0.001 * i, 1.0);
      w.Step(q, Zero());
      const Eigen::VectorXd p = w.JointPositions(), v = w.JointVelocities(), tau = w.JointTorques();
      trace.insert(trace.end(), p.data(), p.data() + 6);
      trace.insert(trace.end(), v.data(), v.data() + 6);
      trace.insert(trace.end(), tau.data(), tau.data() + 6);
      for (const auto& e : w.TakeContacts()) trace.push_back(e.depth_m);
    }
    return trace;
  };
  BulletWorld w1(r, env, WorldConfig{}), w2(r, env, WorldConfig{});
  const std::vector<double> a = run(w1), b = run(w2);
  ASSERT_GT(a.size(), 1500u * 18);  // contacts happened
  EXPECT_TRUE(a == b);
  w1.Reset(Zero());
  EXPECT_TRUE(run(w1) == a);
}

TEST_F(BulletWorldTest, StepTime) {
  BulletWorld w(WithGripper(), Environment{}, WorldConfig{});
  const int n = 2000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 1; i <= n; ++i)
    w.Step(Eigen::VectorXd::Constant(6, 0.3 * std::sin(i * 0.001)),
           Eigen::VectorXd::Constant(6, 0.3 * std::cos(i * 0.001)));
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
  BulletWorld k(WithGripper(), Environment{}, Kinematic());
  const auto t1 = std::chrono::steady_clock::now();
  for (int i = 1; i <= n; ++i)
    k.Step(Eigen::VectorXd::Constant(6, 0.3 * std::sin(i * 0.001)), Zero());
  const double us_k =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t1).count() / n;
  std::printf(
      "[ measured ] IRB 120 + gripper, table: %.1f us per dynamic step, %.1f us per kinematic "
      "step\n",
      us, us_k);
  RecordProperty("dynamic_step_us", std::to_string(us));
  EXPECT_LT(us, 1000);  // real time at 1 kHz with room to spare (loose: shared CI cores)
}

// ---- input checking ----

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) { return e.what(); }
  return "";
}

TEST_F(BulletWorldTest, ConfigValidationMessages) {
  const auto message = [](void (*edit)(WorldConfig&)) {
    WorldConfig c;
    edit(c);
    return ErrorOf([&] { c.ValidateOrThrow(); });
  };
  EXPECT_EQ(message([](WorldConfig& c) { c.physics_dt = 0; }),
            "physics.dt_s: expected in [1e-06, 1], got 0");
  EXPECT_EQ(message([](WorldConfig& c) { c.position_gain = 2500; }),
            "physics.position_gain: expected < 2 / dt_s = 2000 1/s, got 2500");
  EXPECT_EQ(message([](WorldConfig& c) { c.position_gain = -1; }),
            "physics.position_gain: expected >= 0, got -1");
  EXPECT_EQ(message([](WorldConfig& c) { c.solver_iterations = 0; }),
            "physics.solver_iterations: expected in [1, 10000], got 0");
  EXPECT_EQ(message([](WorldConfig& c) { c.collision_margin = 0; }),
            "physics.collision_margin: expected > 0, got 0");
  EXPECT_EQ(message([](WorldConfig& c) { c.gravity.z() = NAN; }),
            "physics.gravity[2]: expected a finite number, got nan");
  EXPECT_EQ(message([](WorldConfig& c) { c.default_max_effort = 0; }),
            "physics.default_max_effort: expected > 0, got 0");
  EXPECT_EQ(message([](WorldConfig&) {}), "");

  // The constructor validates config and environment.
  WorldConfig bad;
  bad.physics_dt = -0.001;
  EXPECT_EQ(ErrorOf([&] { BulletWorld(Robot(), Environment{}, bad); }),
            "physics.dt_s: expected in [1e-06, 1], got -0.001");
  Environment env;
  env.occluders.push_back({"link_2", Shape::Sphere(0.1), {Keyframe{}}});
  EXPECT_EQ(
      ErrorOf([&] { BulletWorld(Robot(), env, WorldConfig{}); }),
      "environment.occluders[0].name: expected a name that is not a robot link, got \"link_2\"");
  env.occluders[0].name = "ball";
  env.occluders[0].shape.radius = 0;
  EXPECT_EQ(ErrorOf([&] { BulletWorld(Robot(), env, WorldConfig{}); }),
            "environment.occluders[0].radius: expected > 0, got 0");
}

TEST_F(BulletWorldTest, CommandValidationNamesTheJoint) {
  BulletWorld w(Robot(), Environment{}, WorldConfig{});
  EXPECT_EQ(ErrorOf([&] { w.Step(Eigen::VectorXd::Zero(5), Zero()); }),
            "q_cmd: expected 6 values, got 5");
  EXPECT_EQ(ErrorOf([&] { w.Step(Zero(), Eigen::VectorXd::Zero(7)); }),
            "qd_cmd: expected 6 values, got 7");
  Eigen::VectorXd q = Zero();
  q[2] = 1.5;
  EXPECT_EQ(ErrorOf([&] { w.Step(q, Zero()); }),
            "q_cmd[2] (joint_3): expected a value within the limits [-1.91986, 1.22173], got 1.5");
  EXPECT_EQ(ErrorOf([&] { w.Reset(q); }),
            "q0[2] (joint_3): expected a value within the limits [-1.91986, 1.22173], got 1.5");
  Eigen::VectorXd qd = Zero();
  qd[4] = INFINITY;
  EXPECT_EQ(ErrorOf([&] { w.StepVelocity(qd); }),
            "qd_cmd[4] (joint_5): expected a finite value, got inf");
  EXPECT_EQ(w.steps(), 0);          // nothing was stepped
  q[2] = Robot().UpperLimits()[2];  // exactly at the limit is fine
  EXPECT_EQ(ErrorOf([&] { w.Step(q, Zero()); }), "");
}

}  // namespace
}  // namespace armsight::sim::test_bullet
