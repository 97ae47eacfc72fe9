#include "harness/scenario/belief.hpp"

#include "config/yaml_fields.hpp"
#include "sim/cameras/camera_capture.hpp"

#include <cmath>
#include <random>

namespace armsight::harness {

namespace {

constexpr std::uint64_t kBeliefSalt =
    0xBE11EF5EEDull;  // the belief's draws differ from the noise's

struct Extrinsics {
  double error_m = 0, error_rad = 0;
  int calibrate = 0;  // 0 none, 1 plane, 2 robot
  int poses = 3;
};
struct Intrinsics {
  double focal_error = 0, pp_error_px = 0, k1_error = 0;
};
struct Time {
  double stagger_s = 0, jitter_s = 0, latency_s = 0, stamp_jitter_s = 0;
};

const std::vector<config::Field<Extrinsics>>& ExtrinsicsFields() {
  static const std::vector<config::Field<Extrinsics>> f = {
      config::Number("error_mm", &Extrinsics::error_m, config::Range::AtLeast(0), 1e-3),
      config::Angle("error_deg", &Extrinsics::error_rad, config::Range::Closed(0, 180)),
      config::Choice(
          "calibrate", &Extrinsics::calibrate,
          std::vector<std::pair<std::string, int>>{{"none", 0}, {"plane", 1}, {"robot", 2}}),
      config::Integer("poses", &Extrinsics::poses, config::Range::Closed(1, 20)),
  };
  return f;
}
const std::vector<config::Field<Intrinsics>>& IntrinsicsFields() {
  static const std::vector<config::Field<Intrinsics>> f = {
      config::Number("focal_error_pct", &Intrinsics::focal_error, config::Range::Closed(0, 50),
                     1e-2),
      config::Number("principal_point_error_px", &Intrinsics::pp_error_px,
                     config::Range::AtLeast(0)),
      config::Number("k1_error", &Intrinsics::k1_error, config::Range::AtLeast(0)),
  };
  return f;
}
const std::vector<config::Field<Time>>& TimeFields() {
  static const std::vector<config::Field<Time>> f = {
      config::Number("stagger_s", &Time::stagger_s, config::Range::AtLeast(0)),
      config::Number("jitter_s", &Time::jitter_s, config::Range::AtLeast(0)),
      config::Number("latency_s", &Time::latency_s, config::Range::AtLeast(0)),
      config::Number("stamp_jitter_s", &Time::stamp_jitter_s, config::Range::AtLeast(0)),
  };
  return f;
}
const std::vector<config::Field<CameraOffset>>& OffsetFields() {
  using O = CameraOffset;
  static const std::vector<config::Field<O>> f = {
      config::Number("fx_scale", &O::fx_scale, config::Range::Above(0)),
      config::Number("fy_scale", &O::fy_scale, config::Range::Above(0)),
      config::Number("cx_px", &O::cx_px, config::Range::Finite()),
      config::Number("cy_px", &O::cy_px, config::Range::Finite()),
      config::Number("k1", &O::k1, config::Range::Finite()),
      config::Number("time_offset_s", &O::time_offset_s, config::Range::Finite()),
  };
  return f;
}

double Gaussian(std::uint64_t seed, double std) {
  if (std <= 0) return 0;
  std::mt19937_64 rng(seed);
  return std::normal_distribution<double>(0.0, std)(rng);
}

}  // namespace

Eigen::Vector3d RandomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v;
  do { v = Eigen::Vector3d(n(rng), n(rng), n(rng)); } while (v.norm() < 1e-9);
  return v.normalized();
}

bool Belief::IsTruth() const {
  if (extrinsic_error_m != 0 || extrinsic_error_rad != 0 || focal_error != 0 ||
      principal_point_error_px != 0 || k1_error != 0 || !calibrate.empty() || stagger_s != 0 ||
      jitter_s != 0 || latency_s != 0 || stamp_jitter_s != 0 || !robot.IsTruth()) {
    return false;
  }
  for (const auto& [name, o] : cameras) {
    if (!o.xyz_m.isZero(0) || !o.rpy_rad.isZero(0) || o.fx_scale != 1 || o.fy_scale != 1 ||
        o.cx_px != 0 || o.cy_px != 0 || o.k1 != 0 || o.time_offset_s != 0) {
      return false;
    }
  }
  return true;
}

Belief BeliefFromYaml(const YAML::Node& node, const config::YamlReader& r,
                      const std::vector<sim::CameraConfig>& cameras, const std::string& dir,
                      const RobotModel& robot) {
  Belief b;
  if (!node || node.IsNull()) return b;
  if (!node.IsMap())
    r.Fail(node, "belief", "expected a map with extrinsics, intrinsics, time, cameras or robot");
  r.CheckKeys(node, "belief", {"extrinsics", "intrinsics", "time", "cameras", "robot"});
  b.robot = RobotBeliefFromYaml(node["robot"], r, dir, robot);
  if (const YAML::Node e = node["extrinsics"]) {
    Extrinsics x;
    config::ReadFields(e, r, "belief.extrinsics", ExtrinsicsFields(), x);
    b.extrinsic_error_m = x.error_m;
    b.extrinsic_error_rad = x.error_rad;
    b.calibrate = x.calibrate == 1 ? "plane" : x.calibrate == 2 ? "robot" : "";
    b.calibration_poses = x.poses;
  }
  if (const YAML::Node i = node["intrinsics"]) {
    Intrinsics x;
    config::ReadFields(i, r, "belief.intrinsics", IntrinsicsFields(), x);
    b.focal_error = x.focal_error;
    b.principal_point_error_px = x.pp_error_px;
    b.k1_error = x.k1_error;
  }
  if (const YAML::Node t = node["time"]) {
    Time x;
    config::ReadFields(t, r, "belief.time", TimeFields(), x);
    b.stagger_s = x.stagger_s;
    b.jitter_s = x.jitter_s;
    b.latency_s = x.latency_s;
    b.stamp_jitter_s = x.stamp_jitter_s;
  }
  if (const YAML::Node cs = node["cameras"]) {
    if (!cs.IsMap()) r.Fail(cs, "belief.cameras", "expected a map from camera name to its errors");
    std::vector<std::string> names;
    for (const auto& c : cameras) names.push_back(c.name);
    r.CheckKeys(cs, "belief.cameras", names);
    for (const auto& kv : cs) {
      const std::string name = kv.first.as<std::string>();
      const std::string path = "belief.cameras." + name;
      const YAML::Node c = kv.second;
      if (!c.IsMap())
        r.Fail(c, path,
               "expected a map of xyz_mm, rpy_deg, fx_scale, fy_scale, cx_px, cy_px, k1, "
               "time_offset_s");
      CameraOffset o;
      config::ReadFields(c, r, path, OffsetFields(), o, {"xyz_mm", "rpy_deg"});
      for (const char* k : {"xyz_mm", "rpy_deg"}) {
        if (c[k] && !b.calibrate.empty()) {
          r.Fail(c[k], path + "." + k,
                 "not with belief.extrinsics.calibrate: the calibration decides the believed pose");
        }
      }
      if (c["xyz_mm"]) o.xyz_m = r.Vector3(c, "xyz_mm", path) * 1e-3;
      if (c["rpy_deg"]) o.rpy_rad = r.Vector3(c, "rpy_deg", path) * (M_PI / 180.0);
      b.cameras[name] = o;
    }
  }
  return b;
}

std::vector<CameraBelief> ResolveBelief(const Belief& b,
                                        const std::vector<sim::CameraConfig>& cameras,
                                        std::uint64_t seed) {
  std::vector<CameraBelief> out;
  for (size_t i = 0; i < cameras.size(); ++i) {
    const sim::CameraConfig& c = cameras[i];
    std::mt19937_64 rng(sim::FrameSeed(seed ^ kBeliefSalt, static_cast<int>(i), -1));
    // Always draw, so that one camera's errors do not depend on which sizes are zero.
    const Eigen::Vector3d t_dir = RandomDirection(rng);
    const Eigen::Vector3d r_axis = RandomDirection(rng);
    const Eigen::Vector3d pp_dir = RandomDirection(rng);
    std::uniform_int_distribution<int> coin(0, 1);
    const double focal_sign = coin(rng) ? 1.0 : -1.0;
    const double k1_sign = coin(rng) ? 1.0 : -1.0;

    // Seeded pose error, in the camera's optical frame: T_true_believed = (t, R).
    Eigen::Isometry3d T_true_believed = Eigen::Isometry3d::Identity();
    T_true_believed.linear() = Eigen::AngleAxisd(b.extrinsic_error_rad, r_axis).toRotationMatrix();
    T_true_believed.translation() = b.extrinsic_error_m * t_dir;
    CameraIntrinsics K = c.intrinsics;
    K.fx *= 1 + focal_sign * b.focal_error;
    K.fy *= 1 + focal_sign * b.focal_error;
    const Eigen::Vector2d pp = b.principal_point_error_px * pp_dir.head<2>().normalized();
    K.cx += pp.x();
    K.cy += pp.y();
    K.distortion.k1 += k1_sign * b.k1_error;
    double delay = b.stagger_s * static_cast<double>(i);

    if (const auto it = b.cameras.find(c.name); it != b.cameras.end()) {
      const CameraOffset& o = it->second;
      Eigen::Isometry3d T_offset = Eigen::Isometry3d::Identity();
      T_offset.linear() = (Eigen::AngleAxisd(o.rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(o.rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(o.rpy_rad.x(), Eigen::Vector3d::UnitX()))
                              .toRotationMatrix();
      T_offset.translation() = o.xyz_m;
      T_true_believed = T_true_believed * T_offset;
      K.fx *= o.fx_scale;
      K.fy *= o.fy_scale;
      K.cx += o.cx_px;
      K.cy += o.cy_px;
      K.distortion.k1 += o.k1;
      delay += o.time_offset_s;
    }
    CameraBelief cb;
    cb.T_world_camera = c.T_world_camera * T_true_believed;
    if (!b.calibrate.empty()) cb.calibration = "start guess (not calibrated yet)";
    cb.intrinsics = K;
    cb.capture_delay_s = delay;
    cb.pose_error_m = T_true_believed.translation().norm();
    cb.pose_error_rad = Eigen::AngleAxisd(T_true_believed.linear()).angle();
    out.push_back(cb);
  }
  return out;
}

double CaptureJitter(const Belief& b, std::uint64_t seed, int camera_index, long frame_index) {
  return Gaussian(sim::FrameSeed(seed ^ (kBeliefSalt + 1), camera_index, frame_index), b.jitter_s);
}

double StampError(const Belief& b, std::uint64_t seed, long frame_index) {
  return Gaussian(sim::FrameSeed(seed ^ (kBeliefSalt + 2), 0, frame_index), b.stamp_jitter_s);
}

nlohmann::ordered_json BeliefSummary(const Belief& b, const std::vector<sim::CameraConfig>& cameras,
                                     const std::vector<CameraBelief>& resolved) {
  nlohmann::ordered_json j;
  nlohmann::ordered_json cams = nlohmann::ordered_json::array();
  for (size_t i = 0; i < cameras.size() && i < resolved.size(); ++i) {
    const CameraBelief& r = resolved[i];
    const CameraIntrinsics& K = cameras[i].intrinsics;
    nlohmann::ordered_json c;
    c["name"] = cameras[i].name;
    c["pose_error_mm"] = r.pose_error_m * 1e3;
    c["pose_error_deg"] = r.pose_error_rad * 180 / M_PI;
    c["fx_error_pct"] = (r.intrinsics.fx / K.fx - 1) * 100;
    c["principal_point_error_px"] = std::hypot(r.intrinsics.cx - K.cx, r.intrinsics.cy - K.cy);
    c["capture_delay_ms"] = r.capture_delay_s * 1e3;
    if (!b.calibrate.empty()) c["calibration"] = r.calibration;
    cams.push_back(c);
  }
  j["cameras"] = cams;
  j["jitter_ms"] = b.jitter_s * 1e3;
  j["latency_ms"] = b.latency_s * 1e3;
  j["stamp_jitter_ms"] = b.stamp_jitter_s * 1e3;
  return j;
}

}  // namespace armsight::harness
