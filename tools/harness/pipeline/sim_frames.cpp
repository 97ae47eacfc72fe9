#include "harness/pipeline/sim_frames.hpp"

#include "robots/gravity.hpp"
#include "robots/kinematics.hpp"
#include "sim/render/scene_builder.hpp"

namespace armsight::harness {

sim::ReferenceFn TrajectoryReference(const Scenario& s) {
  const Eigen::VectorXd& offset = s.belief.robot.encoder_offset;
  if (!s.belief.robot.HasEncoderOffset()) {
    return [traj = s.trajectory](double t) {
      return sim::JointTarget{traj->Position(t), traj->Velocity(t)};
    };
  }
  const Eigen::VectorXd lower = s.robot.LowerLimits(), upper = s.robot.UpperLimits();
  return [traj = s.trajectory, offset, lower, upper](double t) {
    // The robot's own limits stop a motor that the offset would carry past them.
    return sim::JointTarget{(traj->Position(t) - offset).cwiseMax(lower).cwiseMin(upper),
                            traj->Velocity(t)};
  };
}

sim::ScenePoser TruthPoser(const Scenario& s, sim::ReferenceFn reference,
                           const sim::JointState& state) {
  return [&s, reference = std::move(reference), &state](sim::Scene& scene, double t) {
    sim::PoseScene(scene, s.robot, ForwardKinematics(s.robot, TruthAt(s, reference, state, t)),
                   s.environment, t);
  };
}

sim::ScenePoser TruthPoser(const Scenario& s, const sim::JointState& state) {
  return TruthPoser(s, TrajectoryReference(s), state);
}

Eigen::VectorXd TruthAt(const Scenario& s, const sim::ReferenceFn& reference,
                        const sim::JointState& state, double t) {
  return WithSag(s, s.physics.kinematic ? reference(t).q
                                        : Eigen::VectorXd(state.q + state.qd * (t - state.time)));
}

Eigen::VectorXd TruthAt(const Scenario& s, const sim::JointState& state, double t) {
  return TruthAt(s, TrajectoryReference(s), state, t);
}

Eigen::VectorXd WithSag(const Scenario& s, const Eigen::VectorXd& q_motor) {
  const double k = s.belief.robot.joint_stiffness;
  if (!(k > 0)) return q_motor;
  return q_motor + GravitySag(s.robot, q_motor, s.physics.gravity, k);
}

Eigen::VectorXd WithoutSag(const Scenario& s, const Eigen::VectorXd& q_link) {
  const double k = s.belief.robot.joint_stiffness;
  if (!(k > 0)) return q_link;
  Eigen::VectorXd q = q_link;
  for (int i = 0; i < 5; ++i) q = q_link - GravitySag(s.robot, q, s.physics.gravity, k);
  return q;
}

tracker::DepthFrame ToDepthFrame(const sim::CameraConfig& c, const sim::CapturedFrame& f) {
  tracker::DepthFrame d;
  d.camera = c.name;
  d.time = f.time;
  d.intrinsics = c.intrinsics;
  d.T_world_camera = c.T_world_camera;
  d.depth = f.depth;
  return d;
}

tracker::DepthFrame ToDepthFrame(const sim::CameraConfig& c, const sim::CapturedFrame& f,
                                 const CameraBelief& belief, double time) {
  tracker::DepthFrame d = ToDepthFrame(c, f);
  d.time = time;
  d.intrinsics = belief.intrinsics;
  d.T_world_camera = belief.T_world_camera;
  return d;
}

}  // namespace armsight::harness
