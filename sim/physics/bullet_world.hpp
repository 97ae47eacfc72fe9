#pragma once
/// @file The simulated robot and its environment in Bullet: the RobotModel as a fixed-base
/// btMultiBody with joint motors and limits, the table, obstacles and moving occluders, and the
/// contacts between them. Bullet stays behind this header (the sim library links it privately).
///
/// Control. Every Step is one physics step of WorldConfig::physics_dt, independent of any camera
/// rate; (q_cmd, qd_cmd) is the reference for the end of the step. Position control: velocity
/// target v = qd_cmd + position_gain (q_cmd - qd_cmd dt - q) (P on the error at the step's
/// start, velocity feed-forward), clamped to the joint's velocity limit and to the window that
/// keeps the step inside the position limits, realised by Bullet's implicit velocity motor (a
/// constraint row solved together with limits and contacts, stable for any link inertia) whose
/// impulse is clamped to effort x dt, i.e. the torque to the joint's effort limit. Where the
/// torque cannot brake in time, Bullet's joint-limit constraint stops the joint (it acts only
/// past a limit). Velocity control: the same motor with v = qd_cmd, same clamps. Kinematic
/// mode: no dynamics; the joints are set to the command each step; collisions still detected.
///
/// Contacts. Reported for robot–environment and robot self-contact, not for links that share a
/// joint (parent–child bodies: they touch at the joint by design), not for links fixed to each
/// other, and not for the base against the table it is bolted to. An event is reported once per
/// physics step for every pair of bodies (URDF links / objects) in contact (penetration depth
/// > 0), at its deepest point; `onset` marks the first step of a contact. Robot shapes: convex
/// hulls of the collision mesh's shells (SplitShells); environment shapes: Bullet primitives.
/// Kinematic mode: contacts of exactly the commanded configuration (event.time = time()), the
/// depth is the geometric penetration; Reset also checks the initial configuration. Dynamic
/// mode: Bullet finds contacts before it integrates, so an event describes the configuration
/// at the start of the step (event.time = time() - physics_dt after the Step); the contact
/// response pushes bodies apart, so depths stay at the solver's residual (~1e-6 m) while the
/// contact force holds the arm back. Moving occluders are kinematic bodies (infinite mass):
/// they push the arm aside.
///
/// Precision. sim links pkg-config `bullet`, Debian's single-precision build: joint states are
/// floats (Bullet's link frames match FK to ~5e-7). LinkPosesWorld() is the double-precision FK
/// of JointPositions(), and in kinematic mode JointPositions() is the commanded q itself, bit
/// for bit. The code is unchanged with `bullet-float64` (BT_USE_DOUBLE_PRECISION; ~1e-15).
/// Runs are deterministic: the same inputs give the same trajectory bit for bit, also after
/// Reset (which rebuilds the world).

#include "robots/kinematics.hpp"
#include "config/field.hpp"
#include "robots/robot_model.hpp"
#include "sim/world/environment.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace armsight::sim {

struct WorldConfig {
  double physics_dt = 0.001;  ///< s, one physics step (1 kHz)
  /// Play commanded positions back exactly instead of simulating dynamics.
  bool kinematic = false;
  Eigen::Vector3d gravity{0, 0, -9.81};  ///< m/s², world frame
  /// 1/s: position-control velocity target per unit position error (time constant 1/gain).
  /// position_gain x physics_dt must be < 2 (the discrete loop's stability bound).
  double position_gain = 100;
  /// Sequential-impulse solver iterations per step (motors, limits and contacts together).
  int solver_iterations = 50;
  /// m: Bullet's collision margin. Convex hulls are shrunk by it, so that hull + margin is the
  /// link's surface again; primitives keep their true size.
  double collision_margin = 0.001;
  /// Collide robot links with each other (non-adjacent pairs only).
  bool self_collision = true;
  /// Joints without a URDF effort (0 = not given) get this effort, N m or N.
  double default_max_effort = 1000;

  /// Throws config::ConfigError naming the field as a scenario's `physics:` section spells it
  /// ("physics.dt_s: expected > 0, got 0"; the others by their member names).
  void ValidateOrThrow() const;
};

/// The settings of a scenario's `physics:` section (mode: kinematic | dynamic, dt_s).
const std::vector<config::Field<WorldConfig>>& PhysicsFields();

struct ContactEvent {
  double time = 0;     ///< s, sim time of the configuration in which it was found
  std::string body_a;  ///< a robot link name (the lower link index when both are links)
  std::string body_b;  ///< a robot link, an obstacle or occluder, or "table"
  int link_a = -1;     ///< RobotModel::links index of body_a
  int link_b = -1;     ///< RobotModel::links index of body_b; -1 for an environment object
  double depth_m = 0;  ///< > 0, penetration at the deepest point, m
  Eigen::Vector3d position_world = Eigen::Vector3d::Zero();  ///< midpoint of the deepest pair
  bool onset = false;  ///< the pair was not in contact at the previous check
};

class BulletWorld {
 public:
  /// Validates `config` and `environment` (throws std::invalid_argument naming the field) and
  /// builds the world at Reset(home): q = 0 clamped into the joint limits.
  BulletWorld(const RobotModel& model, const Environment& environment,
              const WorldConfig& config = {});
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// Time 0, joints at q0 (inside the limits, else std::invalid_argument naming the joint) at
  /// rest, no pending contacts. Rebuilds the Bullet world, so a run after Reset repeats a run
  /// from construction bit for bit.
  void Reset(const Eigen::VectorXd& q0);

  /// One physics step under position control toward q_cmd (rad or m, inside the limits: the
  /// reference at time() + physics_dt) with velocity feed-forward qd_cmd (rad/s or m/s).
  /// Kinematic mode: q = q_cmd and qd = qd_cmd exactly. Throws std::invalid_argument for a
  /// wrong size, a non-finite value or a position outside the limits (naming the joint); a
  /// position within 1e-9 of a limit counts as inside.
  void Step(const Eigen::VectorXd& q_cmd, const Eigen::VectorXd& qd_cmd);
  /// One physics step under velocity control (qd_cmd clamped to the velocity limits; the joint
  /// limits stop the joint). Kinematic mode: q += clamped qd_cmd dt, stopped at the limits.
  void StepVelocity(const Eigen::VectorXd& qd_cmd);

  double time() const;                      ///< s since Reset
  long steps() const;                       ///< physics steps since Reset
  Eigen::VectorXd JointPositions() const;   ///< rad or m, ordered as model.q_joints
  Eigen::VectorXd JointVelocities() const;  ///< rad/s or m/s
  /// N m or N applied by each joint's motor in the last step (|tau| <= effort); zero in
  /// kinematic mode and before the first step.
  Eigen::VectorXd JointTorques() const;
  /// T_world_link of every URDF link (indexed like model.links, fixed frames included):
  /// ForwardKinematics(model, JointPositions()), world = base frame.
  LinkPoses LinkPosesWorld() const;
  /// The same frames as Bullet holds them (its link frames composed with the stored
  /// principal-frame offsets, single precision): for checking the Bullet model against FK.
  LinkPoses BulletLinkPosesWorld() const;
  /// Contacts found since the last call (or Reset), in step order; clears them.
  std::vector<ContactEvent> TakeContacts();

  const RobotModel& model() const;
  const Environment& environment() const;
  const WorldConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace armsight::sim
