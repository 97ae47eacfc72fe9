// BulletWorld contact events: none at home, self-contact, obstacles, moving occluders, onset.
#include "sim/physics/bullet_world.hpp"

#include "bullet_test_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace armsight::sim::test_bullet {
namespace {

class BulletWorldContacts : public BulletWorldTest {};

TEST_F(BulletWorldContacts, NoContactsAtHomeAndTheBaseIsNotInContactWithItsTable) {
  for (bool kinematic : {true, false}) {
    WorldConfig c;
    c.kinematic = kinematic;
    BulletWorld w(Robot(), Environment{}, c);
    for (int i = 0; i < 500; ++i) w.Step(Zero(), Zero());
    EXPECT_TRUE(w.TakeContacts().empty()) << "kinematic " << kinematic;
    // Measured: 0 kinematic, 5.7e-12 rad dynamic (the motors hold home against gravity).
    EXPECT_LT((w.JointPositions() - Zero()).cwiseAbs().maxCoeff(), 6e-11);
  }
  // A box through the base is reported (the base only ignores the table it stands on).
  Environment env;
  Obstacle box;
  box.name = "crate";
  box.shape = Shape::Box({0.1, 0.1, 0.1});
  box.T_world_object.translation() = Eigen::Vector3d(-0.1, 0, 0.05);
  env.obstacles.push_back(box);
  for (bool kinematic : {true, false}) {
    WorldConfig c;
    c.kinematic = kinematic;
    BulletWorld w(Robot(), env, c);
    for (int i = 0; i < 10; ++i) w.Step(Zero(), Zero());
    const auto events = w.TakeContacts();
    // One per step; kinematic mode also checks the configuration Reset set.
    ASSERT_EQ(events.size(), kinematic ? 11u : 10u) << "kinematic " << kinematic;
    EXPECT_TRUE(events[0].onset);
    EXPECT_FALSE(events[1].onset);
    EXPECT_EQ(Pairs(events),
              (std::set<std::pair<std::string, std::string>>{{"base_link", "crate"}}));
    EXPECT_TRUE(w.JointPositions().allFinite());
  }
}

TEST_F(BulletWorldContacts, FoldedArmCollidesWithItself) {
  const RobotModel& r = Robot();
  BulletWorld w(r, Environment{}, Kinematic());
  // Elbow at its upper limit with the wrist folded back: the tool flange folds into link_1.
  Eigen::VectorXd fold = Zero();
  fold << 0, 0.8, r.UpperLimits()[2], 0, 1.9, 0;
  // Shoulder at its back limit, elbow bent: the upper arm's elbow housing (link_3) hits the base.
  Eigen::VectorXd back = Zero();
  back << 0, r.LowerLimits()[1], -0.9, 0, 0, 0;
  w.TakeContacts();
  w.Step(fold, Zero());
  auto events = w.TakeContacts();
  EXPECT_EQ(Pairs(events), (std::set<std::pair<std::string, std::string>>{{"link_1", "link_5"},
                                                                          {"link_1", "link_6"}}));
  for (const auto& e : events) {
    EXPECT_GT(e.depth_m, 0.005) << e.body_a << "-" << e.body_b;
    EXPECT_EQ(e.link_a, r.LinkIndex(e.body_a));
    EXPECT_EQ(e.link_b, r.LinkIndex(e.body_b));
    EXPECT_TRUE(e.onset);
  }
  w.Step(back, Zero());
  events = w.TakeContacts();
  EXPECT_EQ(Pairs(events),
            (std::set<std::pair<std::string, std::string>>{{"base_link", "link_3"}}));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_GT(events[0].depth_m, 0.02);

  // Without self-collision nothing is reported.
  WorldConfig c = Kinematic();
  c.self_collision = false;
  BulletWorld quiet(r, Environment{}, c);
  quiet.Step(fold, Zero());
  quiet.Step(back, Zero());
  EXPECT_TRUE(quiet.TakeContacts().empty());
}

TEST_F(BulletWorldContacts, EventsNameTheMergedLinkThatWasHit) {
  // The gripper is merged into link_6's Bullet body; its shells keep their URDF link, so a part
  // across the fingers is reported against gripper_base, not link_6. Home pose: the fingers
  // reach x = 0.414..0.474 at |y| = 0.022..0.034, z = 0.622..0.638.
  const RobotModel& r = WithGripper();
  const auto events_with = [&](const Eigen::Vector3d& size) {
    Environment env;
    Obstacle part;
    part.name = "part";
    part.shape = Shape::Box(size);
    part.T_world_object.translation() = Eigen::Vector3d(0.445, 0, 0.63);
    env.obstacles.push_back(part);
    BulletWorld w(r, env, Kinematic());
    return w.TakeContacts();  // Reset checked the home pose
  };
  const auto across = events_with({0.03, 0.06, 0.04});
  EXPECT_EQ(Pairs(across),
            (std::set<std::pair<std::string, std::string>>{{"gripper_base", "part"}}));
  ASSERT_EQ(across.size(), 1u);
  EXPECT_EQ(across[0].link_a, r.LinkIndex("gripper_base"));
  EXPECT_TRUE(across[0].onset);
  EXPECT_EQ(across[0].time, 0);
  // 0.03 - 0.022 into each finger; loose: Bullet's collision margin (about 1 mm on convex hulls)
  // shifts the reported depth.
  EXPECT_NEAR(across[0].depth_m, 0.008, 0.001);
  // Between the fingers nothing touches: each shell is its own hull (no hull of the whole
  // gripper closing the gap).
  EXPECT_TRUE(events_with({0.03, 0.04, 0.04}).empty());
}

TEST_F(BulletWorldContacts, ContactsAreReportedEveryStepWithOnsetMarked) {
  // Kinematic sweeps of joint 1 through the box and back, twice: four passes of link_4.
  Environment env;
  env.obstacles.push_back(BoxInThePath());
  BulletWorld w(Robot(), env, Kinematic());
  int steps_in_contact = 0, entries = 0;
  bool was_in_contact = false;
  for (int i = 1; i <= 2400; ++i) {
    Eigen::VectorXd q = Zero();
    q[0] = 1.2 * std::abs(std::sin(M_PI * i / 1200.0));  // 0 -> 1.2 -> 0 -> 1.2 -> 0
    w.Step(q, Zero());
    const auto events = w.TakeContacts();
    ASSERT_LE(events.size(), 1u);  // one pair, one event per step
    const bool in_contact = !events.empty();
    if (in_contact) {
      const ContactEvent& e = events[0];
      EXPECT_EQ(e.body_a, "link_4");
      EXPECT_EQ(e.body_b, "box");
      EXPECT_EQ(e.link_b, -1);
      EXPECT_EQ(e.time, w.time());  // kinematic: the commanded configuration of this step
      EXPECT_EQ(e.onset, !was_in_contact) << "step " << i;
      ++steps_in_contact;
      entries += e.onset;
    }
    was_in_contact = in_contact;
  }
  EXPECT_EQ(entries, 4);
  EXPECT_GT(steps_in_contact, 4 * 50);
}

TEST_F(BulletWorldContacts, BoxInThePathStopsTheArmAndIsReported) {
  const RobotModel& r = Robot();
  Environment env;
  const Obstacle box = BoxInThePath();
  env.obstacles.push_back(box);
  BulletWorld w(r, env, WorldConfig{});
  std::vector<ContactEvent> events;
  for (int i = 1; i <= 2500; ++i) {
    Eigen::VectorXd q = Zero(), qd = Zero();
    q[0] = std::min(0.5 * i * 0.001, 1.2);  // joint 1 sweeps toward 1.2 rad at 0.5 rad/s
    qd[0] = q[0] < 1.2 ? 0.5 : 0;
    w.Step(q, qd);
    for (auto& e : w.TakeContacts()) {
      EXPECT_NEAR(e.time, w.time() - 0.001, 1e-12);  // dynamic: the configuration at the step start
      events.push_back(e);
    }
  }
  ASSERT_FALSE(events.empty());
  const ContactEvent& first = events.front();
  EXPECT_TRUE(first.onset);
  EXPECT_EQ(first.body_a, "link_4");
  EXPECT_EQ(first.body_b, "box");
  EXPECT_EQ(first.link_a, r.LinkIndex("link_4"));
  double max_depth = 0;
  for (const auto& e : events) {
    EXPECT_GT(e.depth_m, 0);
    max_depth = std::max(max_depth, e.depth_m);
    // On the box: within its half size (plus a margin for the contact midpoint).
    const Eigen::Vector3d local = box.T_world_object.inverse() * e.position_world;
    EXPECT_LT(local.cwiseAbs().maxCoeff(), 0.03 + 0.005) << e.time;
  }
  // The contact lasts: the motor keeps pushing, the box holds the arm back.
  EXPECT_GT(events.size(), 1000u);
  const double onset_angle = 0.5 * first.time;            // the commanded joint-1 angle at onset
  EXPECT_NEAR(w.JointPositions()[0], onset_angle, 0.01);  // loose: the contact solver's penetration
  // Saturated against the box, exactly at the effort limit (measured: 1).
  EXPECT_LE(w.JointTorques().cwiseAbs().cwiseQuotient(Effort(r)).maxCoeff(), 1 + 1e-14);
  std::printf(
      "[ measured ] box contact: onset t = %.3f s, max depth %.2e m, joint 1 held at %.3f rad\n",
      first.time, max_depth, w.JointPositions()[0]);
}

/// Kinematic-mode oracle for the occluder test: the first time the capsule (axis segment
/// sampled, radius r) comes within r of any link mesh at the home pose, by bisection.
double OracleOnset(const RobotModel& r, const MovingOccluder& o, double t_free, double t_hit) {
  const LinkPoses T = ForwardKinematics(r, Eigen::VectorXd::Zero(6));
  std::vector<Mesh> meshes;
  for (size_t l = 0; l < r.links.size(); ++l) {
    if (!r.links[l].collision.empty()) meshes.push_back(r.links[l].collision.Transformed(T[l]));
  }
  const auto touching = [&](double t) {
    const Eigen::Isometry3d P = PathPose(o.path, t);
    for (int s = 0; s <= 40; ++s) {
      const Eigen::Vector3d p = P * Eigen::Vector3d(0, 0, o.shape.length * (s / 40.0 - 0.5));
      for (const Mesh& m : meshes) {
        if ((ClosestPointOnMesh(m, p) - p).norm() < o.shape.radius) return true;
      }
    }
    return false;
  };
  EXPECT_FALSE(touching(t_free));
  EXPECT_TRUE(touching(t_hit));
  while (t_hit - t_free > 1e-5) {
    const double mid = 0.5 * (t_free + t_hit);
    (touching(mid) ? t_hit : t_free) = mid;
  }
  return t_hit;
}

TEST_F(BulletWorldContacts, MovingCapsuleFollowsItsKeyframesAndHitsTheArm) {
  const RobotModel& r = Robot();
  // A vertical "human arm" capsule crossing in front of the forearm along y: 0.8 m in 0.8 s,
  // then it rests beyond the robot.
  MovingOccluder arm;
  arm.name = "human_arm";
  arm.shape = Shape::Capsule(0.03, 0.2);
  Keyframe a, b;
  a.time = 0.1;
  a.position = Eigen::Vector3d(0.2, -0.4, 0.63);
  b.time = 0.9;
  b.position = Eigen::Vector3d(0.2, 0.4, 0.63);
  arm.path = {a, b};
  Environment env;
  env.occluders.push_back(arm);

  BulletWorld k(r, env, Kinematic());
  std::vector<ContactEvent> events;
  for (int i = 0; i < 1200; ++i) {
    k.Step(Zero(), Zero());
    for (auto& e : k.TakeContacts()) events.push_back(e);
  }
  ASSERT_FALSE(events.empty());
  const double oracle = OracleOnset(r, arm, 0.1, 0.5);
  const ContactEvent& first = events.front();
  std::printf(
      "[ measured ] capsule onset: Bullet %.3f s, mesh-distance oracle %.4f s, first link %s\n",
      first.time, oracle, first.body_a.c_str());
  EXPECT_TRUE(first.onset);
  EXPECT_EQ(first.body_b, "human_arm");
  // The capsule moves 1 mm per step: onset within two steps of the oracle.
  EXPECT_NEAR(first.time, oracle, 0.002);
  // Every event lies on the capsule at the time it was reported (it follows the keyframes).
  for (const auto& e : events) {
    const Eigen::Isometry3d P = PathPose(arm.path, e.time);
    const Eigen::Vector3d local = P.inverse() * e.position_world;
    const double axis_distance = std::hypot(local.x(), local.y());
    EXPECT_LT(axis_distance, arm.shape.radius + 1e-3) << e.time;
    EXPECT_GT(axis_distance, arm.shape.radius - e.depth_m - 1e-3) << e.time;
  }
  // It passes: contacts stop once it is through (centre at y > ~0.2 by t = 0.85 s).
  EXPECT_LT(events.back().time, 0.85);

  // Dynamic mode: the same crossing pushes the arm (the motors resist with bounded torque),
  // and the onset is found in the same configuration (reported at the step's start).
  BulletWorld d(r, env, WorldConfig{});
  std::vector<ContactEvent> dyn_events;
  double pushed = 0;
  for (int i = 0; i < 1200; ++i) {
    d.Step(Zero(), Zero());
    pushed = std::max(pushed, d.JointPositions().cwiseAbs().maxCoeff());
    for (auto& e : d.TakeContacts()) dyn_events.push_back(e);
  }
  ASSERT_FALSE(dyn_events.empty());
  EXPECT_EQ(dyn_events.front().body_b, "human_arm");
  EXPECT_NEAR(dyn_events.front().time, first.time, 0.0015);
  EXPECT_GT(pushed, 0.1);  // measured 1.19 rad: an infinite-mass occluder wins against 100 N m
  std::printf("[ measured ] capsule push: dynamic onset %.3f s, max joint deflection %.3f rad\n",
              dyn_events.front().time, pushed);
}

}  // namespace
}  // namespace armsight::sim::test_bullet
