// The structured-light edge dropout (sim/sensors/structured_light_dropout.cpp) against its
// definition.
#include "sim/sensors/sensor_model.hpp"
#include "sim/sensors/sensor_noise_util.hpp"
#include "sim/sensors/structured_light.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace armsight::sim {
namespace {

// Two routes to one result: the running-sum dropout against the window definition computed
// directly (every window summed anew), on disparities with holes, edges and planes.
TEST(StructuredLight, EdgeDropoutsRunningSumsAreTheWindowDefinition) {
  const int W = 97, H = 61;
  StructuredLightParams p = SensorPreset("realsense_r200").structured_light;
  std::vector<float> d(static_cast<size_t>(W) * H);
  detail::Rng rng(7, detail::Stream::kSlAxial);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      double x = u < 40 ? 20.0 + 0.03 * u + 0.02 * v : 31.0 - 0.01 * u;  // two planes and an edge
      if (v > 45 && u > 60) x = 55.5;                                    // a nearer step
      const bool hole = rng.Uniform() < 0.05;
      d[static_cast<size_t>(v) * W + u] = hole ? 0.0f : static_cast<float>(x + 0.05 * rng.Normal());
    }
  for (int window : {9, 5, 4, 1}) {
    p.edge_window_px = window;
    std::vector<float> fast = d;
    detail::EdgeDropout(fast, W, H, p);
    const int h = window / 2;
    size_t kept = 0, dropped = 0;
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const size_t c = static_cast<size_t>(v) * W + u;
        if (!(d[c] > 0)) {
          EXPECT_EQ(fast[c], 0.0f);
          continue;
        }
        const int y0 = std::max(0, v - h), y1 = std::min(H - 1, v + h), x0 = std::max(0, u - h),
                  x1 = std::min(W - 1, u + h);
        const double needed = p.edge_valid_fraction * (y1 - y0 + 1) * (x1 - x0 + 1);
        int valid = 0, inliers = 0;
        double sum = 0;
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x)
            if (d[static_cast<size_t>(y) * W + x] > 0)
              ++valid, sum += d[static_cast<size_t>(y) * W + x];
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const float di = d[static_cast<size_t>(y) * W + x];
            const int r2 = (x - u) * (x - u) + (y - v) * (y - v);
            const double t = p.edge_inlier_px * (r2 == 0 ? 1.0 : p.edge_distance_weight * r2);
            if (di > 0 && std::abs(di - sum / valid) < t) ++inliers;
          }
        const bool keep = valid >= needed && inliers >= needed;
        ASSERT_EQ(fast[c], keep ? d[c] : 0.0f) << "window " << window << " at " << u << "," << v;
        (keep ? kept : dropped)++;
      }
    EXPECT_GT(kept, 100u) << window;  // both outcomes occur, so the comparison means something
    if (window > 1) { EXPECT_GT(dropped, 100u) << window; }
  }
}

}  // namespace
}  // namespace armsight::sim
