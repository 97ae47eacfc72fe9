#pragma once
/// @file A sensor measured the way its published figures were measured: a plane facing the
/// camera (or turned by an angle), the depth's plane-fit RMS over the central part of the image,
/// the share of pixels that returned a depth, and the error's spatial correlation. The views are
/// ray cast analytically (no renderer), as SimulateSensor's inputs: the exposure views, the
/// second imager's, every emitter's. `armsight sensor` and the physical-sensor tests use it.

#include "sim/sensors/sensor_model.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace armsight::sim {

/// A plane through (0, 0, z) of the camera frame, turned by tilt_rad about the camera's y axis.
struct PlaneTarget {
  double z_m = 1.0;
  double tilt_rad = 0;
  float albedo = 0.6f;
};

/// Another camera's emitter lighting the same plane (interference): its pose in the measured
/// camera's frame and its sensor (the emitter's parameters, its intrinsics' focal length).
struct OtherEmitter {
  Eigen::Isometry3d T_camera_other = Eigen::Isometry3d::Identity();
  SensorModel sensor;
  CameraIntrinsics intrinsics;
};

struct PlaneFigures {
  double fill = 0;     ///< pixels that returned a depth / pixels, in the central window
  double rms_m = 0;    ///< plane-fit residual RMS over them (a depth-RMS measurement), m
  double bias_m = 0;   ///< mean reported depth - true depth, m
  double correlation_1px = 0, correlation_3px = 0;  ///< residual autocorrelation, horizontal lags
  long pixels = 0;     ///< pixels in the window, over all frames
};

/// The figures of `model` (intrinsics K) on `target`, over `frames` seeds from `seed`, in the
/// central `window` fraction of the image (each side).
PlaneFigures MeasurePlane(const SensorModel& model, const CameraIntrinsics& K,
                          const PlaneTarget& target, int frames = 1, std::uint64_t seed = 1,
                          double window = 0.5, const std::vector<OtherEmitter>& others = {});

/// The published depth RMS of the real device a preset stands for, facing a plane at z (m), or
/// NaN where none is at hand: realsense_r200 and realsense_d435: Intel's z^2 s / (f B) with
/// s = 0.08 px (librealsense #3904); kinect_v1: 0.04 m (z / 5 m)^2 (Khoshelham and Elberink 2012:
/// quadratic, about 4 cm at 5 m); kinect_v2 and azure_kinect_nfov: Fankhauser et al. 2015,
/// (1.5 - 0.5 z + 0.3 z^2) mm (the Azure's own curve is not published; docs/sensors.md).
double PublishedDepthRms(const std::string& preset, double z_m);
/// Where the published figure comes from, one line.
std::string PublishedDepthRmsSource(const std::string& preset);

}  // namespace armsight::sim
