#include "sim/physics/bullet_physics.hpp"

#include "sim/physics/bullet_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armsight::sim::bullet {

namespace {

// Broadphase groups. The base is bolted to the table (no base-table pair); environment objects
// never collide with each other.
constexpr int kGroupBase = 1 << 6;
constexpr int kGroupLink = 1 << 7;
constexpr int kGroupTable = 1 << 8;
constexpr int kGroupObject = 1 << 9;
constexpr int kMaskBase = kGroupLink | kGroupObject;
constexpr int kMaskLink = kGroupBase | kGroupLink | kGroupTable | kGroupObject;
constexpr int kMaskTable = kGroupLink;
constexpr int kMaskObject = kGroupBase | kGroupLink;

void BuildShapes(const Environment& env, double margin, Plan* plan) {
  Plan& p = *plan;
  const BodyLayout& layout = p.layout;
  p.body_shape.assign(layout.bodies.size(), nullptr);
  p.child_link.assign(layout.bodies.size(), {});
  for (size_t b = 0; b < layout.bodies.size(); ++b) {
    const RigidBody& body = layout.bodies[b];
    if (body.shells.empty()) continue;
    auto compound = std::make_unique<btCompoundShape>();
    const Eigen::Isometry3d T_bullet_body = p.T_body_bullet[b].inverse();
    for (const CollisionShell& shell : body.shells) {
      std::vector<Eigen::Vector3d> points;
      points.reserve(shell.mesh.vertices.size());
      for (const auto& v : shell.mesh.vertices) points.push_back(T_bullet_body * v);
      auto hull = MakeHullShape(points, margin);
      compound->addChildShape(btTransform::getIdentity(), hull.get());
      p.child_link[b].push_back(shell.link);
      p.owned_shapes.push_back(std::move(hull));
    }
    p.body_shape[b] = compound.get();
    p.owned_shapes.push_back(std::move(compound));
  }
  if (env.table.enabled) {
    p.owned_shapes.push_back(MakePrimitiveShape(env.table.shape(), margin));
    p.table_shape = p.owned_shapes.back().get();
  }
  for (int k = 0; k < env.ObjectCount(); ++k) {
    p.owned_shapes.push_back(MakePrimitiveShape(env.ObjectAt(k, 0).shape, margin));
    p.object_shape.push_back(p.owned_shapes.back().get());
  }
}

}  // namespace

Plan MakePlan(const RobotModel& model, const Environment& env, const WorldConfig& cfg) {
  Plan plan;
  plan.layout = MakeBodyLayout(model);
  const BodyLayout& layout = plan.layout;
  plan.T_body_bullet.assign(layout.bodies.size(), Eigen::Isometry3d::Identity());
  for (size_t b = 1; b < layout.bodies.size(); ++b)
    plan.T_body_bullet[b] = layout.bodies[b].T_body_principal;
  for (size_t b = 1; b < layout.bodies.size(); ++b) {
    const Joint& j = model.joints[layout.bodies[b].joint];
    Dof d;
    d.body = static_cast<int>(b);
    d.joint = layout.bodies[b].joint;
    const bool continuous = j.type == JointType::kContinuous;
    d.lower = continuous ? -std::numeric_limits<double>::infinity() : j.lower;
    d.upper = continuous ? std::numeric_limits<double>::infinity() : j.upper;
    d.max_velocity = j.max_velocity;
    d.max_effort = j.max_effort > 0 ? j.max_effort : cfg.default_max_effort;
    plan.dofs.push_back(d);
  }
  plan.dof_of_q.assign(model.dof(), -1);
  for (size_t d = 0; d < plan.dofs.size(); ++d) {
    const int qi = model.joints[plan.dofs[d].joint].q_index;
    if (qi >= 0) plan.dof_of_q[qi] = static_cast<int>(d);
  }
  BuildShapes(env, cfg.collision_margin, &plan);
  return plan;
}

Physics::~Physics() {
  for (auto& c : limits) {
    if (c) world.removeMultiBodyConstraint(c.get());
  }
  for (auto& c : motors) world.removeMultiBodyConstraint(c.get());
  for (auto& o : objects) world.removeRigidBody(o.get());
  if (table) world.removeRigidBody(table.get());
  for (auto& c : colliders) {
    if (c) world.removeCollisionObject(c.get());
  }
  if (multibody) world.removeMultiBody(multibody.get());
}

// Long (over ~80 lines) on purpose: builds the Bullet multibody link by link in the order Bullet
// requires (bodies, joints, limits, motors, shapes); the steps share Bullet's indices.
std::unique_ptr<Physics> MakePhysics(const RobotModel& model, const Plan& plan,
                                     const Environment& env, const WorldConfig& cfg) {
  auto physics = std::make_unique<Physics>();
  Physics& p = *physics;
  const BodyLayout& layout = plan.layout;
  const auto& dofs = plan.dofs;
  const auto& T_body_bullet = plan.T_body_bullet;
  p.world.setGravity(ToBt(cfg.gravity));
  p.world.getSolverInfo().m_numIterations = cfg.solver_iterations;

  const auto inertia = [](const RigidBody& b) {
    return ToBt(Eigen::Vector3d(b.principal_inertia.cwiseMax(kMinBodyInertia)));
  };
  const int n = static_cast<int>(dofs.size());
  const RigidBody& root = layout.bodies[0];
  p.multibody = std::make_unique<btMultiBody>(n, btScalar(std::max(root.mass, kMinBodyMass)),
                                              inertia(root), /*fixedBase=*/true,
                                              /*canSleep=*/false);
  btMultiBody& mb = *p.multibody;
  mb.setBaseWorldTransform(btTransform::getIdentity());
  for (int d = 0; d < n; ++d) {
    const RigidBody& b = layout.bodies[dofs[d].body];
    const Joint& j = model.joints[b.joint];
    // Parent Bullet frame P = parent URDF body frame * Tp; child C = child URDF frame * Tc.
    // At q = 0 the child URDF frame is the joint frame J: R_PC0 = Rp^T R_J Rc; the joint axis in
    // C is Rc^T axis; the pivot (J's origin) seen from P's origin in P is Rp^T (p_J - p_p); the
    // child COM seen from the pivot in C is Rc^T p_c.
    const Eigen::Isometry3d& Tp = T_body_bullet[b.parent];
    const Eigen::Isometry3d& Tc = T_body_bullet[dofs[d].body];
    const Eigen::Matrix3d R_PC0 = Tp.linear().transpose() * b.T_parent_joint.linear() * Tc.linear();
    btQuaternion rot_parent_to_this;
    ToBt(Eigen::Matrix3d(R_PC0.transpose())).getRotation(rot_parent_to_this);
    const btVector3 axis = ToBt(Eigen::Vector3d(Tc.linear().transpose() * j.axis.normalized()));
    const btVector3 parent_com_to_pivot = ToBt(Eigen::Vector3d(
        Tp.linear().transpose() * (b.T_parent_joint.translation() - Tp.translation())));
    const btVector3 pivot_to_com =
        ToBt(Eigen::Vector3d(Tc.linear().transpose() * Tc.translation()));
    const btScalar mass = btScalar(std::max(b.mass, kMinBodyMass));
    if (j.type == JointType::kPrismatic) {
      mb.setupPrismatic(d, mass, inertia(b), b.parent - 1, rot_parent_to_this, axis,
                        parent_com_to_pivot, pivot_to_com, /*disableParentCollision=*/true);
    } else {
      mb.setupRevolute(d, mass, inertia(b), b.parent - 1, rot_parent_to_this, axis,
                       parent_com_to_pivot, pivot_to_com, /*disableParentCollision=*/true);
    }
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setHasSelfCollision(cfg.self_collision);
  p.world.addMultiBody(&mb);

  p.colliders.resize(layout.bodies.size());
  for (size_t b = 0; b < layout.bodies.size(); ++b) {
    if (!plan.body_shape[b]) continue;
    const int link = static_cast<int>(b) - 1;
    auto c = std::make_unique<btMultiBodyLinkCollider>(&mb, link);
    c->setCollisionShape(plan.body_shape[b]);
    c->setUserIndex(kKindRobot);
    c->setUserIndex2(static_cast<int>(b));
    c->setActivationState(DISABLE_DEACTIVATION);  // checked every step, also in kinematic mode
    p.world.addCollisionObject(c.get(), b == 0 ? kGroupBase : kGroupLink,
                               b == 0 ? kMaskBase : kMaskLink);
    if (b == 0) {
      mb.setBaseCollider(c.get());
    } else {
      mb.getLink(link).m_collider = c.get();
    }
    p.colliders[b] = std::move(c);
  }

  // Limits are added before the motors: the solver visits constraints in this order, and with
  // the motors first the joint-6 limit (tiny inertia) did not hold at all (measured).
  p.limits.resize(n);
  for (int d = 0; d < n; ++d) {
    if (!std::isfinite(dofs[d].lower) || !std::isfinite(dofs[d].upper)) continue;
    p.limits[d] = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, d, btScalar(dofs[d].lower),
                                                                    btScalar(dofs[d].upper));
    p.world.addMultiBodyConstraint(p.limits[d].get());
  }

  if (!cfg.kinematic) {
    for (int d = 0; d < n; ++d) {
      const btScalar max_impulse = btScalar(dofs[d].max_effort * cfg.physics_dt);
      auto motor = std::make_unique<btMultiBodyJointMotor>(&mb, d, btScalar(0), max_impulse);
      motor->setPositionTarget(0, 0);  // position error enters through the velocity target
      motor->setVelocityTarget(0, 1);
      p.world.addMultiBodyConstraint(motor.get());
      p.motors.push_back(std::move(motor));
    }
  }
  const auto add_body = [&](btCollisionShape* shape, const Eigen::Isometry3d& T, bool moving,
                            int kind, int index, int group, int mask) {
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape);
    info.m_startWorldTransform = ToBt(T);
    auto body = std::make_unique<btRigidBody>(info);
    if (moving) {
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      body->setActivationState(DISABLE_DEACTIVATION);
    }
    body->setUserIndex(kind);
    body->setUserIndex2(index);
    p.world.addRigidBody(body.get(), group, mask);
    return body;
  };
  if (plan.table_shape) {
    p.table = add_body(plan.table_shape, env.table.T_world_table(), false, kKindTable, 0,
                       kGroupTable, kMaskTable);
  }
  for (int k = 0; k < env.ObjectCount(); ++k) {
    const PlacedObject o = env.ObjectAt(k, 0);
    p.objects.push_back(add_body(plan.object_shape[k], o.T_world_object,
                                 o.kind == ObjectKind::kOccluder, kKindObject, k, kGroupObject,
                                 kMaskObject));
  }
  return physics;
}

}  // namespace armsight::sim::bullet
