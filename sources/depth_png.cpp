#include "sources/depth_png.hpp"

#include "tracker/depth_frame.hpp"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <stdexcept>

namespace armsight::sources {
namespace fs = std::filesystem;

std::vector<float> ReadDepthPng(const std::string& path, double metres_per_unit,
                                const std::string& unit, int width, int height) {
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such file");
  const cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (img.empty())
    throw std::runtime_error(path + ": not a readable image (truncated or corrupt?)");
  if (img.depth() != CV_16U || img.channels() != 1) {
    const int bits = img.depth() == CV_8U || img.depth() == CV_8S     ? 8
                     : img.depth() == CV_16U || img.depth() == CV_16S ? 16
                                                                      : 32;
    throw std::runtime_error(path + ": expected a 16-bit single-channel depth PNG (" + unit +
                             "), got " + std::to_string(bits) + "-bit with " +
                             std::to_string(img.channels()) + " channel(s)");
  }
  if ((width > 0 && img.cols != width) || (height > 0 && img.rows != height)) {
    throw std::runtime_error(path + ": image is " + std::to_string(img.cols) + "x" +
                             std::to_string(img.rows) + ", the camera's camera_info says " +
                             std::to_string(width) + "x" + std::to_string(height));
  }
  std::vector<float> depth(static_cast<size_t>(img.rows) * img.cols);
  for (int v = 0; v < img.rows; ++v) {
    const auto* row = img.ptr<std::uint16_t>(v);
    for (int u = 0; u < img.cols; ++u)
      depth[static_cast<size_t>(v) * img.cols + u] =
          tracker::DepthSampleToMetres(row[u], metres_per_unit);
  }
  return depth;
}

std::vector<float> ReadDepthPngMm(const std::string& path, int width, int height) {
  return ReadDepthPng(path, 1e-3, "millimetres", width, height);
}

}  // namespace armsight::sources
