/// @file The emitter's dot pattern: a fixed pseudo-random field of Gaussian dots (a diffractive
/// optical element's pattern is fixed per device), drawn once per pattern and pinhole.

#include "sim/sensors/physical.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

namespace armsight::sim::detail {

float DotPattern::At(double x, double y) const {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= K.width || y0 + 1 >= K.height) return 0.0f;
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* row = image.data() + static_cast<size_t>(y0) * K.width + x0;
  const float* next = row + K.width;
  return (1 - fy) * ((1 - fx) * row[0] + fx * row[1]) + fy * ((1 - fx) * next[0] + fx * next[1]);
}

namespace {

std::shared_ptr<const DotPattern> Draw(const PhysicalParams& p, const CameraIntrinsics& K) {
  auto pattern = std::make_shared<DotPattern>();
  pattern->K = K;
  pattern->image.assign(static_cast<size_t>(K.width) * K.height, 0.0f);
  Rng rng(static_cast<std::uint64_t>(p.pattern_seed), Stream::kDotPattern);
  const double sigma = p.dot_sigma_rad * K.fx;  // px in the emitter's pinhole
  const int reach = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  const double k = -0.5 / (sigma * sigma);
  for (int i = 0; i < p.dots; ++i) {
    const double x = rng.Uniform() * K.width - 0.5, y = rng.Uniform() * K.height - 0.5;
    const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
    for (int v = std::max(0, cy - reach); v <= std::min(K.height - 1, cy + reach); ++v)
      for (int u = std::max(0, cx - reach); u <= std::min(K.width - 1, cx + reach); ++u) {
        const double d2 = (u - x) * (u - x) + (v - y) * (v - y);
        float& pixel = pattern->image[static_cast<size_t>(v) * K.width + u];
        // Overlapping dots add their light; one dot's peak is 1.
        pixel += static_cast<float>(std::exp(k * d2));
      }
  }
  return pattern;
}

}  // namespace

std::shared_ptr<const DotPattern> PatternFor(const PhysicalParams& p, const CameraIntrinsics& K) {
  using Key = std::tuple<int, int, double, int, int, double, double, double>;
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const DotPattern>> cache;
  const Key key{p.pattern_seed, p.dots, p.dot_sigma_rad, K.width, K.height, K.fx, K.cx, K.cy};
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  if (cache.size() > 32) cache.clear();  // a sweep over patterns: keep the memory bounded
  return cache[key] = Draw(p, K);
}

}  // namespace armsight::sim::detail
