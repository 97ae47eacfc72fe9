/// @file The sensor-model front door: which views to render, super-sampled intrinsics, input
/// checks, and the dispatch to the ideal / structured-light / ToF pipelines.

#include "sim/sensors/sensor_model.hpp"

#include "sim/sensors/physical.hpp"
#include "sim/sensors/sensor_noise_util.hpp"
#include "sim/sensors/structured_light.hpp"
#include "sim/sensors/tof.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armsight::sim {

ViewRequest RequiredViews(const SensorModel& model) {
  ViewRequest r;
  switch (model.type) {
    case SensorType::kIdeal:
      break;
    case SensorType::kStructuredLight: {
      const StructuredLightParams& p = model.structured_light;
      r.projector_view = p.shadows;
      r.T_camera_projector.translation() = Eigen::Vector3d(p.baseline_m, 0, 0);
      r.exposure_samples = p.exposure_samples;
      r.exposure_s = p.exposure_s;
      if (model.physical.enabled) {
        // Active stereo: the second imager's views; structured light: none (a stored
        // reference). Both: the emitter's view, for its shadows.
        r.projector_view = model.physical.reference_distance_m <= 0;
        r.emitter_view = true;
      }
      break;
    }
    case SensorType::kTof:
      r.supersample = model.tof.supersample;
      r.exposure_samples = model.tof.exposure_samples;
      r.exposure_s = model.tof.phase_capture_s;
      break;
  }
  return r;
}

std::vector<double> ExposureSubTimes(const ViewRequest& request, double frame_time) {
  const int n = request.exposure_samples < 1 ? 1 : request.exposure_samples;
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k) t[k] = frame_time + request.exposure_s * ((k + 0.5) / n - 0.5);
  return t;
}

CameraIntrinsics EmitterIntrinsics(const PhysicalParams& p, double focal_px) {
  CameraIntrinsics K;
  K.fx = K.fy = focal_px;
  K.width =
      std::max(2, static_cast<int>(std::ceil(2 * focal_px * std::tan(p.emitter_hfov_rad / 2))));
  K.height =
      std::max(2, static_cast<int>(std::ceil(2 * focal_px * std::tan(p.emitter_vfov_rad / 2))));
  K.cx = (K.width - 1) / 2.0;
  K.cy = (K.height - 1) / 2.0;
  return K;
}

CameraIntrinsics SupersampledIntrinsics(const CameraIntrinsics& K, int s) {
  if (s < 1) throw std::invalid_argument("supersample: expected >= 1, got " + std::to_string(s));
  // Sub-pixel U = s*u + i has its centre at output coordinate u - 1/2 + (i + 1/2)/s, i.e.
  // U = s*x + (s - 1)/2 for output coordinate x = fx X/Z + cx.
  CameraIntrinsics S = K;
  S.width = K.width * s;
  S.height = K.height * s;
  S.fx = K.fx * s;
  S.fy = K.fy * s;
  S.cx = K.cx * s + (s - 1) / 2.0;
  S.cy = K.cy * s + (s - 1) / 2.0;
  return S;
}

namespace {

void CheckView(const DepthView* view, const std::string& name, int width, int height) {
  if (view == nullptr)
    throw std::invalid_argument("SimulateDepth: " + name + ": expected a view, got null");
  if (view->width() != width || view->height() != height)
    throw std::invalid_argument("SimulateDepth: " + name + ": expected " + std::to_string(width) +
                                "x" + std::to_string(height) + ", got " +
                                std::to_string(view->width()) + "x" +
                                std::to_string(view->height()));
  const size_t n = static_cast<size_t>(view->width()) * view->height();
  if (view->depth.size() != n || view->normal.size() != n || view->label.size() != n ||
      view->albedo.size() != n)
    throw std::invalid_argument(
        "SimulateDepth: " + name + ": expected images of " + std::to_string(n) +
        " pixels, got depth " + std::to_string(view->depth.size()) + ", normal " +
        std::to_string(view->normal.size()) + ", label " + std::to_string(view->label.size()) +
        ", albedo " + std::to_string(view->albedo.size()));
}

void CheckInputs(const SensorModel& model, const CameraIntrinsics& output, const SensorInputs& in) {
  if (in.supersample < 1)
    throw std::invalid_argument("SimulateDepth: inputs.supersample: expected >= 1, got " +
                                std::to_string(in.supersample));
  if (in.exposure.empty())
    throw std::invalid_argument("SimulateDepth: inputs.exposure: expected >= 1 views, got 0");
  const int w = output.width * in.supersample, h = output.height * in.supersample;
  for (size_t k = 0; k < in.exposure.size(); ++k)
    CheckView(in.exposure[k], "inputs.exposure[" + std::to_string(k) + "]", w, h);
  for (size_t k = 0; k < in.emitters.size(); ++k) {
    const std::string name = "inputs.emitters[" + std::to_string(k) + "]";
    const EmitterLight& e = in.emitters[k];
    if (e.view == nullptr || e.params == nullptr)
      throw std::invalid_argument("SimulateDepth: " + name + ": expected a view and parameters");
    CheckView(e.view, name, e.view->width(), e.view->height());
  }
  if (model.type != SensorType::kStructuredLight) return;
  const StructuredLightParams& p = model.structured_light;
  if (model.physical.enabled) {
    CheckSensorFitsImage(model, output);
    if (model.physical.reference_distance_m <= 0) {
      if (in.projector.size() != in.exposure.size())
        throw std::invalid_argument("SimulateDepth: inputs.projector: expected " +
                                    std::to_string(in.exposure.size()) +
                                    " second-imager views (one per exposure view), got " +
                                    std::to_string(in.projector.size()));
      for (size_t k = 0; k < in.projector.size(); ++k)
        CheckView(in.projector[k], "inputs.projector[" + std::to_string(k) + "]", w, h);
    }
    return;
  }
  if (p.shadows) {
    if (in.projector.size() != in.exposure.size())
      throw std::invalid_argument(
          "SimulateDepth: inputs.projector: expected " + std::to_string(in.exposure.size()) +
          " views (one per exposure view), got " + std::to_string(in.projector.size()));
    for (size_t k = 0; k < in.projector.size(); ++k)
      CheckView(in.projector[k], "inputs.projector[" + std::to_string(k) + "]", w, h);
  }
  if (p.interference)
    for (size_t k = 0; k < in.other_projectors.size(); ++k) {
      const DepthView* v = in.other_projectors[k];
      const std::string name = "inputs.other_projectors[" + std::to_string(k) + "]";
      if (v == nullptr)
        throw std::invalid_argument("SimulateDepth: " + name + ": expected a view, got null");
      CheckView(v, name, v->width(), v->height());
    }
}

/// The ideal sensor: the mid-exposure view's centre sub-pixels, unchanged.
std::vector<float> Ideal(const CameraIntrinsics& K, const SensorInputs& in) {
  const DepthView& mid = *in.exposure[in.exposure.size() / 2];
  std::vector<float> out(static_cast<size_t>(K.width) * K.height);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u)
      out[static_cast<size_t>(v) * K.width + u] =
          mid.depth[detail::CentreSubpixel(mid, in.supersample, u, v)];
  return out;
}

/// The parametric models (inputs checked).
std::vector<float> Parametric(const SensorModel& model, const CameraIntrinsics& output,
                              const SensorInputs& in, std::uint64_t seed) {
  switch (model.type) {
    case SensorType::kIdeal:
      return Ideal(output, in);
    case SensorType::kStructuredLight:
      return detail::SimulateStructuredLight(model.structured_light, output, in, seed);
    case SensorType::kTof:
      return detail::SimulateTof(model.tof, output, in, seed);
  }
  return Ideal(output, in);
}

}  // namespace

SensorOutput SimulateSensor(const SensorModel& model, const CameraIntrinsics& output,
                            const SensorInputs& in, std::uint64_t seed) {
  model.ValidateOrThrow();
  output.ValidateOrThrow();
  CheckInputs(model, output, in);
  if (model.physical.enabled && model.type == SensorType::kStructuredLight) {
    if (in.supersample != 1)
      throw std::invalid_argument(
          "SimulateDepth: inputs.supersample: expected 1 for the physical structured-light path, "
          "got " +
          std::to_string(in.supersample));
    return detail::SimulatePhysicalStereo(model, output, in, seed);
  }
  if (model.physical.enabled && model.type == SensorType::kTof)
    return detail::SimulatePhysicalTof(model, output, in, seed);
  SensorOutput out;
  out.depth = Parametric(model, output, in, seed);
  return out;
}

std::vector<float> SimulateDepth(const SensorModel& model, const CameraIntrinsics& output,
                                 const SensorInputs& in, std::uint64_t seed) {
  return SimulateSensor(model, output, in, seed).depth;
}

}  // namespace armsight::sim
