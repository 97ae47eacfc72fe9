#pragma once
/// @file Depth frames to one world-frame point cloud, cropped to the robot's workspace, with the
/// table removed. Plain loops, no PCL: the fast path every tracker starts from.

#include "tracker/depth_frame.hpp"
#include "tracker/worker_pool.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace armsight::tracker {

struct BackProjectionConfig {
  /** Use every n-th pixel in both directions (1 = all). @pre >= 1 */
  int pixel_stride = 2;
  /** World-frame box the robot can be in, m; points outside are dropped. Default: the IRB 120's
      reach (0.58 m) around its base, above the table. */
  Eigen::AlignedBox3d workspace{Eigen::Vector3d(-0.75, -0.75, -0.02),
                                Eigen::Vector3d(0.75, 0.75, 1.10)};
  /** Drop points within this height above the table plane z = table_z_m (the robot's base
      stands on it), m. Negative: keep the table. @pre finite */
  double table_clearance_m = 0.01;
  double table_z_m = 0.0;
  /** Drop depths outside this range, m. */
  double min_depth_m = 0.1;
  double max_depth_m = 8.0;
  /** Average each kept pixel's depth with those of its four neighbours (left, right, above,
      below) that lie within smooth_depth_band_m of it (SmoothedDepth). Off by default (the paper
      tracker stays as published). Depth noise biases the articulated fit as its variance
      (docs/journal/performance.md, "Session 30"): the five-pixel mean has a fifth of it, at the
      price of a curvature error of about a pixel's footprint squared over the surface radius. The
      articulated tracker then also reads its model→observation partners' depth so. */
  bool smooth_depth = false;
  /** Neighbours further than this from the pixel's depth are another surface and are left out,
      m. @pre > 0 */
  double smooth_depth_band_m = 0.02;
  /// Throws config::ConfigError naming the field after `prefix`, the section that holds these
  /// settings ("articulated.pixel_stride: expected an integer in [1, 16384], got 0").
  void ValidateOrThrow(const std::string& prefix = "back_projection.") const;
};

struct WorldCloud {
  std::vector<Eigen::Vector3f> points;  ///< m, world frame
  std::vector<int> camera;              ///< index into FrameSet::frames, per point
  std::vector<uint32_t> pixel;  ///< per point: its pixel v * width + u in that frame's image
  /// Per camera: the camera centre in the world (for view-dependent checks).
  std::vector<Eigen::Vector3f> camera_centres;
  size_t size() const { return points.size(); }
};

/// The depth of pixel (u, v) of a `width` x `height` image averaged with its four neighbours'
/// depths (left, right, above, below) that are valid and within `band` of it, m; the pixel's own
/// depth where it has none (0 where it is invalid itself). A valid depth is finite and > 0.
inline float SmoothedDepth(const std::vector<float>& depth, int width, int height, int u, int v,
                           float band) {
  const size_t i = static_cast<size_t>(v) * width + u;
  const float z = depth[i];
  if (!(z > 0) || !std::isfinite(z)) return 0.0f;
  float sum = z;
  int n = 1;
  auto add = [&](size_t j) {
    const float zj = depth[j];
    if (zj > 0 && std::abs(zj - z) < band) {  // false for NaN and inf
      sum += zj;
      ++n;
    }
  };
  if (u > 0) add(i - 1);
  if (u + 1 < width) add(i + 1);
  if (v > 0) add(i - width);
  if (v + 1 < height) add(i + width);
  return sum / static_cast<float>(n);
}

/// The world point of `pixel` (v * width + u, a pixel with a valid depth) of frame `f` at its
/// SmoothedDepth with `band`, R_world_camera `R` and t `t` being f.T_world_camera's as floats:
/// the very numbers BackProject keeps there with smooth_depth (it calls this), so that a caller
/// that keeps only some of the points can smooth those alone.
Eigen::Vector3f SmoothedPoint(const DepthFrame& f, const Eigen::Matrix3f& R,
                              const Eigen::Vector3f& t, uint32_t pixel, float band);

/// Back-projects every valid pixel (finite, > 0, within the depth range) of every frame with its
/// intrinsics (distortion honoured) and T_world_camera; keeps points inside the workspace and
/// above the table (judged on the pixel's own depth), with its depth smoothed when
/// config.smooth_depth. Frames of the wrong size are skipped (their points are not trusted). With
/// `pool`, each frame's rows are back-projected in chunks on its threads (the same cloud).
WorldCloud BackProject(const FrameSet& frames, const BackProjectionConfig& config,
                       WorkerPool* pool = nullptr);

}  // namespace armsight::tracker
