#include "harness/outputs/camera_frame_files.hpp"

#include "bags/bag_writer.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace armsight::harness {
namespace {

void Write(const std::string& path, const cv::Mat& img) {
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
}

cv::Vec3b LabelColour(std::uint16_t label) {
  if (label == 0) return {0, 0, 0};
  // Hues a golden angle apart: neighbouring labels (adjacent links) get clearly different
  // colours, and a label always gets the same one.
  const double hue = std::fmod(label * 137.50776, 360.0) / 2.0;  // OpenCV hue: 0..180
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, label == 1 ? 60 : 200, 230)), bgr;  // the table pale
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

}  // namespace

void WriteDepthPng(const std::string& path, const std::vector<float>& depth_m, int width,
                   int height) {
  cv::Mat img(height, width, CV_16UC1);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      // The one rounding of every 16-bit millimetre image armsight writes (PNGs, bags).
      img.at<std::uint16_t>(v, u) =
          bags::DepthToMillimetres(depth_m[static_cast<size_t>(v) * width + u]);
    }
  }
  Write(path, img);
}

void WriteLabelPng(const std::string& path, const std::vector<std::uint16_t>& labels, int width,
                   int height) {
  cv::Mat img(height, width, CV_16UC1);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u)
      img.at<std::uint16_t>(v, u) = labels[static_cast<size_t>(v) * width + u];
  }
  Write(path, img);
}

void WriteIrPng(const std::string& path, const std::vector<std::uint16_t>& ir, int width,
                int height) {
  WriteLabelPng(path, ir, width, height);  // the same 16-bit grey image
}

void WriteIrPreview(const std::string& path, const std::vector<std::uint16_t>& ir, int width,
                    int height, const std::string& title) {
  std::vector<std::uint16_t> sorted(ir);
  const size_t p99 = sorted.size() * 99 / 100;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(p99), sorted.end());
  const double top = std::max<double>(1.0, sorted.empty() ? 1.0 : sorted[p99]);
  const int header = 26;
  cv::Mat out(height + header, width, CV_8UC1, cv::Scalar(255));
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      out.at<uchar>(v + header, u) = static_cast<uchar>(
          std::min(255.0, std::round(ir[static_cast<size_t>(v) * width + u] * 255.0 / top)));
  cv::putText(out, title, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0), 1, cv::LINE_AA);
  Write(path, out);
}

void WriteDepthPreview(const std::string& path, const std::vector<float>& depth_m,
                       const std::vector<std::uint16_t>& labels, int width, int height,
                       const std::string& title, double near_m, double far_m) {
  const int header = 26, footer = 30;
  cv::Mat grey(height, width, CV_8UC1);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const float d = depth_m[static_cast<size_t>(v) * width + u];
      const double x = d > 0 ? (d - near_m) / (far_m - near_m) : 0;
      grey.at<uchar>(v, u) = static_cast<uchar>(std::clamp(x, 0.0, 1.0) * 254 + 1);
    }
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);
  cv::Mat out(height + header + footer, 2 * width + 8, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const size_t k = static_cast<size_t>(v) * width + u;
      out.at<cv::Vec3b>(header + v, u) =
          depth_m[k] > 0 ? colour.at<cv::Vec3b>(v, u) : cv::Vec3b(0, 0, 0);
      out.at<cv::Vec3b>(header + v, width + 8 + u) = LabelColour(labels[k]);
    }
  }
  cv::putText(out, title, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(out, "labels (truth)", {width + 14, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1,
              cv::LINE_AA);
  // Scale bar.
  const int y0 = header + height + 6, bar_w = std::max(60, width - 120);
  for (int x = 0; x < bar_w; ++x) {
    cv::Mat one(1, 1, CV_8UC1, cv::Scalar(1 + 254 * x / std::max(1, bar_w - 1)));
    cv::Mat c;
    cv::applyColorMap(one, c, cv::COLORMAP_TURBO);
    cv::line(out, {60 + x, y0}, {60 + x, y0 + 10}, c.at<cv::Vec3b>(0, 0));
  }
  std::ostringstream lo, hi;
  lo << std::fixed << std::setprecision(1) << near_m << " m";
  hi << std::fixed << std::setprecision(1) << far_m << " m";
  cv::putText(out, lo.str(), {4, y0 + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1,
              cv::LINE_AA);
  cv::putText(out, hi.str(), {64 + bar_w, y0 + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1,
              cv::LINE_AA);
  Write(path, out);
}

void WriteCameraInfo(const std::string& path, const std::string& camera_name,
                     const CameraIntrinsics& K) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << std::setprecision(12);
  const Distortion& d = K.distortion;
  f << "image_width: " << K.width << "\nimage_height: " << K.height
    << "\ncamera_name: " << camera_name << "\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: ["
    << K.fx << ", 0, " << K.cx << ", 0, " << K.fy << ", " << K.cy
    << ", 0, 0, 1]\ndistortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  "
       "data: ["
    << d.k1 << ", " << d.k2 << ", " << d.p1 << ", " << d.p2 << ", " << d.k3 << "]\n"
    << "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
    << "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [" << K.fx << ", 0, " << K.cx
    << ", 0, 0, " << K.fy << ", " << K.cy << ", 0, 0, 0, 1, 0]\n";
  if (!f) throw std::runtime_error("error writing " + path);
}

void WriteLabelledPcd(const std::string& path, const std::vector<LabelledPoint>& points) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "# .PCD v0.7 - Point Cloud Data file format (written by armsight)\nVERSION 0.7\n"
    << "FIELDS x y z label camera\nSIZE 4 4 4 4 4\nTYPE F F F U U\nCOUNT 1 1 1 1 1\n"
    << "WIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size()
    << "\nDATA binary\n";
  for (const auto& p : points) {
    const std::uint32_t label = p.label, camera = p.camera;
    f.write(reinterpret_cast<const char*>(p.p.data()), 12);
    f.write(reinterpret_cast<const char*>(&label), 4);
    f.write(reinterpret_cast<const char*>(&camera), 4);
  }
  if (!f) throw std::runtime_error("error writing " + path);
}

}  // namespace armsight::harness
