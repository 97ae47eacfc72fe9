#include "sim/world/trajectory_yaml.hpp"

#include "config/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace armsight::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

/// A cap: a number for every joint (one-entry vector) or a list of `dof`.
Eigen::VectorXd Cap(const config::YamlReader& r, const YAML::Node& n, const std::string& path,
                    int dof) {
  if (n.IsSequence()) return r.VectorAt(n, path, dof, kDegToRad);
  return Eigen::VectorXd::Constant(1, r.NumberAt(n, path) * kDegToRad);
}

/// YAML key of each Trajectory member named by TrajectoryError::field().
std::string YamlKey(const std::string& field) {
  if (field == "start") return "start_deg";
  if (field == "target") return "to_deg";
  if (field == "max_speed") return "speed_deg_s";
  if (field == "max_accel") return "accel_deg_s2";
  if (field == "amplitude") return "amplitude_deg";
  if (field == "peak_speed") return "peak_speed_deg_s";
  if (field == "duration") return "duration_s";
  if (field == "ramp") return "ramp_s";
  return field;
}

YAML::Node DegList(const Eigen::VectorXd& rad) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (Eigen::Index i = 0; i < rad.size(); ++i) list.push_back(rad[i] / kDegToRad);
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

/// A cap: left out when empty, a number when one value, else a list.
void PutCap(YAML::Node& map, const std::string& key, const Eigen::VectorXd& rad) {
  if (rad.size() == 1) map[key] = rad[0] / kDegToRad;
  if (rad.size() > 1) map[key] = DegList(rad);
}

}  // namespace

Trajectory TrajectoryFromYaml(const YAML::Node& node, const RobotModel& robot,
                              const std::string& file) {
  return TrajectoryFromYaml(node, robot, config::YamlReader(file), "trajectory");
}

Trajectory TrajectoryFromYaml(const YAML::Node& node, const RobotModel& robot,
                              const config::YamlReader& p, const std::string& root) {
  const int n = robot.dof();
  if (!node.IsMap()) p.Fail(node, root, "expected a map with keys start_deg, segments");
  p.CheckKeys(node, root, {"start_deg", "segments"});
  const Eigen::VectorXd q0 =
      p.VectorAt(p.Required(node, "start_deg", root), root + ".start_deg", n, kDegToRad);
  const YAML::Node list = p.Required(node, "segments", root);
  if (!list.IsSequence() || list.size() == 0) {
    p.Fail(list, root + ".segments", "expected a non-empty list of segments");
  }

  std::vector<Segment> segments;
  for (size_t k = 0; k < list.size(); ++k) {
    const YAML::Node s = list[k];
    const std::string path = root + ".segments[" + std::to_string(k) + "]";
    if (!s.IsMap()) p.Fail(s, path, "expected a map with a 'type' key (move, sine or hold)");
    const YAML::Node type_node = p.Required(s, "type", path);
    const std::string type = type_node.IsScalar() ? type_node.Scalar() : "";
    if (type == "move") {
      p.CheckKeys(s, path, {"type", "to_deg", "speed_deg_s", "accel_deg_s2"});
      MoveSegment m;
      m.target = p.VectorAt(p.Required(s, "to_deg", path), path + ".to_deg", n, kDegToRad);
      if (s["speed_deg_s"]) m.max_speed = Cap(p, s["speed_deg_s"], path + ".speed_deg_s", n);
      if (s["accel_deg_s2"]) m.max_accel = Cap(p, s["accel_deg_s2"], path + ".accel_deg_s2", n);
      segments.emplace_back(std::move(m));
    } else if (type == "sine") {
      p.CheckKeys(s, path, {"type", "amplitude_deg", "peak_speed_deg_s", "duration_s", "ramp_s"});
      SineSegment sine;
      sine.amplitude =
          p.VectorAt(p.Required(s, "amplitude_deg", path), path + ".amplitude_deg", n, kDegToRad);
      sine.peak_speed = p.VectorAt(p.Required(s, "peak_speed_deg_s", path),
                                   path + ".peak_speed_deg_s", n, kDegToRad);
      sine.duration = p.Number(s, "duration_s", path);
      if (s["ramp_s"]) sine.ramp = p.Number(s, "ramp_s", path);
      segments.emplace_back(std::move(sine));
    } else if (type == "hold") {
      p.CheckKeys(s, path, {"type", "duration_s"});
      HoldSegment hold;
      hold.duration = p.Number(s, "duration_s", path);
      segments.emplace_back(hold);
    } else {
      p.Fail(type_node, path + ".type", "expected move, sine or hold, got '" + type + "'");
    }
  }

  try {
    return Trajectory(robot, q0, std::move(segments));
  } catch (const TrajectoryError& e) {
    // Point at the offending value's key when the file has it, else at the segment.
    const YAML::Node at = e.segment() < 0 ? node : list[e.segment()];
    const std::string path =
        e.segment() < 0 ? root : root + ".segments[" + std::to_string(e.segment()) + "]";
    const std::string key = YamlKey(e.field());
    if (at[key]) p.Fail(at[key], path + "." + key, e.detail());
    p.Fail(at, path, e.detail());
  }
}

YAML::Node TrajectoryToYaml(const Trajectory& trajectory) {
  YAML::Node root(YAML::NodeType::Map);
  root["start_deg"] = DegList(trajectory.Start());
  YAML::Node list(YAML::NodeType::Sequence);
  for (const Segment& segment : trajectory.Segments()) {
    YAML::Node s(YAML::NodeType::Map);
    s["type"] = SegmentTypeName(segment);
    if (const auto* m = std::get_if<MoveSegment>(&segment)) {
      s["to_deg"] = DegList(m->target);
      PutCap(s, "speed_deg_s", m->max_speed);
      PutCap(s, "accel_deg_s2", m->max_accel);
    } else if (const auto* sine = std::get_if<SineSegment>(&segment)) {
      s["amplitude_deg"] = DegList(sine->amplitude);
      s["peak_speed_deg_s"] = DegList(sine->peak_speed);
      s["duration_s"] = sine->duration;
      s["ramp_s"] = sine->ramp;
    } else {
      s["duration_s"] = std::get<HoldSegment>(segment).duration;
    }
    s.SetStyle(YAML::EmitterStyle::Flow);
    list.push_back(s);
  }
  root["segments"] = list;
  return root;
}

}  // namespace armsight::sim
