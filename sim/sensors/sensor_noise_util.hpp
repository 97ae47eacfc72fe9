#pragma once
/// @file Internals shared by the sensor models: seeded random streams, pixel rays, incidence
/// angles. Not part of the public API.

#include "robots/camera.hpp"
#include "sim/render/depth_view.hpp"

#include <Eigen/Core>

#include <algorithm>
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
  kDotPattern,   ///< physical: the emitter's dot positions (seeded by its pattern_seed)
  kIrLeft,       ///< physical: the (left) infrared image's speckle, shot and read noise
  kIrRight,      ///< physical: the second imager's
  kTofSamples,   ///< physical ToF: the correlation samples' shot and read noise
};

inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The 64-bit Mersenne Twister MT19937-64 (Nishimura 2000), the same sequence as
/// std::mt19937_64 seeded with the same number, with a branch-free twist: libstdc++'s twist
/// branches on each word's low bit, a coin flip that the processor mispredicts half the time,
/// and a frame's million draws spent a tenth of the frame there.
class Mt19937x64 {
 public:
  explicit Mt19937x64(std::uint64_t seed) {
    mt_[0] = seed;
    for (int i = 1; i < kN; ++i)
      mt_[i] = 6364136223846793005ull * (mt_[i - 1] ^ (mt_[i - 1] >> 62)) +
               static_cast<std::uint64_t>(i);
  }
  std::uint64_t operator()() {
    if (next_ >= kN) Twist();
    std::uint64_t y = mt_[next_++];
    y ^= (y >> 29) & 0x5555555555555555ull;
    y ^= (y << 17) & 0x71D67FFFEDA60000ull;
    y ^= (y << 37) & 0xFFF7EEE000000000ull;
    return y ^ (y >> 43);
  }

 private:
  static constexpr int kN = 312, kM = 156;
  static constexpr std::uint64_t kUpper = ~0ull << 31, kLower = ~kUpper,
                                 kMatrixA = 0xB5026F5AA96619E9ull;
  static std::uint64_t Step(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
    const std::uint64_t x = (a & kUpper) | (b & kLower);
    return c ^ (x >> 1) ^ ((0 - (x & 1)) & kMatrixA);
  }
  void Twist() {
    int i = 0;
    for (; i < kN - kM; ++i) mt_[i] = Step(mt_[i], mt_[i + 1], mt_[i + kM]);
    for (; i < kN - 1; ++i) mt_[i] = Step(mt_[i], mt_[i + 1], mt_[i + kM - kN]);
    mt_[kN - 1] = Step(mt_[kN - 1], mt_[0], mt_[kM - 1]);
    next_ = 0;
  }
  std::uint64_t mt_[kN];
  int next_ = kN;
};

class Rng {
 public:
  Rng(std::uint64_t seed, Stream stream)
      : gen_(SplitMix64(seed ^ SplitMix64(static_cast<std::uint64_t>(stream)))) {}
  /// The next 64 random bits.
  std::uint64_t Next() { return gen_(); }
  /// Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  /// Standard normal (Box–Muller, both variates used).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * 3.14159265358979323846 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  Mt19937x64 gen_;
  double spare_ = 0;
  bool has_spare_ = false;
};

/// Standard normal variates by table: the inverse normal CDF at 4096 evenly spaced quantiles
/// (bin centres), interpolated linearly with 32 more random bits. One 64-bit draw per variate, no
/// transcendental call: four times faster than Box-Muller, for the physical path's millions of
/// per-pixel draws (speckle, shot and read noise). Its tails stop at +-3.6 sigma (the quantile
/// 0.5/4096), which loses 0.1 % of the variance.
class TableNormal {
 public:
  static double From(std::uint64_t bits) {
    static const std::vector<double> table = Build();
    const size_t k = static_cast<size_t>(bits >> 52) % (kBins - 1);  // interval k .. k + 1
    const double frac = static_cast<double>((bits >> 20) & 0xFFFFFFFFull) * 0x1.0p-32;
    return table[k] + (table[k + 1] - table[k]) * frac;
  }

 private:
  static constexpr size_t kBins = 4096;
  static std::vector<double> Build() {
    std::vector<double> t(kBins);
    for (size_t k = 0; k < kBins; ++k) {
      const double p = (static_cast<double>(k) + 0.5) / kBins;
      // Newton on Phi(x) = erfc(-x / sqrt 2) / 2 from x = 0: converges to machine precision.
      double x = 0;
      for (int it = 0; it < 60; ++it) {
        const double f = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
        const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2 * 3.14159265358979323846);
        const double step = f / pdf;
        x -= std::clamp(step, -1.0, 1.0);
        if (std::abs(step) < 1e-15) break;
      }
      t[k] = x;
    }
    return t;
  }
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
inline double IncidenceCos(const Eigen::Vector3f& normal, const Eigen::Vector3d& ray,
                           double ray_norm) {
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
