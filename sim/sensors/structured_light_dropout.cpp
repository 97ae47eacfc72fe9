/// @file Dropout at depth edges, after simkinect's filterDisp (Handa et al. 2014; simkinect
/// add_noise.py): the Kinect matches a window of dots, and fails where the window straddles
/// surfaces at different disparities. simkinect runs the test at dot positions and fills the
/// neighbours; here every pixel is a dot (a dense pattern), so the window test applies per pixel.
///
/// For the window of pixel c (side edge_window_px, clipped to the image, n pixels):
///   valid  = #{i : d_i > 0}                       must be >= fraction * n
///   mean   = mean of the valid d_i
///   inlier = #{i valid : |d_i - mean| < edge_inlier_px * w_i},  w_i = weight * r_i^2 (1 at r = 0)
///                                                  must be >= fraction * n
/// The r^2 weight (simkinect: 1.2^2 r^2) lets tilted planes, whose disparity is linear in the
/// image, pass, while a window holding two surfaces fails: with simkinect's numbers the band
/// lost around an edge is about half a window on each side.

#include "sim/sensors/structured_light.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::sim::detail {

void EdgeDropout(std::vector<float>& disparity, int width, int height,
                 const StructuredLightParams& p) {
  const std::vector<float> in = disparity;
  const int h = p.edge_window_px / 2;
  const int side = 2 * h + 1;
  std::vector<double> threshold(static_cast<size_t>(side) * side);
  for (int dy = -h; dy <= h; ++dy)
    for (int dx = -h; dx <= h; ++dx) {
      const int r2 = dx * dx + dy * dy;
      threshold[(dy + h) * side + (dx + h)] =
          p.edge_inlier_px * (r2 == 0 ? 1.0 : p.edge_distance_weight * r2);
    }

  // The window's valid count and disparity sum come from running sums: per column over the
  // window's rows, then over the window's columns. A sum of float disparities in double is exact
  // (a float has 24 bits, a double 53: exact while the window's largest and smallest valid
  // disparity differ by less than 2^22), so the mean is the same number in any summing order.
  std::vector<int> col_valid(width, 0);
  std::vector<double> col_sum(width, 0.0);
  auto add_row = [&](int y, int sign) {
    const float* row = in.data() + static_cast<size_t>(y) * width;
    for (int x = 0; x < width; ++x)
      if (row[x] > 0) {
        col_valid[x] += sign;
        col_sum[x] += sign * static_cast<double>(row[x]);
      }
  };
  int rows_y0 = 0, rows_y1 = -1;  // the rows now summed into the columns
  for (int v = 0; v < height; ++v) {
    const int y0 = std::max(0, v - h), y1 = std::min(height - 1, v + h);
    while (rows_y1 < y1) add_row(++rows_y1, +1);
    while (rows_y0 < y0) add_row(rows_y0++, -1);
    int valid = 0;
    double sum = 0;
    int cols_x0 = 0, cols_x1 = -1;
    for (int u = 0; u < width; ++u) {
      const int x0 = std::max(0, u - h), x1 = std::min(width - 1, u + h);
      while (cols_x1 < x1) {
        ++cols_x1;
        valid += col_valid[cols_x1];
        sum += col_sum[cols_x1];
      }
      while (cols_x0 < x0) {
        valid -= col_valid[cols_x0];
        sum -= col_sum[cols_x0];
        ++cols_x0;
      }
      const size_t c = static_cast<size_t>(v) * width + u;
      if (!(in[c] > 0)) continue;
      const int n = (y1 - y0 + 1) * (x1 - x0 + 1);
      const double needed = p.edge_valid_fraction * n;
      if (valid < needed) {
        disparity[c] = 0;
        continue;
      }
      const double mean = sum / valid;
      // Count inliers until the count is decided: enough of them, or too many outliers.
      int inliers = 0, outliers = 0;
      bool decided = false;
      for (int y = y0; y <= y1 && !decided; ++y) {
        const float* row = in.data() + static_cast<size_t>(y) * width;
        const double* t = threshold.data() + (y - v + h) * side + (x0 - u + h);  // t[0]: column x0
        int row_valid = 0, row_inliers = 0;  // branch-free, so that the loop vectorises
        for (int x = x0; x <= x1; ++x) {
          const double d = row[x];
          row_valid += d > 0;
          row_inliers += (d > 0) & (std::abs(d - mean) < t[x - x0]);
        }
        inliers += row_inliers;
        outliers += row_valid - row_inliers;
        decided = inliers >= needed || valid - outliers < needed;
      }
      if (inliers < needed) disparity[c] = 0;
    }
  }
}

}  // namespace armsight::sim::detail
