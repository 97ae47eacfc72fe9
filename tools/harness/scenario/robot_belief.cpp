#include "harness/scenario/robot_belief.hpp"

#include "config/yaml_fields.hpp"
#include "harness/scenario/belief.hpp"
#include "sim/cameras/camera_capture.hpp"
#include "sim/world/environment_yaml.hpp"

#include <cstdio>
#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

namespace armsight::harness {
namespace {
std::string FixedText(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
}  // namespace
namespace {

constexpr std::uint64_t kRobotBeliefSalt = 0x12B0BE11EFull;  // differs from the cameras' draws

struct Sizes {
  double link_error_m = 0, joint_zero_error_rad = 0, joint_stiffness = 0;
};

const std::vector<config::Field<Sizes>>& SizeFields() {
  static const std::vector<config::Field<Sizes>> f = {
      config::Number("link_error_mm", &Sizes::link_error_m, config::Range::Closed(0, 1000), 1e-3),
      config::Angle("joint_zero_error_deg", &Sizes::joint_zero_error_rad,
                    config::Range::Closed(0, 180)),
      config::Number("joint_stiffness_nm_per_rad", &Sizes::joint_stiffness,
                     config::Range::AtLeast(0)),
  };
  return f;
}

std::string Names(const RobotModel& robot) {
  std::string s;
  for (int i = 0; i < robot.dof(); ++i) s += (i ? ", " : "") + robot.JointName(i);
  return s;
}

}  // namespace

RobotBelief RobotBeliefFromYaml(const YAML::Node& node, const config::YamlReader& r,
                                const std::string& dir, const RobotModel& truth) {
  RobotBelief b;
  if (!node || node.IsNull()) return b;
  const std::string key = "belief.robot";
  if (!node.IsMap())
    r.Fail(node, key,
           "expected a map with model, link_error_mm, joint_zero_error_deg or unmodelled");
  Sizes sizes;
  config::ReadFields(node, r, key, SizeFields(), sizes,
                     {"model", "unmodelled", "encoder_offset_deg"});
  b.link_error_m = sizes.link_error_m;
  b.joint_zero_error_rad = sizes.joint_zero_error_rad;
  b.joint_stiffness = sizes.joint_stiffness;
  if (const YAML::Node e = node["encoder_offset_deg"]) {
    b.encoder_offset = r.VectorAt(e, key + ".encoder_offset_deg", truth.dof(), M_PI / 180);
    for (Eigen::Index j = 0; j < b.encoder_offset.size(); ++j) {
      if (std::abs(b.encoder_offset[j]) > M_PI / 2) {
        r.Fail(e, key + ".encoder_offset_deg",
               "expected offsets within +-90 deg, got " +
                   std::to_string(b.encoder_offset[j] * 180 / M_PI) + " for joint " +
                   std::to_string(j + 1));
      }
    }
  }
  if (node["model"]) {
    const std::string text = r.Text(node, "model", key);
    b.model_path = std::filesystem::path(text).is_absolute()
                       ? text
                       : (std::filesystem::path(dir) / text).string();
  }
  if (const YAML::Node list = node["unmodelled"]) {
    if (!list.IsSequence()) r.Fail(list, key + ".unmodelled", "expected a list of objects");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node o = list[i];
      const std::string path = key + ".unmodelled[" + std::to_string(i) + "]";
      if (!o.IsMap())
        r.Fail(o, path, "expected a map with name, link, shape, its sizes, xyz and rpy_deg");
      r.CheckKeys(
          o, path,
          {"name", "link", "shape", "size", "radius", "length", "xyz", "rpy_deg", "mass_kg"});
      Attachment a;
      a.name = r.Text(o, "name", path, "unmodelled_" + std::to_string(i));
      a.link = r.Text(o, "link", path);
      if (truth.FindLink(a.link) < 0) {
        std::string links;
        for (const Link& l : truth.links) links += (links.empty() ? "" : ", ") + l.name;
        r.Fail(o["link"], path + ".link",
               "no link '" + a.link + "' in the robot (links: " + links + ")");
      }
      a.shape = sim::ShapeFromYaml(o, r, path);
      config::ValidateAt(
          r, o, path, [&] { a.shape.ValidateOrThrow(path); }, path + ".");
      const Eigen::Vector3d xyz = o["xyz"] ? r.Vector3(o, "xyz", path) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d rpy =
          o["rpy_deg"] ? r.Vector3(o, "rpy_deg", path) : Eigen::Vector3d::Zero();
      a.T_link_object = Eigen::Translation3d(xyz) * sim::FromRpyDeg(rpy);
      if (o["mass_kg"])
        a.mass_kg = r.NumberAt(o["mass_kg"], path + ".mass_kg", config::Range::Closed(0, 1000));
      b.unmodelled.push_back(a);
    }
  }
  return b;
}

RobotModel BelievedRobot(const RobotBelief& b, const RobotModel& truth, RobotModel model,
                         std::uint64_t seed) {
  if (model.dof() != truth.dof() || Names(model) != Names(truth)) {
    throw std::invalid_argument("the tracker's model moves joints [" + Names(model) +
                                "], the scenario's robot [" + Names(truth) +
                                "]: they must be the same, in the same order");
  }
  const std::string tcp = truth.links[TcpLink(truth)].name;
  if (model.FindLink(tcp) < 0) {
    throw std::invalid_argument("the tracker's model has no link '" + tcp +
                                "' (the scenario's robot's TCP)");
  }
  for (int i = 0; i < model.dof(); ++i) {
    Joint& j = model.joints[model.q_joints[i]];
    std::mt19937_64 rng(sim::FrameSeed(seed ^ kRobotBeliefSalt, i, -1));
    // Always draw both, so that one error's direction does not depend on the other's size.
    const Eigen::Vector3d dir = RandomDirection(rng);
    const double sign = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0;
    j.T_parent_joint.translation() += b.link_error_m * dir;
    if (j.type == JointType::kRevolute || j.type == JointType::kContinuous) {
      // The believed joint frame at q is the true one at q + sign * error: a zero offset.
      j.T_parent_joint.linear() =
          j.T_parent_joint.linear() *
          Eigen::AngleAxisd(sign * b.joint_zero_error_rad, j.axis).toRotationMatrix();
    }
  }
  return model;
}

void AttachUnmodelled(const std::vector<Attachment>& unmodelled, RobotModel& truth) {
  for (const Attachment& a : unmodelled) {
    Link& link = truth.links[truth.LinkIndex(a.link)];
    Mesh m = sim::ShapeMesh(a.shape);
    for (auto& v : m.vertices) v = a.T_link_object * v;
    for (Mesh* target : {&link.visual, &link.collision}) {
      const int offset = static_cast<int>(target->vertices.size());
      target->vertices.insert(target->vertices.end(), m.vertices.begin(), m.vertices.end());
      for (const auto& t : m.triangles)
        target->triangles.emplace_back(t[0] + offset, t[1] + offset, t[2] + offset);
    }
    if (a.mass_kg > 0) {
      // A point mass at the object's origin joins the link: new centre of mass, and both inertias
      // moved to it (parallel-axis theorem, I + m (|d|^2 1 - d d^T)).
      Inertial& in = link.inertial;
      const double m = in.mass + a.mass_kg;
      const Eigen::Vector3d p = a.T_link_object.translation();
      const Eigen::Vector3d com = (in.mass * in.com + a.mass_kg * p) / m;
      const auto shift = [](double mass, const Eigen::Vector3d& d) {
        return Eigen::Matrix3d(mass *
                               (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
      };
      in.inertia = in.inertia + shift(in.mass, in.com - com) + shift(a.mass_kg, p - com);
      in.mass = m;
      in.com = com;
    }
  }
}

nlohmann::ordered_json RobotBeliefSummary(const RobotBelief& b, const RobotModel& truth,
                                          const RobotModel& believed) {
  nlohmann::ordered_json j;
  j["model"] = b.model_path.empty() ? truth.source : believed.source;
  j["link_error_mm"] = b.link_error_m * 1e3;
  j["joint_zero_error_deg"] = b.joint_zero_error_rad * 180 / M_PI;
  if (b.joint_stiffness > 0) j["joint_stiffness_nm_per_rad"] = b.joint_stiffness;
  nlohmann::ordered_json unmodelled = nlohmann::ordered_json::array();
  for (const Attachment& a : b.unmodelled) {
    unmodelled.push_back(a.name + " on " + a.link +
                         (a.mass_kg > 0 ? " (" + FixedText(a.mass_kg, 2) + " kg)" : std::string()));
  }
  j["unmodelled"] = unmodelled;
  if (b.HasEncoderOffset()) {
    std::vector<double> deg;
    for (Eigen::Index k = 0; k < b.encoder_offset.size(); ++k)
      deg.push_back(b.encoder_offset[k] * 180 / M_PI);
    j["encoder_offset_deg"] = deg;
  }
  return j;
}

}  // namespace armsight::harness
