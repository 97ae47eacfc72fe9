#include "harness/sim_frames.hpp"

#include "robots/kinematics.hpp"
#include "sim/scene_builder.hpp"

namespace armsight::harness {

sim::ScenePoser TruthPoser(const Scenario& s, const sim::JointState& state) {
  return [&s, &state](sim::Scene& scene, double t) {
    sim::PoseScene(scene, s.robot, ForwardKinematics(s.robot, TruthAt(s, state, t)), s.environment, t);
  };
}

Eigen::VectorXd TruthAt(const Scenario& s, const sim::JointState& state, double t) {
  return s.physics.kinematic ? s.trajectory->Position(t) : Eigen::VectorXd(state.q + state.qd * (t - state.time));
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
