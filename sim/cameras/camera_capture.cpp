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
  frame.truth = renderer.Render(scene, cam.intrinsics, cam.T_world_camera, t);
  if (cam.sensor.type == SensorType::kStructuredLight && cam.sensor.structured_light.interference) {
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
  frame.depth = SimulateDepth(cam.sensor, cam.intrinsics, in, seed);
  for (std::vector<DepthView>* views : {&exposure, &projector, &other_projectors})
    for (DepthView& v : *views) renderer.Recycle(std::move(v));
  return frame;
}

}  // namespace armsight::sim
