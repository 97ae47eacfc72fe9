#include "sim/physics/bullet_world.hpp"

#include "sim/physics/bullet_physics.hpp"
#include "sim/physics/bullet_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace armsight::sim {

using bullet::Dof;
using bullet::ToBt;
using bullet::ToEigen;

namespace {

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

constexpr double kLimitTolerance = 1e-9;  // rad or m a command may exceed a limit by

}  // namespace

const std::vector<config::Field<WorldConfig>>& PhysicsFields() {
  using W = WorldConfig;
  static const std::vector<config::Field<W>> fields = {
      config::Choice(
          "mode", &W::kinematic,
          std::vector<std::pair<std::string, bool>>{{"kinematic", true}, {"dynamic", false}}),
      config::Number("dt_s", &W::physics_dt, config::Range::Closed(1e-6, 1)),
  };
  return fields;
}

void WorldConfig::ValidateOrThrow() const {
  config::Validate(*this, PhysicsFields(), "physics.");
  const config::Check c("physics.");
  for (int i = 0; i < 3; ++i)
    c.InRange("gravity[" + std::to_string(i) + "]", gravity[i], config::Range::Finite());
  c.InRange("position_gain", position_gain, config::Range::AtLeast(0));
  c.Require(position_gain * physics_dt < 2, "position_gain",
            "< 2 / dt_s = " + config::FormatNumber(2 / physics_dt) + " 1/s", position_gain);
  c.InRange("solver_iterations", solver_iterations, config::Range::Closed(1, 10000));
  c.InRange("collision_margin", collision_margin, config::Range::Above(0));
  c.InRange("default_max_effort", default_max_effort, config::Range::Above(0));
}

struct BulletWorld::Impl {
  RobotModel model;
  Environment env;
  WorldConfig cfg;
  bullet::Plan plan;
  std::unique_ptr<bullet::Physics> physics;
  long steps = 0;
  Eigen::VectorXd q_kin, qd_kin;  // kinematic mode: the commanded state, exactly
  std::vector<ContactEvent> pending;
  std::set<std::pair<int, int>> in_contact;  // pairs found at the previous check

  double Time() const { return static_cast<double>(steps) * cfg.physics_dt; }
  void CheckVector(const Eigen::VectorXd& v, const char* what) const;
  void CheckPositions(const Eigen::VectorXd& q, const char* what) const;
  /// Joint value of Dof d for the q-space vector (mimic joints follow their master).
  double DofValue(int d, const Eigen::VectorXd& q) const;
  /// Motor velocity target for Dof d: clamped to the velocity limit and the limit window.
  double MotorVelocity(int d, double v) const;
  /// Kinematic mode: collision detection in the current configuration.
  void Detect();
  btCollisionDispatcher& dispatcher() const { return physics->dispatcher; }
  void SetJointState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  void PlaceOccluders(double t);
  void StepKinematic(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// One dynamic step toward these motor velocity targets (per Dof, before clamping).
  void StepDynamic(const std::vector<double>& velocity_targets);
  void CollectContacts(double t);
  int ContactId(const btCollisionObject* o, int child) const;
  std::string ContactName(int id) const;
};

void BulletWorld::Impl::CheckVector(const Eigen::VectorXd& v, const char* what) const {
  if (v.size() != model.dof()) {
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(model.dof()) +
                                " values, got " + std::to_string(v.size()));
  }
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw std::invalid_argument(std::string(what) + "[" + std::to_string(i) + "] (" +
                                  model.JointName(i) + "): expected a finite value, got " +
                                  Num(v[i]));
    }
  }
}

void BulletWorld::Impl::CheckPositions(const Eigen::VectorXd& q, const char* what) const {
  CheckVector(q, what);
  for (int i = 0; i < q.size(); ++i) {
    const Joint& j = model.joints[model.q_joints[i]];
    if (q[i] < j.lower - kLimitTolerance || q[i] > j.upper + kLimitTolerance) {
      throw std::invalid_argument(std::string(what) + "[" + std::to_string(i) + "] (" + j.name +
                                  "): expected a value within the limits [" + Num(j.lower) + ", " +
                                  Num(j.upper) + "], got " + Num(q[i]));
    }
  }
}

double BulletWorld::Impl::DofValue(int d, const Eigen::VectorXd& q) const {
  return JointPosition(model, plan.dofs[d].joint, q);
}

double BulletWorld::Impl::MotorVelocity(int d, double v) const {
  const Dof& dof = plan.dofs[d];
  if (dof.max_velocity > 0) v = std::clamp(v, -dof.max_velocity, dof.max_velocity);
  // Stop at the position limits: no step may carry the joint past one. (Bullet's limit
  // constraint only acts once a joint is past its limit, so alone it lets the joint overshoot
  // by up to v dt and spring back.) 0 stays inside the window, so |v| <= max_velocity holds.
  const double q = physics->multibody->getJointPos(d);
  const double lo = std::min(0.0, (dof.lower - q) / cfg.physics_dt);
  const double hi = std::max(0.0, (dof.upper - q) / cfg.physics_dt);
  return std::clamp(v, lo, hi);
}

void BulletWorld::Impl::Detect() {
  // Kinematic bodies jump between configurations: start from empty manifolds so that every
  // contact point is this configuration's (persistent points would be refreshed stale ones).
  for (int m = 0; m < dispatcher().getNumManifolds(); ++m) {
    dispatcher().getManifoldByIndexInternal(m)->clearManifold();
  }
  physics->world.performDiscreteCollisionDetection();
}

void BulletWorld::Impl::SetJointState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  btMultiBody& mb = *physics->multibody;
  for (size_t d = 0; d < plan.dofs.size(); ++d) {
    const Joint& j = model.joints[plan.dofs[d].joint];
    const double v = j.q_index >= 0 ? qd[j.q_index] : j.mimic_multiplier * qd[j.mimic_q_index];
    mb.setJointPos(static_cast<int>(d), btScalar(DofValue(static_cast<int>(d), q)));
    mb.setJointVel(static_cast<int>(d), btScalar(v));
  }
  mb.forwardKinematics(physics->scratch_q, physics->scratch_v);
  mb.updateCollisionObjectWorldTransforms(physics->scratch_q, physics->scratch_v);
}

void BulletWorld::Impl::PlaceOccluders(double t) {
  for (int k = static_cast<int>(env.obstacles.size()); k < env.ObjectCount(); ++k) {
    btRigidBody& body = *physics->objects[k];
    body.setWorldTransform(ToBt(env.ObjectAt(k, t).T_world_object));
  }
}

int BulletWorld::Impl::ContactId(const btCollisionObject* o, int child) const {
  const int n = static_cast<int>(model.links.size());
  switch (o->getUserIndex()) {
    case bullet::kKindRobot: {
      const int b = o->getUserIndex2();
      const auto& links = plan.child_link[b];
      return child >= 0 && child < static_cast<int>(links.size()) ? links[child]
                                                                  : plan.layout.bodies[b].link;
    }
    case bullet::kKindTable:
      return n;
    default:
      return n + 1 + o->getUserIndex2();
  }
}

std::string BulletWorld::Impl::ContactName(int id) const {
  const int n = static_cast<int>(model.links.size());
  if (id < n) return model.links[id].name;
  if (id == n) return Environment::kTableName;
  return env.ObjectAt(id - n - 1, 0).name;
}

void BulletWorld::Impl::CollectContacts(double t) {
  // Deepest point per pair of ids (URDF links first, then table, then objects; a < b).
  std::map<std::pair<int, int>, ContactEvent> found;
  for (int m = 0; m < dispatcher().getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher().getManifoldByIndexInternal(m);
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& pt = manifold->getContactPoint(i);
      if (!(pt.getDistance() < 0)) continue;
      int a = ContactId(manifold->getBody0(), pt.m_index0);
      int b = ContactId(manifold->getBody1(), pt.m_index1);
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      ContactEvent& e = found[{a, b}];
      const double depth = -pt.getDistance();
      if (depth <= e.depth_m) continue;
      e.depth_m = depth;
      e.position_world =
          0.5 * (ToEigen(pt.getPositionWorldOnA()) + ToEigen(pt.getPositionWorldOnB()));
    }
  }
  std::set<std::pair<int, int>> now;
  const int n = static_cast<int>(model.links.size());
  for (auto& [key, e] : found) {
    e.time = t;
    e.link_a = key.first;
    e.link_b = key.second < n ? key.second : -1;
    e.body_a = ContactName(key.first);
    e.body_b = ContactName(key.second);
    e.onset = in_contact.count(key) == 0;
    now.insert(key);
    pending.push_back(std::move(e));
  }
  in_contact = std::move(now);
}

BulletWorld::BulletWorld(const RobotModel& model, const Environment& environment,
                         const WorldConfig& config)
    : impl_(std::make_unique<Impl>()) {
  config.ValidateOrThrow();
  environment.ValidateOrThrow();
  if (model.links.empty()) throw std::invalid_argument("robot model: no links");
  for (int k = 0; k < environment.ObjectCount(); ++k) {
    const std::string name = environment.ObjectAt(k, 0).name;
    if (model.FindLink(name) >= 0) {
      const bool obstacle = k < static_cast<int>(environment.obstacles.size());
      const int i = obstacle ? k : k - static_cast<int>(environment.obstacles.size());
      throw std::invalid_argument(std::string("environment.") +
                                  (obstacle ? "obstacles" : "occluders") + "[" + std::to_string(i) +
                                  "].name: expected a name that is not a robot link, got \"" +
                                  name + "\"");
    }
  }
  Impl& m = *impl_;
  m.model = model;
  m.env = environment;
  m.cfg = config;
  m.plan = bullet::MakePlan(model, environment, config);
  Reset(Eigen::VectorXd::Zero(model.dof())
            .cwiseMax(model.LowerLimits())
            .cwiseMin(model.UpperLimits()));
}

BulletWorld::~BulletWorld() = default;

void BulletWorld::Reset(const Eigen::VectorXd& q0) {
  Impl& m = *impl_;
  m.CheckPositions(q0, "q0");
  m.physics.reset();  // the old world goes first
  m.physics = bullet::MakePhysics(m.model, m.plan, m.env, m.cfg);
  m.steps = 0;
  m.q_kin = q0;
  m.qd_kin = Eigen::VectorXd::Zero(q0.size());
  m.pending.clear();
  m.in_contact.clear();
  m.SetJointState(m.q_kin, m.qd_kin);
  m.PlaceOccluders(0);
  if (m.cfg.kinematic) {
    m.Detect();
    m.CollectContacts(0);
  }
}

void BulletWorld::Impl::StepKinematic(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  q_kin = q;
  qd_kin = qd;
  ++steps;
  SetJointState(q_kin, qd_kin);
  PlaceOccluders(Time());
  Detect();
  CollectContacts(Time());
}

void BulletWorld::Impl::StepDynamic(const std::vector<double>& velocity_targets) {
  for (size_t d = 0; d < plan.dofs.size(); ++d) {
    const double v = MotorVelocity(static_cast<int>(d), velocity_targets[d]);
    physics->motors[d]->setVelocityTarget(btScalar(v), 1);
  }
  const double t = Time();  // Bullet detects contacts before integrating: this configuration
  PlaceOccluders(t);
  physics->world.stepSimulation(btScalar(cfg.physics_dt), 0, btScalar(cfg.physics_dt));
  ++steps;
  CollectContacts(t);
}

void BulletWorld::Step(const Eigen::VectorXd& q_cmd, const Eigen::VectorXd& qd_cmd) {
  Impl& m = *impl_;
  m.CheckPositions(q_cmd, "q_cmd");
  m.CheckVector(qd_cmd, "qd_cmd");
  if (m.cfg.kinematic) return m.StepKinematic(q_cmd, qd_cmd);
  const btMultiBody& mb = *m.physics->multibody;
  std::vector<double> v(m.plan.dofs.size());
  for (size_t d = 0; d < m.plan.dofs.size(); ++d) {
    const Dof& dof = m.plan.dofs[d];
    const Joint& j = m.model.joints[dof.joint];
    const double target = std::clamp(m.DofValue(static_cast<int>(d), q_cmd), dof.lower, dof.upper);
    const double ff =
        j.q_index >= 0 ? qd_cmd[j.q_index] : j.mimic_multiplier * qd_cmd[j.mimic_q_index];
    // (q_cmd, qd_cmd) is the reference at the end of the step; the P term acts on the error at
    // its start (reference extrapolated back by dt), which makes a ramp track without lag or
    // lead (Bullet integrates q += dt v with the new velocity).
    const double q_start = target - ff * m.cfg.physics_dt;
    v[d] = ff + m.cfg.position_gain * (q_start - mb.getJointPos(static_cast<int>(d)));
  }
  m.StepDynamic(v);
}

void BulletWorld::StepVelocity(const Eigen::VectorXd& qd_cmd) {
  Impl& m = *impl_;
  m.CheckVector(qd_cmd, "qd_cmd");
  Eigen::VectorXd qd = qd_cmd;
  for (int i = 0; i < qd.size(); ++i) {
    const double vmax = m.plan.dofs[m.plan.dof_of_q[i]].max_velocity;
    if (vmax > 0) qd[i] = std::clamp(qd[i], -vmax, vmax);
  }
  if (m.cfg.kinematic) {
    Eigen::VectorXd q = m.q_kin + qd * m.cfg.physics_dt;
    for (int i = 0; i < q.size(); ++i) {
      const Dof& dof = m.plan.dofs[m.plan.dof_of_q[i]];
      if (q[i] <= dof.lower || q[i] >= dof.upper) {
        q[i] = std::clamp(q[i], dof.lower, dof.upper);
        qd[i] = 0;
      }
    }
    return m.StepKinematic(q, qd);
  }
  std::vector<double> v(m.plan.dofs.size());
  for (size_t d = 0; d < m.plan.dofs.size(); ++d) {
    const Joint& j = m.model.joints[m.plan.dofs[d].joint];
    v[d] = j.q_index >= 0 ? qd[j.q_index] : j.mimic_multiplier * qd[j.mimic_q_index];
  }
  m.StepDynamic(v);
}

double BulletWorld::time() const { return impl_->Time(); }
long BulletWorld::steps() const { return impl_->steps; }

Eigen::VectorXd BulletWorld::JointPositions() const {
  const Impl& m = *impl_;
  if (m.cfg.kinematic) return m.q_kin;
  Eigen::VectorXd q(m.model.dof());
  for (int i = 0; i < q.size(); ++i) q[i] = m.physics->multibody->getJointPos(m.plan.dof_of_q[i]);
  return q;
}

Eigen::VectorXd BulletWorld::JointVelocities() const {
  const Impl& m = *impl_;
  if (m.cfg.kinematic) return m.qd_kin;
  Eigen::VectorXd qd(m.model.dof());
  for (int i = 0; i < qd.size(); ++i) qd[i] = m.physics->multibody->getJointVel(m.plan.dof_of_q[i]);
  return qd;
}

Eigen::VectorXd BulletWorld::JointTorques() const {
  const Impl& m = *impl_;
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.model.dof());
  if (m.cfg.kinematic || m.steps == 0) return tau;
  for (int i = 0; i < tau.size(); ++i) {
    tau[i] = m.physics->motors[m.plan.dof_of_q[i]]->getAppliedImpulse(0) / m.cfg.physics_dt;
  }
  return tau;
}

LinkPoses BulletWorld::LinkPosesWorld() const {
  return ForwardKinematics(impl_->model, JointPositions());
}

LinkPoses BulletWorld::BulletLinkPosesWorld() const {
  const Impl& m = *impl_;
  btMultiBody& mb = *m.physics->multibody;
  LinkPoses out(m.model.links.size());
  for (size_t l = 0; l < out.size(); ++l) {
    const int b = m.plan.layout.body_of_link[l];
    btTransform T_world_bullet = mb.getBaseWorldTransform();
    if (b > 0) {
      T_world_bullet.setBasis(mb.localFrameToWorld(b - 1, btMatrix3x3::getIdentity()));
      T_world_bullet.setOrigin(mb.localPosToWorld(b - 1, btVector3(0, 0, 0)));
    }
    out[l] =
        ToEigen(T_world_bullet) * m.plan.T_body_bullet[b].inverse() * m.plan.layout.T_body_link[l];
  }
  return out;
}

std::vector<ContactEvent> BulletWorld::TakeContacts() {
  std::vector<ContactEvent> out;
  out.swap(impl_->pending);
  return out;
}

const RobotModel& BulletWorld::model() const { return impl_->model; }
const Environment& BulletWorld::environment() const { return impl_->env; }
const WorldConfig& BulletWorld::config() const { return impl_->cfg; }

}  // namespace armsight::sim
