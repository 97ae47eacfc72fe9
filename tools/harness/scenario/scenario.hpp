#pragma once
/// @file Scenario files: robot, cameras, environment, motion, seed (scenarios/*.yaml).
///
///   extends: paper_2xr200.yaml                       # optional: start from another scenario
///   name: paper_2xr200
///   robot: {path: ../robots/irb120, tool: gripper}   # paths relative to this file
///   rig: rigs/paper_2xr200.yaml                      # or an inline `cameras:` list
///   camera_preset: kinect_v1                         # optional: every camera becomes this device
///   sensor: {preset: kinect_v2, tof: {...}}          # optional: every camera's sensor model
///                                                    # (sensor.physics: true: the physical path)
///   environment: {...}                               # sim/world/environment_yaml.hpp
///   trajectory: {...}                                # sim/world/trajectory_yaml.hpp, or:
///   joints_deg: [0, 0, 0, 0, 0, 0]                   # a still pose
///   physics: {mode: kinematic, dt_s: 0.001}         # or dynamic (Bullet motors, gravity)
///   tracker: {method: articulated, ...}              # harness/scenario/tracker_yaml.hpp
///   timing: {mode: lockstep, slowdown: 1, predict: true}   # or realtime (docs/architecture.md)
///   scoring: {joints: [1, 2, 3, 4, 5]}               # joints in the mean error (default: all)
///   belief: {extrinsics: {error_mm: 2}, ...}         # what the tracker is told (belief.hpp)
///   servo: {target_deg: [...], gain: 2, ...}         # closed loop to a target (docs/servo.md)
///   safety: {human_speed_m_s: 1.6, ...}              # separation monitoring (docs/safety.md)
///   duration_s: 4                                    # default: the trajectory's duration
///   seed: 1
///
/// Any key can be overridden from the command line: `--set tracker.method=paper`.

#include "control/safety_config.hpp"
#include "control/servo_config.hpp"
#include "harness/scenario/belief.hpp"
#include "harness/scenario/tracker_yaml.hpp"
#include "robots/robot_model.hpp"
#include "sim/cameras/camera_rig.hpp"
#include "sim/physics/bullet_world.hpp"
#include "sim/world/environment.hpp"
#include "sim/world/trajectory.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace armsight::harness {

struct Scenario {
  std::string file;  ///< where it was loaded from
  /// The document as read: after `extends:` and `--set` (harness/scenario/scenario_tree.hpp), as
  /// JSON (YamlToJson); summary.json's provenance.scenario_resolved.
  nlohmann::ordered_json resolved;
  std::string name;
  std::string robot_path;
  std::string tool_path;  ///< "" = no tool
  RobotModel robot;       ///< the true robot, rendered: loaded with geometry (and the tool mounted)
  /// The tracker's model of it: `robot` as loaded, or belief.robot.model, with belief.robot's
  /// kinematic errors (harness/scenario/robot_belief.hpp); `robot` itself gains
  /// belief.robot.unmodelled.
  RobotModel tracker_robot;
  std::vector<sim::CameraConfig> cameras;
  sim::Environment environment;
  std::shared_ptr<const sim::Trajectory> trajectory;  ///< commanded joint motion
  sim::WorldConfig physics;  ///< kinematic: the trajectory is the truth; dynamic: Bullet's joints
  TrackerSection tracker;
  /// lockstep: every frame tracked, sim time waits (deterministic); realtime: the tracker's
  /// measured time x slowdown decides which frames it gets.
  struct Timing {
    bool realtime = false;
    double slowdown = 1.0;
    /// Score (and write) each estimate predicted to the time it is used (LoopOptions::predict);
    /// false: as it finished, however old. summary.json's stale_estimate has the other.
    bool predict = true;
  } timing;
  std::vector<int> scored_joints;  ///< 0-based joints in joint_rms_deg_mean (default: all)
  /// How the world the tracker is told about differs from the true one (default: not at all);
  /// ResolveBelief(belief, cameras, seed) gives each camera's.
  Belief belief;
  /// `servo:`: the robot is driven to a target by the visual-servoing controller from the
  /// tracker's estimates (harness/pipeline/closed_loop.hpp) instead of playing the trajectory;
  /// nullopt: the trajectory, open loop.
  std::optional<control::ServoConfig> servo;
  /// The TCP error band (m) a servoed run's settling time is measured against
  /// (servo.settle_band_mm).
  double settle_band_m = 0.002;
  /// `safety:`: obstacles the tracked robot does not explain slow and stop it. Without the
  /// section: off. With `enabled: false`: monitored and reported, never acted on.
  control::SafetyConfig safety;
  bool safety_monitored = false;  ///< the scenario has a `safety:` section
  /// The run closes a loop (servo or safety): the world follows references streamed during the
  /// run rather than the trajectory alone.
  bool ClosedLoop() const { return servo.has_value() || safety_monitored; }
  double duration_s = 0;
  std::uint64_t seed = 1;
};

/// Loads and validates a scenario; every error names the file, line and key
/// ("scenarios/x.yaml:4: robot.path: robot path not found: ...").
/// `overrides`: "key.path=value" (harness/scenario/scenario_tree.hpp), applied after `extends`.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// A `scoring:` section's joints (1-based in YAML) as 0-based indices; absent: all `dof` joints.
std::vector<int> ScoredJointsFromYaml(const YAML::Node& scoring, const config::YamlReader& reader,
                                      int dof);

}  // namespace armsight::harness
