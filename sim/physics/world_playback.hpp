#pragma once
/// @file Ground truth over sim time: the Bullet world driven along a commanded trajectory at its
/// fixed physics step, sampled at any (camera) time.

#include "sim/physics/bullet_world.hpp"
#include "sim/world/trajectory.hpp"

#include <functional>
#include <memory>

namespace armsight::sim {

struct JointState {
  double time = 0;
  Eigen::VectorXd q;   ///< rad
  Eigen::VectorXd qd;  ///< rad/s
};

/// The reference the robot's joint servo follows: position (rad) and velocity (rad/s) at sim time
/// t. A trajectory is one; a controller streaming references (harness/pipeline/sim_robot.hpp)
/// another.
struct JointTarget {
  Eigen::VectorXd q, qd;
};
using ReferenceFn = std::function<JointTarget(double t)>;

class WorldPlayback {
 public:
  /// Resets the world to the trajectory's start.
  WorldPlayback(const RobotModel& robot, const Environment& env,
                std::shared_ptr<const Trajectory> trajectory, const WorldConfig& config);
  /// Resets the world to reference(0) and follows `reference` (called with every physics step's
  /// end time, and with t in kinematic mode; it must stay within the joint limits).
  WorldPlayback(const RobotModel& robot, const Environment& env, ReferenceFn reference,
                const WorldConfig& config);
  /// Steps the world (physics_dt at a time, commanding the reference's position and velocity)
  /// up to sim time `t` and returns the joint state there: the commanded one exactly in
  /// kinematic mode; in dynamic mode linearly interpolated between the two physics steps around
  /// t. Throws std::invalid_argument when t is before the previous call's time.
  JointState AdvanceTo(double t);
  /// Contacts found since the last call.
  std::vector<ContactEvent> TakeContacts();
  const BulletWorld& world() const { return *world_; }

 private:
  ReferenceFn reference_;
  std::unique_ptr<BulletWorld> world_;
  bool kinematic_;
  double dt_;
  double last_t_ = 0;
  JointState prev_, curr_;  // world states at the physics steps around last_t_
};

}  // namespace armsight::sim
