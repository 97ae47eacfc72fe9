#include "robots/urdf_loader.hpp"

#include "robots/mesh_io.hpp"
#include "robots/primitives.hpp"
#include "robots/resource_path.hpp"
#include "robots/urdf_xml_check.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <queue>
#include <sstream>
#include <stdexcept>

namespace armsight {
namespace fs = std::filesystem;
namespace {

using urdf_xml::Fail;
using urdf_xml::SourceMap;
using urdf_xml::ValidateXml;

/// Collects urdfdom's console messages so that they end up in the exception, not on stderr.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages += (messages.empty() ? "" : "; ") + text;
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string messages;
  std::string errors;  ///< urdfdom goes on after an error, dropping the element it could not read
};

urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& xml, const std::string& source) {
  static std::mutex mutex;  // console_bridge's handler is global
  std::lock_guard<std::mutex> lock(mutex);
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    Fail(source, 0,
         "urdfdom cannot parse the URDF: " +
             (handler.messages.empty() ? std::string("(no reason given)") : handler.messages));
  }
  if (!handler.errors.empty()) Fail(source, 0, "urdfdom: " + handler.errors);
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

std::string Numbers(std::initializer_list<double> values) {
  std::ostringstream out;
  for (double v : values) out << (out.tellp() > 0 ? " " : "") << v;
  return out.str();
}

/// Every value finite and > 0 (a size, a radius), else "WHAT: expected positive finite ..., got
/// ...".
void RequirePositive(const std::string& source, int line, const std::string& what,
                     std::initializer_list<double> values) {
  for (double v : values) {
    if (!(std::isfinite(v) && v > 0)) {
      Fail(source, line, what + ": expected positive finite values, got " + Numbers(values));
    }
  }
}

void RequireFinite(const std::string& source, int line, const std::string& what,
                   std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v))
      Fail(source, line, what + ": expected finite values, got " + Numbers(values));
  }
}

/// An <origin xyz rpy>: urdfdom keeps the rotation as a quaternion; a NaN in rpy makes it NaN.
void RequireFinitePose(const std::string& source, int line, const std::string& what,
                       const urdf::Pose& p) {
  double roll = 0, pitch = 0, yaw = 0;
  p.rotation.getRPY(roll, pitch, yaw);
  const bool finite = std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
                      std::isfinite(p.position.z) && std::isfinite(p.rotation.x) &&
                      std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) &&
                      std::isfinite(p.rotation.w);
  if (!finite) {
    Fail(source, line,
         what + " <origin>: expected finite xyz and rpy, got xyz " +
             Numbers({p.position.x, p.position.y, p.position.z}) + ", rpy " +
             Numbers({roll, pitch, yaw}));
  }
}

class GeometryLoader {
 public:
  GeometryLoader(std::string source) : source_(std::move(source)) {
    urdf_dir_ = fs::path(source_).parent_path().string();
    if (urdf_dir_.empty()) urdf_dir_ = ".";
  }

  /// Geometry of one <visual>/<collision>, in the link frame.
  Mesh Load(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& what, int line,
            std::vector<std::string>& mesh_files) {
    RequireFinitePose(source_, line, what, origin);
    Mesh mesh;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        RequirePositive(source_, line, what + " <box size>", {b.dim.x, b.dim.y, b.dim.z});
        mesh = MakeBox({b.dim.x, b.dim.y, b.dim.z});
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        RequirePositive(source_, line, what + " <cylinder radius>", {c.radius});
        RequirePositive(source_, line, what + " <cylinder length>", {c.length});
        mesh = MakeCylinder(c.radius, c.length, 32);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const double radius = static_cast<const urdf::Sphere&>(g).radius;
        RequirePositive(source_, line, what + " <sphere radius>", {radius});
        mesh = MakeSphere(radius, 2);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        // A negative scale mirrors (Mesh::Scaled keeps the triangles outward); zero flattens.
        for (double v : {m.scale.x, m.scale.y, m.scale.z}) {
          if (!std::isfinite(v) || v == 0) {
            Fail(source_, line,
                 what + " <mesh scale>: expected finite non-zero factors, got " +
                     Numbers({m.scale.x, m.scale.y, m.scale.z}));
          }
        }
        std::string path;
        try {
          path = ResolveResourceUri(m.filename, urdf_dir_);
        } catch (const std::exception& e) { Fail(source_, line, what + ": " + e.what()); }
        if (!fs::exists(path)) {
          Fail(source_, line,
               what + ": mesh file not found: '" + m.filename + "' (looked at " + path + ")");
        }
        auto it = cache_.find(path);
        if (it == cache_.end()) {
          try {
            it = cache_.emplace(path, LoadMesh(path)).first;
          } catch (const std::exception& e) { Fail(source_, line, what + ": " + e.what()); }
        }
        mesh = it->second.Scaled({m.scale.x, m.scale.y, m.scale.z});
        mesh_files.push_back(path);
        break;
      }
    }
    return mesh.Transformed(ToIsometry(origin));
  }

 private:
  std::string source_;
  std::string urdf_dir_;
  std::map<std::string, Mesh> cache_;
};

JointType ToJointType(int urdf_type) {
  switch (urdf_type) {
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    default:
      return JointType::kFixed;  // other types were rejected by ValidateXml
  }
}

}  // namespace

// Long (over ~80 lines) on purpose: reads the URDF's elements in document order, one block each,
// sharing the error context (file, link, joint).
RobotModel ParseUrdf(const std::string& xml, const std::string& source,
                     const UrdfLoadOptions& options) {
  const SourceMap lines = ValidateXml(xml, source);
  const urdf::ModelInterfaceSharedPtr urdf = ParseWithUrdfdom(xml, source);
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) Fail(source, 0, "the URDF has no root link");

  RobotModel model;
  model.name = urdf->getName();
  model.source = source;
  GeometryLoader geometry(source);

  // Breadth-first from the root: parents before children; siblings in document order.
  std::queue<std::pair<urdf::LinkConstSharedPtr, int>> pending;  // link, parent joint
  pending.push({root, -1});
  while (!pending.empty()) {
    const auto [ulink, parent_joint] = pending.front();
    pending.pop();
    const int link_index = static_cast<int>(model.links.size());
    Link link;
    link.name = ulink->name;
    link.parent_joint = parent_joint;
    if (parent_joint >= 0) model.joints[parent_joint].child_link = link_index;
    if (ulink->inertial) {
      const auto& in = *ulink->inertial;
      const int line = lines.link_line.count(link.name) ? lines.link_line.at(link.name) : 0;
      const std::string what = "link '" + link.name + "' <inertial>";
      RequireFinitePose(source, line, what, in.origin);
      if (!(std::isfinite(in.mass) && in.mass >= 0)) {
        Fail(source, line,
             what + " <mass value>: expected a finite mass >= 0 kg, got " + Numbers({in.mass}));
      }
      RequireFinite(source, line, what + " <inertia>",
                    {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz});
      const Eigen::Isometry3d T = ToIsometry(in.origin);
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      link.inertial.mass = in.mass;
      link.inertial.com = T.translation();
      link.inertial.inertia = T.linear() * I * T.linear().transpose();
    }
    if (options.load_geometry) {
      const auto load_all = [&](const auto& items, const std::vector<int>& item_lines,
                                const char* tag, Mesh& out) {
        for (size_t i = 0; i < items.size(); ++i) {
          if (!items[i] || !items[i]->geometry) continue;
          const int line = i < item_lines.size() ? item_lines[i] : 0;
          out.Append(geometry.Load(*items[i]->geometry, items[i]->origin,
                                   "link '" + link.name + "' <" + tag + ">", line,
                                   link.mesh_files));
        }
      };
      const auto vl = lines.visual_mesh_lines.find(link.name);
      const auto cl = lines.collision_mesh_lines.find(link.name);
      const std::vector<int> none;
      load_all(ulink->visual_array, vl != lines.visual_mesh_lines.end() ? vl->second : none,
               "visual", link.visual);
      load_all(ulink->collision_array, cl != lines.collision_mesh_lines.end() ? cl->second : none,
               "collision", link.collision);
      if (link.collision.empty()) link.collision = link.visual;
    }
    model.links.push_back(std::move(link));

    std::vector<urdf::JointSharedPtr> children = ulink->child_joints;
    std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return lines.joint_order.at(a->name) < lines.joint_order.at(b->name);
    });
    for (const auto& uj : children) {
      Joint j;
      j.name = uj->name;
      j.type = ToJointType(uj->type);
      j.parent_link = link_index;
      const int joint_line = lines.joint_line.at(j.name);
      RequireFinitePose(source, joint_line, "joint '" + j.name + "'",
                        uj->parent_to_joint_origin_transform);
      j.T_parent_joint = ToIsometry(uj->parent_to_joint_origin_transform);
      if (j.type != JointType::kFixed) {
        const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
        RequireFinite(source, joint_line, "joint '" + j.name + "' <axis xyz>",
                      {axis.x(), axis.y(), axis.z()});
        if (!(axis.norm() > 1e-9)) {
          Fail(source, lines.joint_line.at(j.name), "joint '" + j.name + "' has a zero axis");
        }
        j.axis = axis.normalized();
      }
      if (j.type == JointType::kContinuous) {
        j.lower = -INFINITY;
        j.upper = INFINITY;
      } else if (uj->limits) {
        j.lower = uj->limits->lower;
        j.upper = uj->limits->upper;
      }
      if (uj->limits) {
        RequireFinite(
            source, joint_line, "joint '" + j.name + "' <limit>",
            {uj->limits->lower, uj->limits->upper, uj->limits->velocity, uj->limits->effort});
        j.max_velocity = uj->limits->velocity;
        j.max_effort = uj->limits->effort;
      }
      if (j.type != JointType::kContinuous && j.type != JointType::kFixed &&
          !(j.lower <= j.upper)) {
        Fail(source, lines.joint_line.at(j.name),
             "joint '" + j.name + "': expected lower <= upper limit, got " +
                 std::to_string(j.lower) + " > " + std::to_string(j.upper));
      }
      model.joints.push_back(j);
      const auto child = urdf->getLink(uj->child_link_name);
      pending.push({child, static_cast<int>(model.joints.size()) - 1});
    }
  }

  // q: the independent moving joints, in document order; then mimic joints point into q.
  std::vector<int> moving;
  for (size_t i = 0; i < model.joints.size(); ++i) {
    if (model.joints[i].type != JointType::kFixed && !urdf->getJoint(model.joints[i].name)->mimic) {
      moving.push_back(static_cast<int>(i));
    }
  }
  std::sort(moving.begin(), moving.end(), [&](int a, int b) {
    return lines.joint_order.at(model.joints[a].name) < lines.joint_order.at(model.joints[b].name);
  });
  for (size_t k = 0; k < moving.size(); ++k) model.joints[moving[k]].q_index = static_cast<int>(k);
  model.q_joints = moving;
  for (auto& j : model.joints) {
    const auto mimic = urdf->getJoint(j.name)->mimic;
    if (j.type == JointType::kFixed || !mimic) continue;
    const auto leader = std::find_if(model.joints.begin(), model.joints.end(),
                                     [&](const Joint& o) { return o.name == mimic->joint_name; });
    if (leader == model.joints.end() || leader->q_index < 0) {
      Fail(source, lines.joint_line.at(j.name),
           "joint '" + j.name + "' mimics '" + mimic->joint_name +
               "', which is not an independent joint");
    }
    RequireFinite(source, lines.joint_line.at(j.name),
                  "joint '" + j.name + "' <mimic multiplier offset>",
                  {mimic->multiplier, mimic->offset});
    j.mimic_q_index = leader->q_index;
    j.mimic_multiplier = mimic->multiplier;
    j.mimic_offset = mimic->offset;
  }
  return model;
}

std::string FindUrdf(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error("robot path not found: " + path);
  if (!fs::is_directory(path, ec)) return path;
  std::vector<std::string> found;
  for (const fs::path& dir : {fs::path(path), fs::path(path) / "urdf"}) {
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.is_regular_file() && entry.path().extension() == ".urdf") {
        found.push_back(entry.path().string());
      }
    }
    if (!found.empty()) break;
  }
  std::sort(found.begin(), found.end());
  if (found.empty()) {
    throw std::runtime_error("no URDF (*.urdf) in robot folder " + path + " (nor in its urdf/)");
  }
  if (found.size() > 1) {
    std::string list;
    for (const auto& f : found) list += "\n  " + f;
    throw std::runtime_error("robot folder " + path + " holds several URDFs; pass one:" + list);
  }
  return found.front();
}

RobotModel LoadRobot(const std::string& path, const UrdfLoadOptions& options) {
  const std::string file = FindUrdf(path);
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read URDF " + file);
  std::stringstream text;
  text << in.rdbuf();
  return ParseUrdf(text.str(), file, options);
}

}  // namespace armsight
