#include "sim/world/environment_yaml.hpp"

#include "config/yaml_fields.hpp"

#include <cmath>
#include <stdexcept>

namespace armsight::sim {

Eigen::Quaterniond FromRpyDeg(const Eigen::Vector3d& rpy_deg) {
  const Eigen::Vector3d r = rpy_deg * M_PI / 180.0;
  return Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX());
}

Shape ShapeFromYaml(const YAML::Node& n, const config::YamlReader& r, const std::string& path) {
  const std::string type = r.Text(n, "shape", path);
  Shape s;
  if (type == "box") {
    s = Shape::Box(r.Vector3(n, "size", path));
  } else if (type == "cylinder") {
    s = Shape::Cylinder(r.Number(n, "radius", path), r.Number(n, "length", path));
  } else if (type == "capsule") {
    s = Shape::Capsule(r.Number(n, "radius", path), r.Number(n, "length", path));
  } else if (type == "sphere") {
    s = Shape::Sphere(r.Number(n, "radius", path));
  } else {
    r.Fail(n["shape"], path + ".shape",
           "expected box, cylinder, capsule or sphere, got '" + type + "'");
  }
  return s;  // validated with the environment
}

Environment EnvironmentFromYaml(const YAML::Node& node, const config::YamlReader& r,
                                const std::string& key_path) {
  Environment env;
  if (!node) return env;
  r.CheckKeys(node, key_path, {"table", "obstacles", "occluders"});
  if (const YAML::Node t = node["table"]) {
    const std::string path = key_path + ".table";
    r.CheckKeys(t, path, {"enabled", "size", "offset_xy"});
    env.table.enabled = r.Bool(t, "enabled", path, true);
    if (t["size"]) env.table.size = r.Vector3(t, "size", path);
    if (t["offset_xy"]) env.table.offset_xy = r.Vector(t, "offset_xy", path, 2);
  }
  if (const YAML::Node list = node["obstacles"]) {
    if (!list.IsSequence()) r.Fail(list, key_path + ".obstacles", "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node o = list[i];
      const std::string path = key_path + ".obstacles[" + std::to_string(i) + "]";
      r.CheckKeys(o, path, {"name", "shape", "size", "radius", "length", "xyz", "rpy_deg"});
      Obstacle ob;
      ob.name = r.Text(o, "name", path, "obstacle_" + std::to_string(i));
      ob.shape = ShapeFromYaml(o, r, path);
      ob.T_world_object = Eigen::Isometry3d::Identity();
      ob.T_world_object.translation() = r.Vector3(o, "xyz", path);
      if (o["rpy_deg"])
        ob.T_world_object.linear() = FromRpyDeg(r.Vector3(o, "rpy_deg", path)).toRotationMatrix();
      env.obstacles.push_back(ob);
    }
  }
  if (const YAML::Node list = node["occluders"]) {
    if (!list.IsSequence()) r.Fail(list, key_path + ".occluders", "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node o = list[i];
      const std::string path = key_path + ".occluders[" + std::to_string(i) + "]";
      r.CheckKeys(o, path, {"name", "shape", "size", "radius", "length", "path"});
      MovingOccluder oc;
      oc.name = r.Text(o, "name", path, "occluder_" + std::to_string(i));
      oc.shape = ShapeFromYaml(o, r, path);
      const YAML::Node keys = o["path"];
      if (!keys || !keys.IsSequence() || keys.size() == 0)
        r.Fail(keys ? keys : o, path + ".path", "expected a non-empty list of keyframes");
      for (size_t k = 0; k < keys.size(); ++k) {
        const std::string kp = path + ".path[" + std::to_string(k) + "]";
        r.CheckKeys(keys[k], kp, {"t", "xyz", "rpy_deg"});
        Keyframe kf;
        kf.time = r.Number(keys[k], "t", kp);
        kf.position = r.Vector3(keys[k], "xyz", kp);
        if (keys[k]["rpy_deg"]) kf.orientation = FromRpyDeg(r.Vector3(keys[k], "rpy_deg", kp));
        oc.path.push_back(kf);
      }
      env.occluders.push_back(oc);
    }
  }
  config::ValidateAt(
      r, node, key_path, [&] { env.ValidateOrThrow(); }, "environment.");
  return env;
}

}  // namespace armsight::sim
