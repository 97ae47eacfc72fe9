#include "harness/sim_frames.hpp"

#include "robots/gravity.hpp"
#include "robots/kinematics.hpp"
#include "sim/scene_builder.hpp"

namespace armsight::harness {

sim::ScenePoser TruthPoser(const Scenario& s, const sim::JointState& state) {
  return [&s, &state](sim::Scene& scene, double t) {
    sim::PoseScene(scene, s.robot, ForwardKinematics(s.robot, TruthAt(s, state, t)), s.environment, t);
  };
}

Eigen::VectorXd TruthAt(const Scenario& s, const sim::JointState& state, double t) {
  return WithSag(s, s.physics.kinematic ? s.trajectory->Position(t) : Eigen::VectorXd(state.q + state.qd * (t - state.time)));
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

tracker::DepthFrame ToDepthFrame(const sim::CameraConfig& c, const sim::CapturedFrame& f, const CameraBelief& belief,
                                 double time) {
  tracker::DepthFrame d = ToDepthFrame(c, f);
  d.time = time;
  d.intrinsics = belief.intrinsics;
  d.T_world_camera = belief.T_world_camera;
  return d;
}

}  // namespace armsight::harness
