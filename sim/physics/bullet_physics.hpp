#pragma once
/// @file Internal to the sim library (includes Bullet): what BulletWorld derives from the robot
/// and environment once (the Plan: joints, Bullet link frames, collision shapes) and the Bullet
/// objects of one run (Physics), rebuilt by every Reset.

#include "robots/robot_model.hpp"
#include "sim/physics/body_layout.hpp"
#include "sim/physics/bullet_world.hpp"
#include "sim/world/environment.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

namespace armsight::sim::bullet {

/// btCollisionObject user index: what an object is (user index 2: body index or object k).
constexpr int kKindRobot = 1;
constexpr int kKindTable = 2;
constexpr int kKindObject = 3;

/// One Bullet joint (multibody link d = body - 1): a moving URDF joint.
struct Dof {
  int body = -1;
  int joint = -1;               ///< RobotModel::joints index
  double lower = 0, upper = 0;  ///< rad or m; infinite for continuous joints
  double max_velocity = 0;      ///< rad/s or m/s; 0: no clamp
  double max_effort = 0;        ///< N m or N (the URDF's, else WorldConfig::default_max_effort)
};

/// Built once per BulletWorld; shapes are shared by every Physics built from it.
struct Plan {
  BodyLayout layout;
  /// Per body: the Bullet link frame (the principal frame; the URDF frame for the fixed base)
  /// in the body's URDF frame.
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> T_body_bullet;
  std::vector<Dof> dofs;      ///< per Bullet link
  std::vector<int> dof_of_q;  ///< per q entry

  std::vector<std::unique_ptr<btCollisionShape>> owned_shapes;
  std::vector<btCollisionShape*> body_shape;    ///< per body; null: no collision geometry
  std::vector<std::vector<int>> child_link;     ///< per body: compound child -> URDF link
  btCollisionShape* table_shape = nullptr;      ///< null: no table
  std::vector<btCollisionShape*> object_shape;  ///< per environment object k
};

Plan MakePlan(const RobotModel& model, const Environment& env, const WorldConfig& cfg);

/// The Bullet objects of one run.
struct Physics {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;       ///< per body; null: none
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;            ///< per Dof; dynamic mode
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;  ///< per Dof; null: none
  std::unique_ptr<btRigidBody> table;
  std::vector<std::unique_ptr<btRigidBody>> objects;  ///< per environment object k
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;

  ~Physics();
};

/// A fresh world: the multibody at q = 0 (the caller sets the state), environment objects at
/// their t = 0 poses.
std::unique_ptr<Physics> MakePhysics(const RobotModel& model, const Plan& plan,
                                     const Environment& env, const WorldConfig& cfg);

}  // namespace armsight::sim::bullet
