#pragma once
// Analytic DepthViews for the sensor-model tests: simple worlds of (clipped) planes, ray cast per
// pixel, so the sensor tests need no renderer. The camera sits at the world origin looking
// along +z unless a pose is given (world frame = optical frame: x right, y down, z forward).

#include "robots/camera.hpp"
#include "sim/render/depth_view.hpp"
#include "sim/sensors/sensor_model.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace armsight::sim::synth {

/// A plane through `point` with normal `normal`, kept where every clip a.dot(x) <= b holds.
struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d(0, 0, 1);
  Eigen::Vector3d normal = Eigen::Vector3d(0, 0, -1);
  float albedo = 0.6f;
  std::uint16_t label = 1;
  std::vector<std::pair<Eigen::Vector3d, double>> clips;
};
using World = std::vector<Plane>;
using WorldAt = std::function<World(double t)>;

/// Exact depth, normal (facing the camera), label and albedo of every pixel.
inline DepthView RayCast(const World& world, const CameraIntrinsics& K,
                         const Eigen::Isometry3d& T_world_camera = Eigen::Isometry3d::Identity(),
                         double time = 0) {
  DepthView view;
  view.Resize(K);
  view.T_world_camera = T_world_camera;
  view.time = time;
  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d o = T_world_camera.translation();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray = Unproject(K, u, v, 1.0);  // z = 1 in the camera frame
      const Eigen::Vector3d d = R * ray;
      double best = std::numeric_limits<double>::infinity();
      const Plane* hit = nullptr;
      for (const Plane& p : world) {
        const double denom = p.normal.dot(d);
        if (std::abs(denom) < 1e-12) continue;
        const double t = p.normal.dot(p.point - o) / denom;
        if (!(t > 1e-9) || t >= best) continue;
        const Eigen::Vector3d x = o + t * d;
        bool kept = true;
        for (const auto& [a, b] : p.clips) kept = kept && a.dot(x) <= b;
        if (!kept) continue;
        best = t;
        hit = &p;
      }
      if (hit == nullptr) continue;
      const size_t i = view.Index(u, v);
      view.depth[i] = static_cast<float>(best);  // t along a ray with z = 1 is the depth
      Eigen::Vector3d n = R.transpose() * hit->normal.normalized();
      if (n.dot(ray) > 0) n = -n;
      view.normal[i] = n.cast<float>();
      view.label[i] = hit->label;
      view.albedo[i] = hit->albedo;
    }
  return view;
}

// ---- worlds (camera at the origin looking along +z) ----

/// The plane z = const, facing the camera.
inline World FrontoPlane(double z, float albedo = 0.6f) {
  Plane p;
  p.point = {0, 0, z};
  p.albedo = albedo;
  return {p};
}

/// The plane through (0, 0, z) turned by `tilt_rad` about the y axis (0 = fronto-parallel).
inline World TiltedPlane(double z, double tilt_rad, float albedo = 0.6f) {
  Plane p;
  p.point = {0, 0, z};
  p.normal = {std::sin(tilt_rad), 0, -std::cos(tilt_rad)};
  p.albedo = albedo;
  return {p};
}

/// A near plane at z_near in front of a far plane at z_far. The near one covers x >= x_edge +
/// slope * y (near_on_right) or x <= x_edge + slope * y; in the image its edge is the line
/// u = cx + fx (x_edge / z_near) + slope (v - cy).
inline World StepEdge(double z_near, double z_far, double x_edge = 0, bool near_on_right = true,
                      double slope = 0, float albedo = 0.6f) {
  Plane far;
  far.point = {0, 0, z_far};
  far.albedo = albedo;
  far.label = 1;
  Plane near;
  near.point = {0, 0, z_near};
  near.albedo = albedo;
  near.label = 2;
  // near_on_right: -x + slope*y <= -x_edge; else x - slope*y <= x_edge.
  const double s = near_on_right ? -1.0 : 1.0;
  near.clips.push_back({Eigen::Vector3d(s, -s * slope, 0), s * x_edge});
  return {near, far};
}

/// Two walls meeting in the vertical line x = 0, z = z_corner, each at 45 deg to the view axis
/// and facing each other: a concave corner seen from inside.
inline World ConcaveCorner(double z_corner, float albedo = 0.6f) {
  const double h = std::sqrt(0.5);
  Plane left;  // z = z_corner + x for x <= 0
  left.point = {0, 0, z_corner};
  left.normal = {h, 0, -h};
  left.albedo = albedo;
  left.clips.push_back({Eigen::Vector3d(1, 0, 0), 0.0});
  Plane right;  // z = z_corner - x for x >= 0
  right.point = {0, 0, z_corner};
  right.normal = {-h, 0, -h};
  right.albedo = albedo;
  right.label = 2;
  right.clips.push_back({Eigen::Vector3d(-1, 0, 0), 0.0});
  return {left, right};
}

// ---- captures: the views SimulateDepth needs, rendered as RequiredViews asks ----

struct Capture {
  std::vector<DepthView> exposure, projector, others;
  /// Physical path: the emitters' views and parameters (the own emitter first).
  std::vector<DepthView> emitter_views;
  std::vector<PhysicalParams> emitter_params;
  std::vector<SensorType> emitter_types;
  int supersample = 1;
  SensorInputs Inputs() const {
    SensorInputs in;
    for (const DepthView& v : exposure) in.exposure.push_back(&v);
    for (const DepthView& v : projector) in.projector.push_back(&v);
    for (const DepthView& v : others) in.other_projectors.push_back(&v);
    for (size_t k = 0; k < emitter_views.size(); ++k)
      in.emitters.push_back({&emitter_views[k], &emitter_params[k], emitter_types[k],
                             k == 0 && emitter_types[k] == SensorType::kStructuredLight});
    in.supersample = supersample;
    return in;
  }
};

/// Adds the emitter of a camera with sensor `model` at T_world_camera (intrinsics K) to `c`, as
/// CaptureFrame renders it: a dot projector's view at its place in the body, or a ToF camera's
/// own view.
inline void AddEmitter(Capture& c, const SensorModel& model, const CameraIntrinsics& K,
                       const World& world, const Eigen::Isometry3d& T_world_camera) {
  if (model.type == SensorType::kTof) {
    c.emitter_views.push_back(RayCast(world, K, T_world_camera));
  } else {
    c.emitter_views.push_back(RayCast(world, EmitterIntrinsics(model.physical, K.fx),
                                      T_world_camera *
                                          Eigen::Translation3d(model.physical.emitter_position_m)));
  }
  c.emitter_params.push_back(model.physical);
  c.emitter_types.push_back(model.type);
}

/// Renders the views `model` requires for one frame at `frame_time` of a world that may move;
/// `other_projectors` are other cameras' projector poses (views at the frame time, intrinsics
/// `other_K`).
inline Capture Render(const SensorModel& model, const CameraIntrinsics& output,
                      const WorldAt& world_at, double frame_time = 0,
                      const Eigen::Isometry3d& T_world_camera = Eigen::Isometry3d::Identity(),
                      const std::vector<Eigen::Isometry3d>& other_projectors = {},
                      const CameraIntrinsics& other_K = CameraIntrinsics{}) {
  const ViewRequest request = RequiredViews(model);
  const CameraIntrinsics Ks = SupersampledIntrinsics(output, request.supersample);
  Capture c;
  c.supersample = request.supersample;
  for (double t : ExposureSubTimes(request, frame_time)) {
    const World world = world_at(t);
    c.exposure.push_back(RayCast(world, Ks, T_world_camera, t));
    if (request.projector_view)
      c.projector.push_back(RayCast(world, Ks, T_world_camera * request.T_camera_projector, t));
  }
  for (const Eigen::Isometry3d& T : other_projectors)
    c.others.push_back(RayCast(world_at(frame_time), other_K, T, frame_time));
  if (request.emitter_view) AddEmitter(c, model, output, world_at(frame_time), T_world_camera);
  return c;
}

inline Capture Render(const SensorModel& model, const CameraIntrinsics& output, const World& world,
                      const std::vector<Eigen::Isometry3d>& other_projectors = {},
                      const CameraIntrinsics& other_K = CameraIntrinsics{}) {
  return Render(
      model, output, [world](double) { return world; }, 0, Eigen::Isometry3d::Identity(),
      other_projectors, other_K);
}

/// A w x h window of K around its principal point, same focal length: small test images with
/// the sensor's own pixel scale (so disparity and noise in pixels are the real ones).
inline CameraIntrinsics Crop(const CameraIntrinsics& K, int w, int h) {
  CameraIntrinsics C = K;
  C.width = w;
  C.height = h;
  C.cx = (w - 1) / 2.0;
  C.cy = (h - 1) / 2.0;
  return C;
}

/// Incidence angle of pixel i of `view` (between its ray and its normal).
inline double IncidenceAngle(const DepthView& view, int u, int v) {
  const Eigen::Vector3d ray = Unproject(view.intrinsics, u, v, 1.0);
  const double c = -view.normal[view.Index(u, v)].cast<double>().dot(ray) / ray.norm();
  return std::acos(std::min(1.0, std::max(0.0, c)));
}

}  // namespace armsight::sim::synth
