#include "sim/cameras/camera_capture.hpp"

namespace armsight::sim {

std::uint64_t FrameSeed(std::uint64_t run_seed, int camera_index, std::int64_t frame_index) {
  std::uint64_t z = run_seed * 0x9E3779B97F4A7C15ull ^
                    (static_cast<std::uint64_t>(camera_index) << 48) ^
                    static_cast<std::uint64_t>(frame_index);
  // splitmix64 finaliser
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

CapturedFrame CaptureFrame(Renderer& renderer, Scene& scene, const ScenePoser& pose,
                           const CameraConfig& cam, double t, std::uint64_t seed,
                           const std::vector<const CameraConfig*>& others) {
  const ViewRequest req = RequiredViews(cam.sensor);
  const CameraIntrinsics K_render = SupersampledIntrinsics(cam.intrinsics, req.supersample);
  const std::vector<double> times = ExposureSubTimes(req, t);

  std::vector<DepthView> exposure, projector, other_projectors;
  exposure.reserve(times.size());
  projector.reserve(times.size());
  for (double ti : times) {
    pose(scene, ti);
    exposure.push_back(renderer.Render(scene, K_render, cam.T_world_camera, ti));
    if (req.projector_view) {
      projector.push_back(
          renderer.Render(scene, K_render, cam.T_world_camera * req.T_camera_projector, ti));
    }
  }
  pose(scene, t);
  CapturedFrame frame;
  frame.time = t;
  // The exact view at t: the middle exposure view is that very render when it is at output
  // resolution and at t (an odd number of sub-times); a copy costs a third of a render.
  const size_t mid = times.size() / 2;
  if (req.supersample == 1 && times[mid] == t)
    frame.truth = exposure[mid];
  else
    frame.truth = renderer.Render(scene, cam.intrinsics, cam.T_world_camera, t);
  const bool physical = cam.sensor.physical.enabled && cam.sensor.type != SensorType::kIdeal;
  std::vector<DepthView> emitter_views;
  std::vector<EmitterLight> emitters;
  if (physical) {
    // Every emitter whose light reaches this camera's images: its own (structured light), and
    // the other cameras' of a kind it cannot reject (dots on a dot camera, modulated light on a
    // ToF camera), each with the view that says which surfaces it reaches.
    const SensorType kind = cam.sensor.type;
    std::vector<const CameraConfig*> lights;
    if (kind == SensorType::kStructuredLight) lights.push_back(&cam);
    for (const CameraConfig* o : others)
      if (o != &cam && o->sensor.type == kind) lights.push_back(o);
    emitter_views.reserve(lights.size());
    for (const CameraConfig* o : lights) {
      const PhysicalParams& q = o->sensor.physical;
      const bool tof = kind == SensorType::kTof;
      const CameraIntrinsics K = tof ? o->intrinsics : EmitterIntrinsics(q, o->intrinsics.fx);
      const Eigen::Isometry3d T = tof ? o->T_world_camera
                                      : o->T_world_camera * Eigen::Translation3d(q.emitter_position_m);
      emitter_views.push_back(renderer.Render(scene, K, T, t));
      emitters.push_back({&emitter_views.back(), &q, kind, o == &cam});
    }
  }
  if (!physical && cam.sensor.type == SensorType::kStructuredLight &&
      cam.sensor.structured_light.interference) {
    for (const CameraConfig* o : others) {
      if (o == &cam || o->sensor.type != SensorType::kStructuredLight) continue;
      const ViewRequest oreq = RequiredViews(o->sensor);
      other_projectors.push_back(
          renderer.Render(scene, o->intrinsics, o->T_world_camera * oreq.T_camera_projector, t));
    }
  }

  SensorInputs in;
  in.supersample = req.supersample;
  for (const auto& v : exposure) in.exposure.push_back(&v);
  for (const auto& v : projector) in.projector.push_back(&v);
  for (const auto& v : other_projectors) in.other_projectors.push_back(&v);
  in.emitters = emitters;
  SensorOutput out = SimulateSensor(cam.sensor, cam.intrinsics, in, seed);
  frame.depth = std::move(out.depth);
  frame.ir = std::move(out.ir);
  if (!frame.ir.empty()) frame.ir_bits = cam.sensor.physical.bits;
  for (std::vector<DepthView>* views : {&exposure, &projector, &other_projectors, &emitter_views})
    for (DepthView& v : *views) renderer.Recycle(std::move(v));
  return frame;
}

}  // namespace armsight::sim
