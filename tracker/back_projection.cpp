#include "tracker/back_projection.hpp"

#include "tracker/tracker_fields.hpp"

#include <cmath>
#include <limits>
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

Eigen::Vector3f SmoothedPoint(const DepthFrame& f, const Eigen::Matrix3f& R,
                              const Eigen::Vector3f& t, uint32_t pixel, float band) {
  const CameraIntrinsics& K = f.intrinsics;
  const int u = static_cast<int>(pixel % static_cast<uint32_t>(K.width)),
            v = static_cast<int>(pixel / static_cast<uint32_t>(K.width));
  const float z = f.depth[pixel];
  const Eigen::Vector3f p_cam = K.distortion.IsZero()
                                    ? Eigen::Vector3f(static_cast<float>((u - K.cx) / K.fx) * z,
                                                      static_cast<float>((v - K.cy) / K.fy) * z, z)
                                    : Eigen::Vector3f(Unproject(K, u, v, z).cast<float>());
  return R * (p_cam * (SmoothedDepth(f.depth, K.width, K.height, u, v, band) / z)) +
         t;  // the same ray
}

// Long (over ~80 lines) on purpose: the hot per-pixel loop, its crop bounds held in locals so
// that the compiler keeps them in registers (docs/performance.md, the back-projection's crop).
WorldCloud BackProject(const FrameSet& frames, const BackProjectionConfig& c, WorkerPool* pool) {
  WorldCloud cloud;
  struct Part {
    std::vector<Eigen::Vector3f> points;
    std::vector<uint32_t> pixels;
  };
  std::vector<Part> parts;  // per chunk of rows, on several threads
  for (size_t ci = 0; ci < frames.frames.size(); ++ci) {
    const DepthFrame& f = frames.frames[ci];
    const CameraIntrinsics& K = f.intrinsics;
    cloud.camera_centres.push_back(f.T_world_camera.translation().cast<float>());
    if (K.width <= 0 || K.height <= 0 || f.depth.size() != static_cast<size_t>(K.width) * K.height)
      continue;
    const Eigen::Matrix3f R = f.T_world_camera.linear().cast<float>();
    const Eigen::Vector3f t = f.T_world_camera.translation().cast<float>();
    const bool distorted = !K.distortion.IsZero();
    const bool smooth = c.smooth_depth;
    const float band = static_cast<float>(c.smooth_depth_band_m);
    // The depth range and the crop in float, the same decisions as in double: a float x is >= (or
    // <) a double m exactly when it is >= (<) the smallest float not below m, and > (<=) m
    // exactly when it is > (<=) the largest float not above m.
    const auto float_at_least = [](double m) {
      const float f = static_cast<float>(m);
      return static_cast<double>(f) < m ? std::nextafter(f, std::numeric_limits<float>::infinity())
                                        : f;
    };
    const auto float_at_most = [](double m) {
      const float f = static_cast<float>(m);
      return static_cast<double>(f) > m ? std::nextafter(f, -std::numeric_limits<float>::infinity())
                                        : f;
    };
    const Eigen::Vector3f box_min(float_at_least(c.workspace.min().x()),
                                  float_at_least(c.workspace.min().y()),
                                  float_at_least(c.workspace.min().z()));
    const Eigen::Vector3f box_max(float_at_most(c.workspace.max().x()),
                                  float_at_most(c.workspace.max().y()),
                                  float_at_most(c.workspace.max().z()));
    const float depth_above = float_at_most(c.min_depth_m),
                depth_below = float_at_least(c.max_depth_m);
    const bool crop_table = c.table_clearance_m >= 0;
    const float table_top =
        float_at_least(c.table_z_m + c.table_clearance_m);  // p.z() < it: on the table
    // The pinhole ray's x/z and y/z per column and row (the same numbers as per pixel).
    std::vector<float> x_of_u(static_cast<size_t>(K.width)), y_of_v(static_cast<size_t>(K.height));
    for (int u = 0; u < K.width; ++u)
      x_of_u[static_cast<size_t>(u)] = static_cast<float>((u - K.cx) / K.fx);
    for (int v = 0; v < K.height; ++v)
      y_of_v[static_cast<size_t>(v)] = static_cast<float>((v - K.cy) / K.fy);
    // Rows r·stride for r in [r0, r1), in order, into `out`.
    auto rows = [&](size_t r0, size_t r1, std::vector<Eigen::Vector3f>& out,
                    std::vector<uint32_t>& out_pixels) {
      // Locals, not the captured references: the pushes below could alias them for the compiler,
      // which would then reload every bound for every pixel.
      const float z_above = depth_above, z_below = depth_below;
      const int stride = c.pixel_stride, width = K.width;
      for (size_t r = r0; r < r1; ++r) {
        const int v = static_cast<int>(r) * stride;
        const float* row = f.depth.data() + static_cast<size_t>(v) * width;
        for (int u = 0; u < width; u += stride) {
          const float z = row[u];
          if (!(z > z_above && z < z_below))
            continue;  // z in (min_depth_m, max_depth_m); rejects NaN
          Eigen::Vector3f p_cam;
          if (distorted) {
            p_cam = Unproject(K, u, v, z).cast<float>();
          } else {
            p_cam = {x_of_u[static_cast<size_t>(u)] * z, y_of_v[static_cast<size_t>(v)] * z, z};
          }
          const Eigen::Vector3f p = R * p_cam + t;
          if (crop_table && p.z() < table_top) continue;
          if (!((p.array() >= box_min.array()).all() && (p.array() <= box_max.array()).all()))
            continue;
          const uint32_t pixel =
              static_cast<uint32_t>(v) * static_cast<uint32_t>(K.width) + static_cast<uint32_t>(u);
          out.push_back(smooth ? SmoothedPoint(f, R, t, pixel, band) : p);
          out_pixels.push_back(pixel);
        }
      }
    };
    const size_t n_rows = static_cast<size_t>((K.height + c.pixel_stride - 1) / c.pixel_stride);
    if (ChunkCount(pool, n_rows) == 1) {
      rows(0, n_rows, cloud.points, cloud.pixel);
    } else {
      parts.resize(static_cast<size_t>(ChunkCount(pool, n_rows)));
      ForChunks(pool, n_rows, [&](size_t r0, size_t r1, int chunk) {
        // Filled as a local: the parts' vector headers share cache lines (false sharing).
        Part part = std::move(parts[static_cast<size_t>(chunk)]);
        part.points.clear();
        part.pixels.clear();
        rows(r0, r1, part.points, part.pixels);
        parts[static_cast<size_t>(chunk)] = std::move(part);
      });
      for (const Part& part : parts) {
        cloud.points.insert(cloud.points.end(), part.points.begin(), part.points.end());
        cloud.pixel.insert(cloud.pixel.end(), part.pixels.begin(), part.pixels.end());
      }
    }
    cloud.camera.resize(cloud.points.size(), static_cast<int>(ci));
  }
  return cloud;
}

}  // namespace armsight::tracker
