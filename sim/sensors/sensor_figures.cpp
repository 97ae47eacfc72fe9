#include "sim/sensors/sensor_figures.hpp"

#include "sim/sensors/sensor_noise_util.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace armsight::sim {

namespace {

/// The plane's exact depth, normal and albedo in a view of intrinsics K at T_plane_view (the
/// plane frame = the measured camera's frame).
DepthView CastPlane(const PlaneTarget& target, const CameraIntrinsics& K,
                    const Eigen::Isometry3d& T_camera_view) {
  DepthView view;
  view.Resize(K);
  view.T_world_camera = T_camera_view;
  const Eigen::Vector3d point(0, 0, target.z_m);
  const Eigen::Vector3d normal(std::sin(target.tilt_rad), 0, -std::cos(target.tilt_rad));
  const Eigen::Matrix3d R = T_camera_view.linear();
  const Eigen::Vector3d o = T_camera_view.translation();
  const detail::PixelRays rays(K);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray = rays.Ray(u, v);
      const Eigen::Vector3d d = R * ray;
      const double denom = normal.dot(d);
      if (std::abs(denom) < 1e-12) continue;
      const double t = normal.dot(point - o) / denom;  // depth along a z = 1 ray
      if (!(t > 1e-6)) continue;
      const size_t i = view.Index(u, v);
      view.depth[i] = static_cast<float>(t);
      Eigen::Vector3d n = R.transpose() * normal;
      if (n.dot(ray) > 0) n = -n;
      view.normal[i] = n.cast<float>();
      view.label[i] = 1;
      view.albedo[i] = target.albedo;
    }
  return view;
}

}  // namespace

// Long (over ~80 lines) on purpose: the views, the frames and the three statistics share the
// window's bookkeeping; each part is a few lines of it.
PlaneFigures MeasurePlane(const SensorModel& model, const CameraIntrinsics& K,
                          const PlaneTarget& target, int frames, std::uint64_t seed,
                          double window, const std::vector<OtherEmitter>& others) {
  if (frames < 1) throw std::invalid_argument("MeasurePlane: frames: expected >= 1");
  // The views SimulateSensor needs, as CaptureFrame renders them (a still scene).
  const ViewRequest req = RequiredViews(model);
  const CameraIntrinsics Ks = SupersampledIntrinsics(K, req.supersample);
  const int n = std::max(1, req.exposure_samples);
  std::vector<DepthView> exposure(static_cast<size_t>(n), CastPlane(target, Ks, Eigen::Isometry3d::Identity()));
  std::vector<DepthView> projector;
  if (req.projector_view)
    projector.assign(static_cast<size_t>(n), CastPlane(target, Ks, req.T_camera_projector));
  std::vector<DepthView> emitter_views;
  std::vector<EmitterLight> emitters;
  const bool physical = model.physical.enabled && model.type != SensorType::kIdeal;
  emitter_views.reserve(others.size() + 1);
  if (physical && model.type == SensorType::kStructuredLight)
    emitter_views.push_back(CastPlane(target, EmitterIntrinsics(model.physical, K.fx),
                                      Eigen::Isometry3d(Eigen::Translation3d(model.physical.emitter_position_m))));
  for (const OtherEmitter& o : others) {
    if (o.sensor.type != model.type) continue;
    if (model.type == SensorType::kTof)
      emitter_views.push_back(CastPlane(target, o.intrinsics, o.T_camera_other));
    else
      emitter_views.push_back(CastPlane(
          target, EmitterIntrinsics(o.sensor.physical, o.intrinsics.fx),
          o.T_camera_other * Eigen::Translation3d(o.sensor.physical.emitter_position_m)));
  }
  size_t at = 0;
  if (physical && model.type == SensorType::kStructuredLight)
    emitters.push_back({&emitter_views[at++], &model.physical, model.type, true});
  for (const OtherEmitter& o : others)
    if (o.sensor.type == model.type)
      emitters.push_back({&emitter_views[at++], &o.sensor.physical, model.type, false});
  SensorInputs in;
  in.supersample = req.supersample;
  for (const DepthView& v : exposure) in.exposure.push_back(&v);
  for (const DepthView& v : projector) in.projector.push_back(&v);
  in.emitters = emitters;
  const DepthView truth = CastPlane(target, K, Eigen::Isometry3d::Identity());

  const int u0 = static_cast<int>(K.width * (1 - window) / 2), u1 = K.width - u0;
  const int v0 = static_cast<int>(K.height * (1 - window) / 2), v1 = K.height - v0;
  PlaneFigures f;
  double n_ok = 0, sum_e = 0, sum_r2 = 0, c1 = 0, c3 = 0, n1 = 0, n3 = 0;
  for (int k = 0; k < frames; ++k) {
    const std::vector<float> d = SimulateDepth(model, K, in, seed + static_cast<std::uint64_t>(k));
    // Plane fit z = a + b u + c v over the returned pixels (a depth-RMS measurement).
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u) {
        const size_t i = truth.Index(u, v);
        ++f.pixels;
        if (!(d[i] > 0)) continue;
        n_ok += 1;
        sum_e += d[i] - truth.depth[i];
        const Eigen::Vector3d row(1, u, v);
        A += row * row.transpose();
        b += row * d[i];
      }
    if (A(0, 0) < 10) continue;
    const Eigen::Vector3d p = A.ldlt().solve(b);
    std::vector<double> e(d.size(), std::numeric_limits<double>::quiet_NaN());
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u) {
        const size_t i = truth.Index(u, v);
        if (!(d[i] > 0)) continue;
        e[i] = d[i] - (p[0] + p[1] * u + p[2] * v);
        sum_r2 += e[i] * e[i];
      }
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u + 3 < u1; ++u) {
        const double a = e[truth.Index(u, v)];
        if (std::isnan(a)) continue;
        const double b1 = e[truth.Index(u + 1, v)], b3 = e[truth.Index(u + 3, v)];
        if (!std::isnan(b1)) c1 += a * b1, n1 += 1;
        if (!std::isnan(b3)) c3 += a * b3, n3 += 1;
      }
  }
  f.fill = f.pixels > 0 ? n_ok / static_cast<double>(f.pixels) : 0;
  f.rms_m = n_ok > 0 ? std::sqrt(sum_r2 / n_ok) : 0;
  f.bias_m = n_ok > 0 ? sum_e / n_ok : 0;
  const double var = n_ok > 0 ? sum_r2 / n_ok : 0;
  f.correlation_1px = n1 > 0 && var > 0 ? c1 / n1 / var : 0;
  f.correlation_3px = n3 > 0 && var > 0 ? c3 / n3 / var : 0;
  return f;
}

double PublishedDepthRms(const std::string& preset, double z) {
  if (preset == "realsense_r200" || preset == "realsense_d435") {
    const SensorModel m = SensorPreset(preset);
    const double fB = PresetIntrinsics(preset).fx * m.structured_light.baseline_m;
    return z * z * 0.08 / fB;
  }
  if (preset == "kinect_v1") return 0.04 * (z / 5) * (z / 5);
  if (preset == "kinect_v2" || preset == "azure_kinect_nfov")
    return (1.5 - 0.5 * z + 0.3 * z * z) * 1e-3;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string PublishedDepthRmsSource(const std::string& preset) {
  if (preset == "realsense_r200" || preset == "realsense_d435")
    return "Intel's depth-RMS relation z^2 s / (f B), s = 0.08 px (librealsense #3904)";
  if (preset == "kinect_v1")
    return "Khoshelham and Elberink 2012: quadratic, about 4 cm at 5 m";
  if (preset == "kinect_v2") return "Fankhauser et al. 2015: 1.5 - 0.5 z + 0.3 z^2 mm";
  if (preset == "azure_kinect_nfov")
    return "Fankhauser et al. 2015's Kinect v2 curve (no published Azure curve)";
  return "none";
}

}  // namespace armsight::sim
