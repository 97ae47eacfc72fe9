/// @file The semi-global matcher of the D4xx class: OpenCV's StereoSGBM in MODE_SGBM
/// (Hirschmüller 2008 over 5 paths, Birchfield-Tomasi pixel cost, block sums, 1/16 px subpixel,
/// uniqueness, left-right check). The D4xx ASIC's matcher is semi-global too (Intel's
/// "Intel RealSense D400 series product family datasheet"), which is why it is used here rather
/// than the census box matcher of the R200. MODE_SGBM runs serially, so the result does not
/// depend on OpenCV's thread count.

#include "sim/sensors/physical.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace armsight::sim::detail {

std::vector<float> MatchSgbm(const std::vector<std::uint16_t>& left,
                             const std::vector<std::uint16_t>& right, int W, int H,
                             const MatchOptions& o, int bits) {
  // SGBM matches 8-bit images. The left image's 99th percentile maps to 255 (the device's
  // auto gain): a dim pattern keeps its grey levels instead of losing them to the top bits.
  std::vector<std::uint16_t> sorted(left);
  const size_t p99 = sorted.size() * 99 / 100;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(p99), sorted.end());
  const double top = std::max<double>(1.0, sorted.empty() ? 1.0 : sorted[p99]);
  const double scale = std::min(255.0 / top, 255.0 / (std::ldexp(1.0, bits) - 1) * 256.0);
  cv::Mat l8(H, W, CV_8U), r8(H, W, CV_8U);
  auto to8 = [scale](std::uint16_t x) {
    return static_cast<std::uint8_t>(std::min(255.0, std::round(x * scale)));
  };
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      l8.at<std::uint8_t>(v, u) = to8(left[i]);
      r8.at<std::uint8_t>(v, u) = to8(right[i]);
    }
  const int block = o.aggregation_window;
  // P1, P2: OpenCV's recommended 8 and 32 times the block area (one channel), as SAPIEN and
  // BlenderProc use them.
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(
      o.min_disparity, o.disparities, block, 8 * block * block, 32 * block * block,
      o.left_right_tolerance >= 0 ? static_cast<int>(std::lround(o.left_right_tolerance)) : -1,
      /*preFilterCap=*/31, static_cast<int>(std::lround(o.uniqueness * 100)),
      /*speckleWindowSize=*/0, /*speckleRange=*/0, cv::StereoSGBM::MODE_SGBM);
  cv::Mat disp;
  sgbm->compute(l8, r8, disp);  // CV_16S, 16 x disparity; below min_disparity * 16 = invalid
  std::vector<float> out(static_cast<size_t>(W) * H, std::numeric_limits<float>::quiet_NaN());
  const int invalid_below = o.min_disparity * 16;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const short d16 = disp.at<short>(v, u);
      if (d16 < invalid_below || d16 <= 0) continue;
      out[static_cast<size_t>(v) * W + u] = d16 / 16.0f;
    }
  return out;
}

}  // namespace armsight::sim::detail
