/// @file The census matcher of the R200 as Keselman et al. 2017 describe it: census transform of
/// each infrared image (a bit per neighbour of a census_window square: darker than the centre),
/// Hamming cost between a left pixel and the right pixel d columns to its left, summed over an
/// aggregation_window box, winner-takes-all over the disparities searched, a parabola through the
/// best cost and its neighbours for the subpixel, then three checks: uniqueness (no other
/// disparity nearly as good), left-right (the right image's best match points back) and texture
/// (the window holds more than noise).
///
/// The cost volume is never stored: rows stream through a ring of census-cost rows, a vertical
/// running sum per (column, disparity) and a horizontal running sum per row, so memory is
/// O(width x disparities x window) and every step is a contiguous loop the compiler vectorises.

#include "sim/sensors/physical.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armsight::sim::detail {

namespace {

/// Census bits of every pixel: bit b is set when neighbour b (row-major over the window, centre
/// skipped) is darker than the centre; neighbours outside the image read the nearest edge pixel.
/// Offset by offset over a padded copy, so each pass is one branch-free loop over the image.
std::vector<std::uint64_t> Census(const std::vector<std::uint16_t>& image, int W, int H,
                                  int window) {
  const int r = window / 2, Wp = W + 2 * r;
  std::vector<std::uint16_t> padded(static_cast<size_t>(Wp) * (H + 2 * r));
  for (int y = 0; y < H + 2 * r; ++y) {
    const std::uint16_t* src = image.data() + static_cast<size_t>(std::clamp(y - r, 0, H - 1)) * W;
    std::uint16_t* dst = padded.data() + static_cast<size_t>(y) * Wp;
    for (int x = 0; x < Wp; ++x) dst[x] = src[std::clamp(x - r, 0, W - 1)];
  }
  std::vector<std::uint64_t> census(image.size(), 0);
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) {
      if (du == 0 && dv == 0) continue;
      for (int v = 0; v < H; ++v) {
        const std::uint16_t* centre = image.data() + static_cast<size_t>(v) * W;
        const std::uint16_t* other = padded.data() + static_cast<size_t>(v + r + dv) * Wp + r + du;
        std::uint64_t* out = census.data() + static_cast<size_t>(v) * W;
        for (int u = 0; u < W; ++u) out[u] = (out[u] << 1) | (other[u] < centre[u] ? 1u : 0u);
      }
    }
  return census;
}

/// One row's census costs, cost[u * D + k] = popcount(left(u) ^ right(u - d_k)), d_k = dmin + k;
/// `worst` where u - d_k leaves the image.
inline __attribute__((always_inline)) void CostRowBody(const std::uint64_t* left,
                                                       const std::uint64_t* right, int W, int D,
                                                       int dmin, std::uint8_t worst,
                                                       std::uint8_t* cost) {
  for (int u = 0; u < W; ++u) {
    std::uint8_t* c = cost + static_cast<size_t>(u) * D;
    const std::uint64_t l = left[u];
    for (int k = 0; k < D; ++k) {
      const int x = u - dmin - k;
      c[k] = x >= 0 && x < W ? static_cast<std::uint8_t>(__builtin_popcountll(l ^ right[x]))
                             : worst;
    }
  }
}

#if defined(__x86_64__)
// The popcnt instruction where the processor has it (every x86-64 since 2008); the portable
// build's popcount is a bit-twiddling call.
__attribute__((target("popcnt"))) void CostRowPopcnt(const std::uint64_t* l,
                                                     const std::uint64_t* r, int W, int D,
                                                     int dmin, std::uint8_t worst,
                                                     std::uint8_t* cost) {
  CostRowBody(l, r, W, D, dmin, worst, cost);
}
#endif

void CostRowPortable(const std::uint64_t* l, const std::uint64_t* r, int W, int D, int dmin,
                     std::uint8_t worst, std::uint8_t* cost) {
  CostRowBody(l, r, W, D, dmin, worst, cost);
}

using CostRowFn = void (*)(const std::uint64_t*, const std::uint64_t*, int, int, int,
                           std::uint8_t, std::uint8_t*);

CostRowFn PickCostRow() {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("popcnt")) return CostRowPopcnt;
#endif
  return CostRowPortable;
}

/// The window standard deviation of the image over its noise, per pixel, from integral images.
std::vector<float> TextureOverNoise(const std::vector<std::uint16_t>& image, int W, int H, int r,
                                    const MatchOptions& o) {
  std::vector<double> s1(static_cast<size_t>(W + 1) * (H + 1), 0.0), s2 = s1;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double x = image[static_cast<size_t>(v) * W + u];
      const size_t i = static_cast<size_t>(v + 1) * (W + 1) + u + 1;
      s1[i] = x + s1[i - 1] + s1[i - W - 1] - s1[i - W - 2];
      s2[i] = x * x + s2[i - 1] + s2[i - W - 1] - s2[i - W - 2];
    }
  const double read_dn2 = o.read_noise_e * o.dn_per_e * o.read_noise_e * o.dn_per_e;
  std::vector<float> ratio(image.size(), 0.0f);
  for (int v = r; v < H - r; ++v)
    for (int u = r; u < W - r; ++u) {
      auto box = [&](const std::vector<double>& s) {
        const size_t a = static_cast<size_t>(v - r) * (W + 1) + (u - r);
        const size_t b = static_cast<size_t>(v + r + 1) * (W + 1) + (u - r);
        const int w = 2 * r + 1;
        return s[b + w] - s[b] - s[a + w] + s[a];
      };
      const double n = (2.0 * r + 1) * (2.0 * r + 1);
      const double mean = box(s1) / n;
      const double var = std::max(0.0, box(s2) / n - mean * mean);
      // Noise of one pixel at this brightness, in DN: shot (mean e-) and read.
      const double noise2 = mean * o.dn_per_e + read_dn2;
      ratio[static_cast<size_t>(v) * W + u] = static_cast<float>(std::sqrt(var / noise2));
    }
  return ratio;
}

}  // namespace

// Long (over ~80 lines) on purpose: one streaming pass over the rows, whose ring, running sums
// and checks share their buffers; split, each piece would pass all of them.
std::vector<float> MatchCensus(const std::vector<std::uint16_t>& left,
                               const std::vector<std::uint16_t>& right, int W, int H,
                               const MatchOptions& o) {
  const int D = o.disparities, dmin = o.min_disparity, r = o.aggregation_window / 2;
  const int win = 2 * r + 1;
  const std::uint8_t worst =
      static_cast<std::uint8_t>(o.census_window * o.census_window - 1);  // every bit differs
  const std::vector<std::uint64_t> cl = Census(left, W, H, o.census_window),
                                   cr = Census(right, W, H, o.census_window);
  const std::vector<float> texture = TextureOverNoise(left, W, H, r, o);
  const CostRowFn cost_row = PickCostRow();
  const size_t row_cells = static_cast<size_t>(W) * D;

  std::vector<std::uint8_t> ring(row_cells * win);  // the last `win` rows' costs
  std::vector<std::uint16_t> column(row_cells, 0);  // vertical sums over the ring
  std::vector<std::uint16_t> agg(row_cells, 0);     // box sums of the current output row
  std::vector<int> right_best(static_cast<size_t>(W));
  std::vector<float> disparity(static_cast<size_t>(W) * H, std::numeric_limits<float>::quiet_NaN());

  auto ring_row = [&](int y) { return ring.data() + static_cast<size_t>(y % win) * row_cells; };
  for (int y = 0; y < H; ++y) {
    // Stream row y into the ring; the column sums cover rows y - 2r .. y.
    std::uint8_t* c_new = ring_row(y);
    if (y >= win) {
      const std::uint8_t* c_old = c_new;  // row y - win, about to be overwritten
      for (size_t j = 0; j < row_cells; ++j) column[j] -= c_old[j];
    }
    cost_row(cl.data() + static_cast<size_t>(y) * W, cr.data() + static_cast<size_t>(y) * W, W,
             D, dmin, worst, c_new);
    for (size_t j = 0; j < row_cells; ++j) column[j] += c_new[j];
    if (y < 2 * r) continue;
    const int v = y - r;  // the output row centred in the ring

    // Horizontal box sums: agg(u) = sum of column(u - r .. u + r), for u in [r, W - r).
    std::uint16_t* a = agg.data();
    std::fill(a + static_cast<size_t>(r) * D, a + static_cast<size_t>(r + 1) * D, 0);
    for (int x = 0; x < win; ++x)
      for (int k = 0; k < D; ++k) a[static_cast<size_t>(r) * D + k] += column[static_cast<size_t>(x) * D + k];
    for (int u = r + 1; u < W - r; ++u) {
      std::uint16_t* out = a + static_cast<size_t>(u) * D;
      const std::uint16_t* prev = out - D;
      const std::uint16_t* add = column.data() + static_cast<size_t>(u + r) * D;
      const std::uint16_t* sub = column.data() + static_cast<size_t>(u - r - 1) * D;
      for (int k = 0; k < D; ++k) out[k] = static_cast<std::uint16_t>(prev[k] + add[k] - sub[k]);
    }

    // The right image's best disparity at column x, over the left pixels x + d_k (on demand).
    std::fill(right_best.begin(), right_best.end(), -1);
    auto best_for_right = [&](int x) {
      int& best = right_best[static_cast<size_t>(x)];
      if (best >= 0) return best;
      int kb = 0;
      unsigned cb = std::numeric_limits<unsigned>::max();
      for (int k = 0; k < D; ++k) {
        const int u = x + dmin + k;
        if (u < r || u >= W - r) continue;
        const unsigned c = a[static_cast<size_t>(u) * D + k];
        if (c < cb) cb = c, kb = k;
      }
      return best = kb;
    };

    for (int u = r; u < W - r; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      if (texture[i] < o.min_texture_sigmas) continue;  // no pattern: nothing to match
      const std::uint16_t* c = a + static_cast<size_t>(u) * D;
      std::uint16_t best = std::numeric_limits<std::uint16_t>::max();
      for (int k = 0; k < D; ++k) best = std::min(best, c[k]);
      int kb = 0;
      while (c[kb] != best) ++kb;
      if (kb == 0 || kb == D - 1) continue;  // at the search's end: the true match may lie beyond
      // Uniqueness: every disparity more than 1 px away costs at least (1 + uniqueness) best.
      std::uint16_t second = std::numeric_limits<std::uint16_t>::max();
      for (int k = 0; k < kb - 1; ++k) second = std::min(second, c[k]);
      for (int k = kb + 2; k < D; ++k) second = std::min(second, c[k]);
      if (second < best * (1.0 + o.uniqueness)) continue;
      // The right match must point back.
      const int d_int = dmin + kb;
      if (o.left_right_tolerance >= 0) {
        const int x = u - d_int;
        if (x < 0 || x >= W) continue;
        if (std::abs(dmin + best_for_right(x) - d_int) > o.left_right_tolerance) continue;
      }
      // Parabola through (kb - 1, kb, kb + 1).
      const double cm = c[kb - 1], c0 = c[kb], cp = c[kb + 1];
      const double curvature = cm - 2 * c0 + cp;
      const double offset = curvature > 0 ? 0.5 * (cm - cp) / curvature : 0.0;
      disparity[i] = static_cast<float>(d_int + std::clamp(offset, -0.5, 0.5));
    }
  }
  return disparity;
}

}  // namespace armsight::sim::detail
