#include "harness/scenario.hpp"

#include "harness/robot_args.hpp"
#include "harness/scenario_tree.hpp"
#include "sim/sensor_model_yaml.hpp"
#include "sim/environment_yaml.hpp"
#include "sim/trajectory_yaml.hpp"
#include "sim/yaml_reader.hpp"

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

std::vector<int> ScoredJointsFromYaml(const YAML::Node& sc, const sim::YamlReader& r, int dof) {
  std::vector<int> joints;
  for (int j = 0; j < dof; ++j) joints.push_back(j);
  if (!sc) return joints;
  r.CheckKeys(sc, "scoring", {"joints"});
  if (const YAML::Node js = sc["joints"]) {
    if (!js.IsSequence() || js.size() == 0) r.Fail(js, "scoring.joints", "expected a non-empty list of joint numbers (1-based)");
    joints.clear();
    for (const auto& v : js) {
      int j = 0;
      try {
        j = v.as<int>();
      } catch (const YAML::Exception&) {
        r.Fail(v, "scoring.joints", "expected a joint number, got '" + v.Scalar() + "'");
      }
      if (j < 1 || j > dof) r.Fail(v, "scoring.joints", "joint " + std::to_string(j) + " out of range 1.." + std::to_string(dof));
      joints.push_back(j - 1);
    }
  }
  return joints;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  const ScenarioTree tree = LoadScenarioTree(path, overrides);
  const YAML::Node& root = tree.root;
  const sim::YamlReader& r = tree.reader;
  r.CheckKeys(root, "scenario", {"name", "robot", "rig", "cameras", "sensor", "environment", "trajectory", "joints_deg",
                                 "physics", "tracker", "timing", "scoring", "duration_s", "seed"});
  const std::string dir = fs::path(path).parent_path().string();
  Scenario s;
  s.file = path;
  s.name = r.Text(root, "name", "scenario", fs::path(path).stem().string());

  const YAML::Node robot = root["robot"];
  if (!robot) r.Fail(root, "scenario", "missing key 'robot'");
  r.CheckKeys(robot, "robot", {"path", "tool"});
  s.robot_path = Relative(dir, r.Text(robot, "path", "robot"));
  s.tool_path = Relative(dir, r.Text(robot, "tool", "robot", ""));
  try {
    s.robot = LoadRobotWithTool(s.robot_path, s.tool_path, true);
  } catch (const std::exception& e) {
    r.Fail(robot["path"], "robot.path", e.what());
  }

  if (root["rig"] && root["cameras"]) r.Fail(root["cameras"], "cameras", "give either 'rig' or 'cameras', not both");
  if (root["rig"]) {
    const std::string rig = Relative(dir, r.Text(root, "rig", "scenario"));
    try {
      s.cameras = sim::LoadRig(rig);
    } catch (const std::exception& e) {
      r.Fail(root["rig"], "rig", e.what());
    }
  } else if (root["cameras"]) {
    s.cameras = sim::RigFromYaml(root["cameras"], r, "cameras");
  } else {
    r.Fail(root, "scenario", "no camera: give 'rig' (a rig file) or a 'cameras' list");
  }
  if (s.cameras.empty()) r.Fail(root["rig"] ? root["rig"] : root["cameras"], "cameras", "no camera in the rig");
  if (const YAML::Node sensor = root["sensor"]) {
    for (auto& c : s.cameras) c.sensor = sim::SensorModelFromYaml(sensor, r, "sensor", c.sensor);
  }

  s.environment = sim::EnvironmentFromYaml(root["environment"], r, "environment");

  if (root["trajectory"] && root["joints_deg"]) r.Fail(root["joints_deg"], "joints_deg", "give either 'trajectory' or 'joints_deg'");
  const double duration = r.Number(root, "duration_s", "scenario", -1.0);
  if (root["trajectory"]) {
    s.trajectory = std::make_shared<sim::Trajectory>(sim::TrajectoryFromYaml(root["trajectory"], s.robot, r.FileOf(root["trajectory"])));
  } else {
    const Eigen::VectorXd q = root["joints_deg"] ? Eigen::VectorXd(r.Vector(root, "joints_deg", "scenario", s.robot.dof()) * M_PI / 180.0)
                                                 : Eigen::VectorXd::Zero(s.robot.dof());
    try {
      s.trajectory = std::make_shared<sim::Trajectory>(s.robot, q, std::vector<sim::Segment>{sim::HoldSegment{std::max(duration, 1e-3)}});
    } catch (const std::invalid_argument& e) {
      r.Fail(root["joints_deg"], "joints_deg", e.what());
    }
  }
  s.duration_s = duration >= 0 ? duration : s.trajectory->Duration();
  if (!(s.duration_s > 0)) r.Fail(root["duration_s"], "duration_s", "expected > 0");
  s.physics.kinematic = true;
  if (const YAML::Node p = root["physics"]) {
    r.CheckKeys(p, "physics", {"mode", "dt_s", "gravity"});
    const std::string mode = r.Text(p, "mode", "physics", "kinematic");
    if (mode != "kinematic" && mode != "dynamic") r.Fail(p["mode"], "physics.mode", "expected kinematic or dynamic, got '" + mode + "'");
    s.physics.kinematic = mode == "kinematic";
    s.physics.physics_dt = r.Number(p, "dt_s", "physics", s.physics.physics_dt);
    if (!r.Bool(p, "gravity", "physics", true)) s.physics.gravity.setZero();
    try {
      s.physics.ValidateOrThrow();
    } catch (const std::invalid_argument& e) {
      r.Fail(p, "physics", e.what());
    }
  }
  s.tracker = TrackerFromYaml(root["tracker"], r);
  if (const YAML::Node t = root["timing"]) {
    r.CheckKeys(t, "timing", {"mode", "slowdown"});
    const std::string mode = r.Text(t, "mode", "timing", "lockstep");
    if (mode != "lockstep" && mode != "realtime") r.Fail(t["mode"], "timing.mode", "expected lockstep or realtime, got '" + mode + "'");
    s.timing.realtime = mode == "realtime";
    s.timing.slowdown = r.Number(t, "slowdown", "timing", 1.0);
    if (!(s.timing.slowdown > 0) || !std::isfinite(s.timing.slowdown)) r.Fail(t["slowdown"], "timing.slowdown", "expected a number > 0");
  }
  s.scored_joints = ScoredJointsFromYaml(root["scoring"], r, s.robot.dof());
  const double seed = r.Number(root, "seed", "scenario", 1.0);
  if (seed < 0 || seed != std::floor(seed)) r.Fail(root["seed"], "seed", "expected a non-negative whole number");
  s.seed = static_cast<std::uint64_t>(seed);
  return s;
}

}  // namespace armsight::harness
