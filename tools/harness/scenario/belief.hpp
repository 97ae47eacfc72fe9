#pragma once
/// @file The tracker's belief: how the world the tracker is told about differs from the true
/// one the simulator renders (a scenario's `belief:` section; docs/reality_gap.md). Absent, the
/// tracker is told the truth, as before.
///
///   belief:
///     extrinsics: {error_mm: 2, error_deg: 0.3}   # seeded per camera, exactly this large
///     # or: the poses `armsight calibrate` finds, from a guess that far off:
///     # extrinsics: {calibrate: robot, error_mm: 30, error_deg: 3, poses: 3}
///     intrinsics: {focal_error_pct: 1, principal_point_error_px: 2}
///     time: {stagger_s: 0.004, jitter_s: 0.001, latency_s: 0.03, stamp_jitter_s: 0.0005}
///     cameras:                                     # explicit, on top of the seeded errors
///       r200_left: {xyz_mm: [2, 0, -1], rpy_deg: [0, 0.2, 0], fx_scale: 1.01, cx_px: 1.5,
///                   time_offset_s: 0.008}
///
/// Extrinsic and intrinsic errors change what the tracker is told (the camera's pose and
/// intrinsics in each DepthFrame); time errors change when each camera captures (true world) and
/// what stamp the tracker gets. The error of each camera is drawn from the scenario's seed and
/// the camera's index, so it is the same in every run of the scenario.

#include "config/yaml_reader.hpp"
#include "harness/scenario/robot_belief.hpp"
#include <nlohmann/json.hpp>
#include "sim/cameras/camera_rig.hpp"

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace armsight::harness {

/// Explicit errors of one camera (belief.cameras.NAME), in the camera's optical frame.
struct CameraOffset {
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();    ///< YAML xyz_mm
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  ///< YAML rpy_deg
  double fx_scale = 1, fy_scale = 1;
  double cx_px = 0, cy_px = 0;
  double k1 = 0;             ///< added to the radial distortion k1
  double time_offset_s = 0;  ///< this camera captures this much after the frame instant
};

/// A scenario's `belief:` section.
struct Belief {
  double extrinsic_error_m = 0;    ///< YAML extrinsics.error_mm: |translation error| per camera
  double extrinsic_error_rad = 0;  ///< YAML extrinsics.error_deg: rotation angle per camera
  /// YAML extrinsics.calibrate: "" (none), "plane" or "robot": the believed poses are what
  /// `armsight calibrate`'s method finds on the scenario's own frames, starting from the
  /// truth off by error_mm / error_deg (harness/pipeline/belief_calibration.hpp).
  std::string calibrate;
  int calibration_poses = 3;  ///< YAML extrinsics.poses: robot configurations it sees
  double focal_error = 0;     ///< YAML intrinsics.focal_error_pct / 100: fx, fy x (1 +- this)
  double principal_point_error_px = 0;  ///< |(cx, cy) error| per camera
  double k1_error = 0;                  ///< YAML intrinsics.k1_error: k1 +- this
  double stagger_s = 0;                 ///< camera i captures i x this after the frame instant
  double jitter_s = 0;                  ///< std of each capture's extra delay (seeded per frame)
  double latency_s = 0;                 ///< from capture to the tracker's estimate being usable
  double stamp_jitter_s = 0;  ///< std of the error of the frame-set stamp the tracker is told
  std::map<std::string, CameraOffset> cameras;
  RobotBelief robot;  ///< belief.robot (harness/scenario/robot_belief.hpp)

  /// Whether the tracker is told the truth (no section, or every error zero).
  bool IsTruth() const;
};

/// Reads `belief:` (absent node: the truth). `cameras` are the scenario's, for the names of
/// belief.cameras; `dir` (the scenario's folder) and `robot` are for belief.robot. Errors name
/// the key, file and line.
Belief BeliefFromYaml(const YAML::Node& node, const config::YamlReader& reader,
                      const std::vector<sim::CameraConfig>& cameras, const std::string& dir,
                      const RobotModel& robot);

/// One camera's resolved belief: the pose and intrinsics the tracker is told, and its capture
/// delay after each frame instant (without the per-frame jitter).
struct CameraBelief {
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  CameraIntrinsics intrinsics;
  double capture_delay_s = 0;
  /// The believed pose's error: translation (m) and rotation angle (rad) from the true one.
  double pose_error_m = 0, pose_error_rad = 0;
  /// With belief.extrinsics.calibrate: which method gave the pose, or why it fell back.
  std::string calibration;
};

/// The belief of each camera of `cameras` (same order), drawn from `seed`: the seeded error of
/// camera i has exactly the configured sizes, in a direction and axis drawn from
/// (seed, i); the explicit offsets of belief.cameras are applied after it.
std::vector<CameraBelief> ResolveBelief(const Belief& belief,
                                        const std::vector<sim::CameraConfig>& cameras,
                                        std::uint64_t seed);

/// A unit vector in a direction drawn from `rng` (isotropic: a normalised Gaussian 3-vector);
/// the seeded errors' directions.
Eigen::Vector3d RandomDirection(std::mt19937_64& rng);

/// The extra capture delay of camera `camera_index` in frame `frame_index` (N(0, jitter_s^2),
/// seeded), and the error of the stamp of frame set `frame_index` (N(0, stamp_jitter_s^2)).
double CaptureJitter(const Belief& belief, std::uint64_t seed, int camera_index, long frame_index);
double StampError(const Belief& belief, std::uint64_t seed, long frame_index);

/// summary.json's "belief": per camera the believed pose's error (mm, deg), the focal length's
/// error (%), the principal point's (px) and the capture delay (ms); the time errors (ms).
nlohmann::ordered_json BeliefSummary(const Belief& belief,
                                     const std::vector<sim::CameraConfig>& cameras,
                                     const std::vector<CameraBelief>& resolved);

}  // namespace armsight::harness
