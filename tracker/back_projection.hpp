#pragma once
/// @file Depth frames to one world-frame point cloud, cropped to the robot's workspace, with the
/// table removed. Plain loops, no PCL: the fast path every tracker starts from.

#include "tracker/depth_frame.hpp"
#include "tracker/worker_pool.hpp"

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace armsight::tracker {

struct BackProjectionConfig {
  /** Use every n-th pixel in both directions (1 = all). @pre >= 1 */
  int pixel_stride = 2;
  /** World-frame box the robot can be in, m; points outside are dropped. Default: the IRB 120's
      reach (0.58 m) around its base, above the table. */
  Eigen::AlignedBox3d workspace{Eigen::Vector3d(-0.75, -0.75, -0.02), Eigen::Vector3d(0.75, 0.75, 1.10)};
  /** Drop points within this height above the table plane z = table_z_m (the robot's base
      stands on it), m. Negative: keep the table. @pre finite */
  double table_clearance_m = 0.01;
  double table_z_m = 0.0;
  /** Drop depths outside this range, m. */
  double min_depth_m = 0.1;
  double max_depth_m = 8.0;
  /// Throws config::ConfigError naming the field after `prefix`, the section that holds these
  /// settings ("articulated.pixel_stride: expected an integer in [1, 16384], got 0").
  void ValidateOrThrow(const std::string& prefix = "back_projection.") const;
};

struct WorldCloud {
  std::vector<Eigen::Vector3f> points;  ///< m, world frame
  std::vector<int> camera;              ///< index into FrameSet::frames, per point
  /// Per camera: the camera centre in the world (for view-dependent checks).
  std::vector<Eigen::Vector3f> camera_centres;
  size_t size() const { return points.size(); }
};

/// Back-projects every valid pixel (finite, > 0, within the depth range) of every frame with its
/// intrinsics (distortion honoured) and T_world_camera; keeps points inside the workspace and
/// above the table. Frames of the wrong size are skipped (their points are not trusted). With
/// `pool`, each frame's rows are back-projected in chunks on its threads (the same cloud).
WorldCloud BackProject(const FrameSet& frames, const BackProjectionConfig& config, WorkerPool* pool = nullptr);

}  // namespace armsight::tracker
