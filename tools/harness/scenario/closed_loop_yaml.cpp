#include "harness/scenario/closed_loop_yaml.hpp"

#include "config/yaml_fields.hpp"
#include "sim/world/environment_yaml.hpp"

#include <cmath>

namespace armsight::harness {

namespace {
// One value for every joint, or one per joint; degrees in YAML.
Eigen::VectorXd PerJoint(const YAML::Node& n, const config::YamlReader& r, const std::string& path,
                         int dof) {
  if (n.IsScalar())
    return Eigen::VectorXd::Constant(1, r.NumberAt(n, path, config::Range::Above(0)) * M_PI / 180);
  if (!n.IsSequence() || static_cast<int>(n.size()) != dof) {
    r.Fail(n, path, "expected one number or a list of " + std::to_string(dof) + " (one per joint)");
  }
  Eigen::VectorXd v(dof);
  for (int j = 0; j < dof; ++j) v[j] = r.NumberAt(n[j], path, config::Range::Above(0)) * M_PI / 180;
  return v;
}
}  // namespace

std::optional<control::ServoConfig> ServoFromYaml(const YAML::Node& node,
                                                  const config::YamlReader& r,
                                                  const RobotModel& robot) {
  if (!node || node.IsNull()) return std::nullopt;
  const std::string key = "servo";
  if (!node.IsMap())
    r.Fail(node, key, "expected a map with target_deg or target_tcp, gains and limits");
  control::ServoConfig c;
  config::ReadFields(node, r, key, control::ServoFields(), c,
                     {"target_deg", "target_tcp", "max_velocity_deg_s", "max_acceleration_deg_s2",
                      "required_joints", "settle_band_mm"});
  const int dof = robot.dof();
  // `key: ~` (an `extends:` or `--set` removing an inherited target) is no target.
  const auto given = [&](const char* k) { return node[k] && !node[k].IsNull(); };
  if (given("target_deg") && given("target_tcp"))
    r.Fail(node["target_tcp"], key + ".target_tcp",
           "give either target_deg or target_tcp, not both");
  if (given("target_deg")) {
    const YAML::Node t = node["target_deg"];
    c.target_kind = control::ServoConfig::TargetKind::kJoints;
    c.target_q = r.VectorAt(t, key + ".target_deg", dof, M_PI / 180);
    for (int j = 0; j < dof; ++j) {
      const Joint& joint = robot.joints[robot.q_joints[j]];
      if (c.target_q[j] < joint.lower - 1e-9 || c.target_q[j] > joint.upper + 1e-9) {
        r.Fail(t, key + ".target_deg",
               "joint " + std::to_string(j + 1) + " (" + joint.name +
                   "): " + std::to_string(c.target_q[j] * 180 / M_PI) +
                   " deg is outside its limits [" + std::to_string(joint.lower * 180 / M_PI) +
                   ", " + std::to_string(joint.upper * 180 / M_PI) + "]");
      }
    }
  } else if (given("target_tcp")) {
    const YAML::Node t = node["target_tcp"];
    const std::string path = key + ".target_tcp";
    if (!t.IsMap()) r.Fail(t, path, "expected a map with xyz (m) and rpy_deg, and optionally link");
    r.CheckKeys(t, path, {"xyz", "rpy_deg", "link"});
    c.target_kind = control::ServoConfig::TargetKind::kTcp;
    const Eigen::Vector3d xyz = r.Vector3(t, "xyz", path);
    const Eigen::Vector3d rpy =
        t["rpy_deg"] ? r.Vector3(t, "rpy_deg", path) : Eigen::Vector3d::Zero();
    c.T_base_tcp_target = Eigen::Translation3d(xyz) * sim::FromRpyDeg(rpy);
    c.tcp_link = r.Text(t, "link", path, "");
    if (!c.tcp_link.empty() && robot.FindLink(c.tcp_link) < 0)
      r.Fail(t["link"], path + ".link", "no link '" + c.tcp_link + "' in the robot");
  } else {
    r.Fail(node, key, "missing key 'target_deg' (a joint target) or 'target_tcp' (a TCP pose)");
  }
  if (const YAML::Node v = node["max_velocity_deg_s"])
    c.max_velocity = PerJoint(v, r, key + ".max_velocity_deg_s", dof);
  if (const YAML::Node a = node["max_acceleration_deg_s2"])
    c.max_acceleration = PerJoint(a, r, key + ".max_acceleration_deg_s2", dof);
  if (const YAML::Node js = node["required_joints"]) {
    if (!js.IsSequence())
      r.Fail(js, key + ".required_joints", "expected a list of joint numbers (1-based)");
    for (const auto& j : js)
      c.required_joints.push_back(
          r.IntegerAt(j, key + ".required_joints", config::Range::Closed(1, dof)) - 1);
  }
  config::ValidateAt(
      r, node, key, [&] { c.ValidateOrThrow(dof); }, "servo.");
  return c;
}

control::SafetyConfig SafetyFromYaml(const YAML::Node& node, const config::YamlReader& r) {
  control::SafetyConfig c;
  if (!node || node.IsNull()) return c;
  const std::string key = "safety";
  if (!node.IsMap())
    r.Fail(node, key, "expected a map (enabled, human_speed_m_s, reaction_time_s, ...)");
  c.enabled = true;  // a safety: section is on unless it says enabled: false
  config::ReadFields(node, r, key, control::SafetyFields(), c, {"workspace_min", "workspace_max"});
  if (node["workspace_min"]) c.obstacles.workspace.min() = r.Vector3(node, "workspace_min", key);
  if (node["workspace_max"]) c.obstacles.workspace.max() = r.Vector3(node, "workspace_max", key);
  config::ValidateAt(
      r, node, key, [&] { c.ValidateOrThrow(); }, "safety.");
  return c;
}

}  // namespace armsight::harness
