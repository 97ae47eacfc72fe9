#pragma once
/// @file Internals shared by the sensor models: seeded random streams, pixel rays, incidence
/// angles. Not part of the public API.

#include "robots/camera.hpp"
#include "sim/depth_view.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace armsight::sim::detail {

/// One independent random stream per effect, so toggling one effect leaves the others' draws
/// unchanged. Uniform and normal variates are computed here (not by <random>'s distributions,
/// whose algorithms differ between standard libraries), so a seed gives the same image everywhere.
enum class Stream : std::uint64_t {
  kSlAxial = 1,
  kSlLateral,
  kSlOblique,
  kSlAlbedo,
  kSlInterference,
  kTofAxial,
};

inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// xoshiro256++ (Blackman and Vigna, "Scrambled linear pseudorandom number generators", 2021):
/// 256 bits of state, period 2^256 - 1, and a few operations per number (a 64-bit Mersenne
/// Twister costs several times more, which a frame's million draws felt). The state is seeded
/// with four outputs of SplitMix64 of (seed, stream), as its authors recommend.
class Rng {
 public:
  Rng(std::uint64_t seed, Stream stream) {
    std::uint64_t x = seed ^ SplitMix64(static_cast<std::uint64_t>(stream));
    for (std::uint64_t& word : s_) {
      word = SplitMix64(x);
      x += 0x9E3779B97F4A7C15ull;
    }
  }
  /// The next 64 random bits.
  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Standard normal: Marsaglia's polar method, both variates used. A point (x, y) uniform in
  /// the unit disc (drawn from the square, 21 % rejected) with s = x^2 + y^2 gives the two
  /// independent normals x m and y m, m = sqrt(-2 ln(s) / s): Box-Muller without its sine and
  /// cosine.
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double x, y, s;
    do {
      x = 2.0 * Uniform() - 1.0;
      y = 2.0 * Uniform() - 1.0;
      s = x * x + y * y;
    } while (s >= 1.0 || s == 0.0);
    const double m = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = y * m;
    has_spare_ = true;
    return x * m;
  }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

/// Rays (z = 1) of every pixel of K, through the distortion model. Undistorted, a ray is
/// ((u - cx) / fx, (v - cy) / fy, 1): those quotients are kept per column and per row, so a
/// lookup divides nothing; distorted, every pixel's ray is in a table.
class PixelRays {
 public:
  explicit PixelRays(const CameraIntrinsics& K) : K_(K) {
    if (K.distortion.IsZero()) {
      x_.resize(static_cast<size_t>(K.width));
      y_.resize(static_cast<size_t>(K.height));
      for (int u = 0; u < K.width; ++u) x_[static_cast<size_t>(u)] = (u - K.cx) / K.fx;
      for (int v = 0; v < K.height; ++v) y_[static_cast<size_t>(v)] = (v - K.cy) / K.fy;
      return;
    }
    table_.resize(static_cast<size_t>(K.width) * K.height);
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u)
        table_[static_cast<size_t>(v) * K.width + u] = Unproject(K, u, v, 1.0);
  }
  /// The ray through pixel (u, v), scaled so that its z is 1: the point at depth z is z * ray.
  Eigen::Vector3d Ray(int u, int v) const {
    if (table_.empty()) return {x_[static_cast<size_t>(u)], y_[static_cast<size_t>(v)], 1.0};
    return table_[static_cast<size_t>(v) * K_.width + u];
  }

 private:
  CameraIntrinsics K_;
  std::vector<double> x_, y_;
  std::vector<Eigen::Vector3d> table_;
};

/// cos of the incidence angle between the camera ray `ray` (of length `ray_norm`) and the
/// surface normal (facing the camera), clamped to [0, 1].
inline double IncidenceCos(const Eigen::Vector3f& normal, const Eigen::Vector3d& ray, double ray_norm) {
  const double c = -normal.cast<double>().dot(ray) / ray_norm;
  return c < 0 ? 0.0 : (c > 1 ? 1.0 : c);
}
inline double IncidenceCos(const Eigen::Vector3f& normal, const Eigen::Vector3d& ray) {
  return IncidenceCos(normal, ray, ray.norm());
}

/// Index of the sub-pixel that stands for output pixel (u, v) in a view super-sampled s times:
/// (s*u + s/2, s*v + s/2), the centre for odd s.
inline size_t CentreSubpixel(const DepthView& view, int s, int u, int v) {
  return view.Index(s * u + s / 2, s * v + s / 2);
}

}  // namespace armsight::sim::detail
