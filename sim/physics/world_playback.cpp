#include "sim/physics/world_playback.hpp"

#include <stdexcept>
#include <string>

namespace armsight::sim {

WorldPlayback::WorldPlayback(const RobotModel& robot, const Environment& env,
                             std::shared_ptr<const Trajectory> trajectory,
                             const WorldConfig& config)
    : WorldPlayback(
          robot, env,
          [trajectory = std::move(trajectory)](double t) {
            return JointTarget{trajectory->Position(t), trajectory->Velocity(t)};
          },
          config) {}

WorldPlayback::WorldPlayback(const RobotModel& robot, const Environment& env, ReferenceFn reference,
                             const WorldConfig& config)
    : reference_(std::move(reference)), world_(std::make_unique<BulletWorld>(robot, env, config)),
      kinematic_(config.kinematic), dt_(config.physics_dt) {
  world_->Reset(reference_(0).q);
  curr_ = {0.0, world_->JointPositions(), world_->JointVelocities()};
  prev_ = curr_;
}

JointState WorldPlayback::AdvanceTo(double t) {
  if (t < last_t_ - 1e-12) {
    throw std::invalid_argument("WorldPlayback: time must not go back (" + std::to_string(t) +
                                " s after " + std::to_string(last_t_) + " s)");
  }
  last_t_ = t;
  while (curr_.time < t - 1e-12) {
    const double next = world_->time() + dt_;
    const JointTarget r = reference_(next);
    world_->Step(r.q, r.qd);
    prev_ = curr_;
    curr_ = {world_->time(), world_->JointPositions(), world_->JointVelocities()};
  }
  if (kinematic_) {
    const JointTarget r = reference_(t);
    return {t, r.q, r.qd};
  }
  const double span = curr_.time - prev_.time;
  const double a = span > 0 ? (t - prev_.time) / span : 1.0;
  return {t, prev_.q + a * (curr_.q - prev_.q), prev_.qd + a * (curr_.qd - prev_.qd)};
}

std::vector<ContactEvent> WorldPlayback::TakeContacts() { return world_->TakeContacts(); }

}  // namespace armsight::sim
