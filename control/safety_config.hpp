#pragma once
/// @file The settings of collision awareness: a scenario's `safety:` section (docs/safety.md).
///
///   safety:
///     enabled: true
///     human_speed_m_s: 1.6          # ISO 13855's walking/reaching speed
///     reaction_time_s: 0.1          # sensing + tracking + command (the frame period is added)
///     stopping_time_s: 0.25         # robot at full speed to rest
///     intrusion_distance_m: 0.05    # C: how far a hand reaches past what is detected
///     uncertainty_m: 0.02           # Z_d + Z_r: sensor and robot position uncertainty (the
///                                   #   tracker's own std at the closest point is added)
///     slow_margin_m: 0.25           # slow down within this much of the protective distance
///     resume_margin_m: 0.05         # resume once this much beyond it ...
///     resume_clear_s: 0.5           # ... for this long
///     confirm_frames: 2             # an obstacle acts once seen in this many frames in a row
///     robot_margin_m: 0.05          # points this close to the posed robot model are the robot
///     environment_margin_m: 0.03    # ... to a known object (table, fixtures) are that object
///     see_through_margin_m: 0.05    # a point another camera sees this far past is not there
///     voxel_m: 0.03
///     min_cluster_voxels: 10
///     workspace_min: [-1.2, -1.2, -0.02]   # monitored volume, base frame, m
///     workspace_max: [1.2, 1.2, 1.6]

#include "config/field.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace armsight::control {

/// The obstacle detector's part (obstacle_detector.hpp).
struct ObstacleConfig {
  Eigen::AlignedBox3d workspace{Eigen::Vector3d(-1.2, -1.2, -0.02), Eigen::Vector3d(1.2, 1.2, 1.6)};
  double robot_margin_m = 0.05;
  double environment_margin_m = 0.03;
  /// m: a point another camera sees clearly past (its depth there farther by this) is not there.
  double see_through_margin_m = 0.05;
  double voxel_m = 0.03;
  int min_cluster_voxels = 10;
  int pixel_stride = 2;  ///< every n-th pixel of each frame
  void ValidateOrThrow() const;
};

/// The separation monitor's part (separation_monitor.hpp); ISO/TS 15066 clause 5.5.4.
struct SeparationConfig {
  double human_speed_m_s = 1.6;
  double reaction_time_s = 0.1;
  double stopping_time_s = 0.25;
  double intrusion_distance_m = 0.05;
  double uncertainty_m = 0.02;
  double slow_margin_m = 0.25;
  double resume_margin_m = 0.05;
  double resume_clear_s = 0.5;
  int confirm_frames = 2;
  void ValidateOrThrow() const;
};

struct SafetyConfig {
  bool enabled = false;
  ObstacleConfig obstacles;
  SeparationConfig separation;
  void ValidateOrThrow() const;
};

/// The scalar fields of `safety:` (one YAML map for both parts); workspace_min/max are read by
/// the scenario reader.
const std::vector<config::Field<SafetyConfig>>& SafetyFields();

}  // namespace armsight::control
