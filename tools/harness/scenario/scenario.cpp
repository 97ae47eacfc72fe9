#include "harness/scenario/scenario.hpp"

#include "harness/scenario/closed_loop_yaml.hpp"
#include "harness/scenario/yaml_json.hpp"
#include "harness/scenario/robot_args.hpp"
#include "harness/scenario/scenario_tree.hpp"
#include "sim/cameras/camera_preset.hpp"
#include "sim/sensors/sensor_model_yaml.hpp"
#include "sim/world/environment_yaml.hpp"
#include "sim/world/trajectory_yaml.hpp"
#include "config/yaml_fields.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {
std::string Relative(const std::string& base_dir, const std::string& p) {
  if (p.empty() || p == "gripper" || fs::path(p).is_absolute()) return p;
  return (fs::path(base_dir) / p).lexically_normal().string();
}
}  // namespace

std::vector<int> ScoredJointsFromYaml(const YAML::Node& sc, const config::YamlReader& r, int dof) {
  std::vector<int> joints;
  for (int j = 0; j < dof; ++j) joints.push_back(j);
  if (!sc) return joints;
  r.CheckKeys(sc, "scoring", {"joints"});
  if (const YAML::Node js = sc["joints"]) {
    if (!js.IsSequence() || js.size() == 0)
      r.Fail(js, "scoring.joints", "expected a non-empty list of joint numbers (1-based)");
    joints.clear();
    for (const auto& v : js) {
      const int j = r.IntegerAt(v, "scoring.joints", config::Range::Closed(1, dof));
      joints.push_back(j - 1);
    }
  }
  return joints;
}

namespace {

/// The scenario's own scalars (the sections have their own fields).
struct TopLevel {
  std::string name;
  double duration_s = -1;  ///< absent: the trajectory's duration
  int seed = 1;
  double camera_distance_scale = 1;
  std::string camera_preset;  ///< "" = each camera its own
};

/// Moves the camera along its optical axis so that its distance to the point where that axis
/// passes closest to the world origin (the robot's base) is `scale` times what it was; the
/// orientation stays, so the robot stays where it was in the image, smaller or larger.
void ScaleCameraDistance(sim::CameraConfig& c, double scale) {
  const Eigen::Vector3d o = c.T_world_camera.translation();
  const Eigen::Vector3d d = c.T_world_camera.linear().col(2);  // optical axis (z forward)
  const double t = std::max(0.0, -o.dot(d));                   // closest approach at o + t d
  c.T_world_camera.translation() = o + (1 - scale) * t * d;
}

const std::vector<std::string>& SectionKeys() {
  static const std::vector<std::string> keys = {
      "robot",   "rig",     "cameras", "sensor",  "environment", "trajectory", "joints_deg",
      "physics", "tracker", "timing",  "scoring", "belief",      "servo",      "safety"};
  return keys;
}

}  // namespace

// Long (over ~80 lines) on purpose: reads the scenario's sections in file order, one block each,
// sharing the error context (file, line, key).
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  const ScenarioTree tree = LoadScenarioTree(path, overrides);
  const YAML::Node& root = tree.root;
  const config::YamlReader& r = tree.reader;
  static const std::vector<config::Field<TopLevel>> top_fields = {
      config::Text("name", &TopLevel::name),
      config::Number("duration_s", &TopLevel::duration_s, config::Range::Above(0)),
      config::Integer("seed", &TopLevel::seed, config::Range::Closed(0, 2147483647)),
      config::Number("camera_distance_scale", &TopLevel::camera_distance_scale,
                     config::Range::Closed(0.1, 10)),
      config::Text("camera_preset", &TopLevel::camera_preset),
  };
  TopLevel top;
  top.name = fs::path(path).stem().string();
  if (!root.IsMap()) r.Fail(root, "", "expected a map of scenario keys");
  config::ReadFields(root, r, "", top_fields, top, SectionKeys());
  const std::string dir = fs::path(path).parent_path().string();
  Scenario s;
  s.file = path;
  s.resolved = YamlToJson(root);
  s.name = top.name;

  const YAML::Node robot = root["robot"];
  if (!robot) r.Fail(root, "", "missing key 'robot'");
  r.CheckKeys(robot, "robot", {"path", "tool"});
  s.robot_path = Relative(dir, r.Text(robot, "path", "robot"));
  s.tool_path = Relative(dir, r.Text(robot, "tool", "robot", ""));
  try {
    s.robot = LoadRobotWithTool(s.robot_path, s.tool_path, true);
  } catch (const std::exception& e) { r.Fail(robot["path"], "robot.path", e.what()); }

  if (root["rig"] && root["cameras"])
    r.Fail(root["cameras"], "cameras", "give either 'rig' or 'cameras', not both");
  if (root["rig"]) {
    const std::string rig = Relative(dir, r.Text(root, "rig", ""));
    try {
      s.cameras = sim::LoadRig(rig);
    } catch (const std::exception& e) { r.Fail(root["rig"], "rig", e.what()); }
  } else if (root["cameras"]) {
    s.cameras = sim::RigFromYaml(root["cameras"], r, "cameras");
  } else {
    r.Fail(root, "", "no camera: give 'rig' (a rig file) or a 'cameras' list");
  }
  if (s.cameras.empty())
    r.Fail(root["rig"] ? root["rig"] : root["cameras"], "cameras", "no camera in the rig");
  if (!top.camera_preset.empty()) {
    // Every camera of the rig becomes this device, where it stands: its intrinsics, rate and
    // sensor (a placement studied with another camera).
    sim::CameraPreset preset;
    try {
      preset = sim::GetCameraPreset(top.camera_preset);
    } catch (const std::invalid_argument& e) {
      r.Fail(root["camera_preset"], "camera_preset", e.what());
    }
    for (auto& c : s.cameras) {
      c.preset = preset.name;
      c.intrinsics = preset.intrinsics;
      c.rate_hz = preset.rate_hz;
      c.sensor = sim::SensorPreset(preset.sensor_preset);
    }
  }
  if (const YAML::Node sensor = root["sensor"]) {
    for (auto& c : s.cameras) {
      c.sensor = sim::SensorModelFromYaml(sensor, r, "sensor", c.sensor);
      config::ValidateAt(r, sensor, "sensor",
                         [&] { sim::CheckSensorFitsImage(c.sensor, c.intrinsics); });
    }
  }
  if (top.camera_distance_scale != 1) {
    for (auto& c : s.cameras) ScaleCameraDistance(c, top.camera_distance_scale);
  }

  s.environment = sim::EnvironmentFromYaml(root["environment"], r, "environment");

  if (root["trajectory"] && root["joints_deg"])
    r.Fail(root["joints_deg"], "joints_deg", "give either 'trajectory' or 'joints_deg'");
  const double duration = top.duration_s;  // > 0, or -1: absent
  if (root["trajectory"]) {
    s.trajectory = std::make_shared<sim::Trajectory>(
        sim::TrajectoryFromYaml(root["trajectory"], s.robot, r, "trajectory"));
  } else {
    const Eigen::VectorXd q =
        root["joints_deg"]
            ? Eigen::VectorXd(r.VectorAt(root["joints_deg"], "joints_deg", s.robot.dof()) * M_PI /
                              180.0)
            : Eigen::VectorXd::Zero(s.robot.dof());
    try {
      s.trajectory = std::make_shared<sim::Trajectory>(
          s.robot, q, std::vector<sim::Segment>{sim::HoldSegment{std::max(duration, 1e-3)}});
    } catch (const std::invalid_argument& e) { r.Fail(root["joints_deg"], "joints_deg", e.what()); }
  }
  s.duration_s = duration > 0 ? duration : s.trajectory->Duration();
  s.physics.kinematic = true;
  if (const YAML::Node p = root["physics"]) {
    config::ReadFields(p, r, "physics", sim::PhysicsFields(), s.physics, {"gravity"});
    if (!r.Bool(p, "gravity", "physics", true)) s.physics.gravity.setZero();
    config::ValidateAt(r, root, "", [&] { s.physics.ValidateOrThrow(); });
  }
  s.tracker = TrackerFromYaml(root["tracker"], r);
  if (const YAML::Node t = root["timing"]) {
    using T = Scenario::Timing;
    static const std::vector<config::Field<T>> timing_fields = {
        config::Choice(
            "mode", &T::realtime,
            std::vector<std::pair<std::string, bool>>{{"lockstep", false}, {"realtime", true}}),
        config::Number("slowdown", &T::slowdown, config::Range::Above(0)),
        config::Flag("predict", &T::predict),
    };
    config::ReadFields(t, r, "timing", timing_fields, s.timing);
  }
  s.scored_joints = ScoredJointsFromYaml(root["scoring"], r, s.robot.dof());
  s.seed = static_cast<std::uint64_t>(top.seed);
  s.belief = BeliefFromYaml(root["belief"], r, s.cameras, dir, s.robot);
  const RobotBelief& rb = s.belief.robot;
  const YAML::Node rb_node = root["belief"] ? root["belief"]["robot"] : YAML::Node();
  RobotModel model = s.robot;
  if (!rb.model_path.empty()) {
    try {
      model = LoadRobotWithTool(rb.model_path, s.tool_path, true);
    } catch (const std::exception& e) { r.Fail(rb_node["model"], "belief.robot.model", e.what()); }
  }
  try {
    s.tracker_robot = BelievedRobot(rb, s.robot, std::move(model), s.seed);
  } catch (const std::invalid_argument& e) {
    r.Fail(rb_node["model"] ? rb_node["model"] : rb_node, "belief.robot.model", e.what());
  }
  AttachUnmodelled(rb.unmodelled, s.robot);
  s.servo = ServoFromYaml(root["servo"], r, s.tracker_robot);
  s.safety = SafetyFromYaml(root["safety"], r);
  s.safety_monitored = root["safety"] && !root["safety"].IsNull();
  if (s.servo && root["servo"]["settle_band_mm"]) {
    s.settle_band_m = r.NumberAt(root["servo"]["settle_band_mm"], "servo.settle_band_mm",
                                 config::Range::Above(0)) *
                      1e-3;
  }
  return s;
}

}  // namespace armsight::harness
