#pragma once
// Test helper: tracker FrameSets rendered by the simulator (the tests may link sim; the tracker
// library never does). Cameras from a bundled rig, sensor from a preset (or the rig's own).
#include "robots/kinematics.hpp"
#include "robots/tool_mount.hpp"
#include "robots/urdf_loader.hpp"
#include "sim/cameras/camera_capture.hpp"
#include "sim/render/scene_builder.hpp"
#include "test_util.hpp"
#include "tracker/depth_frame.hpp"

#include <memory>
#include <string>

namespace armsight::tracker::test {

class RenderedWorld {
 public:
  /// `rig`: a file in scenarios/rigs/; `sensor`: a SensorPreset name, or "" for the rig's own.
  explicit RenderedWorld(const std::string& rig = "paper_2xr200.yaml",
                         const std::string& sensor = "", const std::string& tool = "")
      : robot_(LoadRobot(armsight::test::BundledRobot())) {
    if (!tool.empty()) {
      robot_ = MountTool(robot_, LoadRobot(armsight::test::SourceDir() +
                                           "/robots/end_effectors/two_finger_gripper"));
    }
    cameras_ = sim::LoadRig(armsight::test::SourceDir() + "/scenarios/rigs/" + rig);
    if (!sensor.empty()) {
      for (auto& c : cameras_) c.sensor = sim::SensorPreset(sensor);
    }
    scene_ = sim::BuildScene(robot_, env_);
  }
  const RobotModel& robot() const { return robot_; }
  std::vector<sim::CameraConfig>& cameras() { return cameras_; }
  sim::Environment& environment() { return env_; }
  void RebuildScene() { scene_ = sim::BuildScene(robot_, env_); }

  /// Frames of every camera with the robot at q (still), at time t, noise seeded by `seed`.
  FrameSet Render(const Eigen::VectorXd& q, double t = 0, std::uint64_t seed = 1) {
    return RenderMoving([q](double) { return q; }, t, seed);
  }
  /// Frames with the robot following q_of_t (for motion artefacts).
  template <typename F>
  FrameSet RenderMoving(F q_of_t, double t, std::uint64_t seed) {
    const sim::ScenePoser pose = [&](sim::Scene& s, double ti) {
      sim::PoseScene(s, robot_, ForwardKinematics(robot_, q_of_t(ti)), env_, ti);
    };
    FrameSet set;
    set.time = t;
    std::vector<const sim::CameraConfig*> all;
    for (const auto& c : cameras_) all.push_back(&c);
    for (size_t i = 0; i < cameras_.size(); ++i) {
      const sim::CapturedFrame f = sim::CaptureFrame(
          renderer_, scene_, pose, cameras_[i], t,
          sim::FrameSeed(seed, static_cast<int>(i), static_cast<std::int64_t>(t * 1000)), all);
      DepthFrame d;
      d.camera = cameras_[i].name;
      d.time = t;
      d.intrinsics = cameras_[i].intrinsics;
      d.T_world_camera = cameras_[i].T_world_camera;
      d.depth = f.depth;
      set.frames.push_back(std::move(d));
    }
    return set;
  }

 private:
  RobotModel robot_;
  sim::Environment env_;
  std::vector<sim::CameraConfig> cameras_;
  sim::Scene scene_;
  sim::Renderer renderer_;
};

}  // namespace armsight::tracker::test
