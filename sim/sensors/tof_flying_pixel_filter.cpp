/// @file The depth conditions of libfreenect2's edge-aware filter (CpuDepthPacketProcessor,
/// filterPixelStage2): a pixel is a flying pixel, and invalidated, when over its 3x3 neighbours
///   z - z_min > flying_close_m,  z_max - z > flying_far_m,  max(of the two) > flying_max_m,
/// i.e. it hangs between a nearer and a farther surface. libfreenect2: 50 / 30 / 100 mm. Its
/// additional IR-contrast condition and the stage-1 edge count (max 5) are not modelled; border
/// pixels pass unchanged, as there.

#include "sim/sensors/tof.hpp"

#include <algorithm>

namespace armsight::sim::detail {

void FlyingPixelFilter(std::vector<float>& depth, int width, int height, const TofParams& p) {
  const std::vector<float> in = depth;
  for (int v = 1; v + 1 < height; ++v)
    for (int u = 1; u + 1 < width; ++u) {
      const size_t c = static_cast<size_t>(v) * width + u;
      const float z = in[c];
      if (!(z > 0)) continue;
      float lo = z, hi = z;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const float d = in[static_cast<size_t>(v + dv) * width + (u + du)];
          if (d > 0) {
            lo = std::min(lo, d);
            hi = std::max(hi, d);
          }
        }
      const double to_near = z - lo, to_far = hi - z;
      if (to_near > p.flying_close_m && to_far > p.flying_far_m &&
          std::max(to_near, to_far) > p.flying_max_m)
        depth[c] = 0;
    }
}

}  // namespace armsight::sim::detail
