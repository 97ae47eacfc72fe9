#include "tracker/back_projection.hpp"

#include "tracker/tracker_fields.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace armsight::tracker {

void BackProjectionConfig::ValidateOrThrow(const std::string& prefix) const {
  config::Validate(*this, BackProjectionFields(), prefix);
  const config::Check c(prefix);
  if (workspace.isEmpty()) c.Fail("workspace", "min < max", "an empty box");
  c.Compare("max_depth_m", max_depth_m, ">", "min_depth_m", min_depth_m);
}

WorldCloud BackProject(const FrameSet& frames, const BackProjectionConfig& c, WorkerPool* pool) {
  WorldCloud cloud;
  std::vector<std::vector<Eigen::Vector3f>> parts;  // per chunk of rows, on several threads
  for (size_t ci = 0; ci < frames.frames.size(); ++ci) {
    const DepthFrame& f = frames.frames[ci];
    const CameraIntrinsics& K = f.intrinsics;
    cloud.camera_centres.push_back(f.T_world_camera.translation().cast<float>());
    if (K.width <= 0 || K.height <= 0 || f.depth.size() != static_cast<size_t>(K.width) * K.height) continue;
    const Eigen::Matrix3f R = f.T_world_camera.linear().cast<float>();
    const Eigen::Vector3f t = f.T_world_camera.translation().cast<float>();
    const bool distorted = !K.distortion.IsZero();
    const bool smooth = c.smooth_depth;
    const float band = static_cast<float>(c.smooth_depth_band_m);
    // The pinhole ray's x/z and y/z per column and row (the same numbers as per pixel).
    std::vector<float> x_of_u(static_cast<size_t>(K.width)), y_of_v(static_cast<size_t>(K.height));
    for (int u = 0; u < K.width; ++u) x_of_u[static_cast<size_t>(u)] = static_cast<float>((u - K.cx) / K.fx);
    for (int v = 0; v < K.height; ++v) y_of_v[static_cast<size_t>(v)] = static_cast<float>((v - K.cy) / K.fy);
    // Rows r·stride for r in [r0, r1), in order, into `out`.
    auto rows = [&](size_t r0, size_t r1, std::vector<Eigen::Vector3f>& out) {
      for (size_t r = r0; r < r1; ++r) {
        const int v = static_cast<int>(r) * c.pixel_stride;
        const float* row = f.depth.data() + static_cast<size_t>(v) * K.width;
        for (int u = 0; u < K.width; u += c.pixel_stride) {
          const float z = row[u];
          if (!(z > c.min_depth_m && z < c.max_depth_m)) continue;  // also rejects NaN
          Eigen::Vector3f p_cam;
          if (distorted) {
            p_cam = Unproject(K, u, v, z).cast<float>();
          } else {
            p_cam = {x_of_u[static_cast<size_t>(u)] * z, y_of_v[static_cast<size_t>(v)] * z, z};
          }
          Eigen::Vector3f p = R * p_cam + t;
          if (!c.workspace.contains(p.cast<double>())) continue;
          if (c.table_clearance_m >= 0 && p.z() < c.table_z_m + c.table_clearance_m) continue;
          if (smooth) p = R * (p_cam * (SmoothedDepth(f.depth, K.width, K.height, u, v, band) / z)) + t;  // the same ray
          out.push_back(p);
        }
      }
    };
    const size_t n_rows = static_cast<size_t>((K.height + c.pixel_stride - 1) / c.pixel_stride);
    if (ChunkCount(pool, n_rows) == 1) {
      rows(0, n_rows, cloud.points);
    } else {
      parts.resize(static_cast<size_t>(ChunkCount(pool, n_rows)));
      ForChunks(pool, n_rows, [&](size_t r0, size_t r1, int chunk) {
        // Filled as a local: the parts' vector headers share cache lines (false sharing).
        std::vector<Eigen::Vector3f> part = std::move(parts[static_cast<size_t>(chunk)]);
        part.clear();
        rows(r0, r1, part);
        parts[static_cast<size_t>(chunk)] = std::move(part);
      });
      for (const auto& part : parts) cloud.points.insert(cloud.points.end(), part.begin(), part.end());
    }
    cloud.camera.resize(cloud.points.size(), static_cast<int>(ci));
  }
  return cloud;
}

}  // namespace armsight::tracker
