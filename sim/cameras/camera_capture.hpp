#pragma once
/// @file One simulated camera frame: render every view the sensor model asks for (projector,
/// super-sampled, sub-times across the exposure), then turn them into the reported depth.

#include "sim/cameras/camera_rig.hpp"
#include "sim/render/renderer.hpp"
#include "sim/render/scene.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace armsight::sim {

/// Poses `scene` for sim time t (robot links, moving occluders).
using ScenePoser = std::function<void(Scene& scene, double t)>;

struct CapturedFrame {
  double time = 0;           ///< s, the frame's sim time (mid-exposure)
  std::vector<float> depth;  ///< what the sensor reports: m, 0 = invalid, row-major
  DepthView truth;           ///< the exact view at `time`, output resolution: labels, normals
  /// The physical path's image (SensorOutput::ir: left infrared or ToF amplitude, DN); empty on
  /// the parametric path.
  std::vector<std::uint16_t> ir;
  int ir_bits = 0;  ///< its bits (PhysicalParams::bits)
};

/// A seed per (run seed, camera, frame), well mixed (splitmix64), so that frames and cameras
/// draw independent noise and any frame can be regenerated alone.
std::uint64_t FrameSeed(std::uint64_t run_seed, int camera_index, std::int64_t frame_index);

/// Renders and simulates camera `cam` at sim time `t`. `others`: the other cameras of the rig,
/// whose projectors can interfere (the parametric model: when it enables interference; the
/// physical path: always, their dots or light land in this camera's images).
CapturedFrame CaptureFrame(Renderer& renderer, Scene& scene, const ScenePoser& pose,
                           const CameraConfig& cam, double t, std::uint64_t seed,
                           const std::vector<const CameraConfig*>& others = {});

}  // namespace armsight::sim
