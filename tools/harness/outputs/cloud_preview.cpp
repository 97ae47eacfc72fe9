#include "harness/outputs/cloud_preview.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armsight::harness {

std::array<unsigned char, 3> PartColour(size_t i) {
  static const std::array<unsigned char, 3> kPalette[] = {
      {120, 120, 120}, {230, 110, 20}, {40, 120, 220}, {50, 170, 70}, {200, 50, 60},
      {150, 80, 200},  {0, 170, 170},  {210, 180, 30}, {120, 70, 40}, {230, 90, 170}};
  return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

namespace {

struct View {
  std::string name;
  Eigen::Matrix3d R_view_world;  // rows: image right, image up, toward the viewer
};

Eigen::Matrix3d LookFrom(const Eigen::Vector3d& toward_viewer) {
  const Eigen::Vector3d z = toward_viewer.normalized();
  const Eigen::Vector3d up_hint =
      std::abs(z.z()) > 0.95 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x = up_hint.cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  return R;
}

}  // namespace

void WriteCloudPreview(const std::vector<ColouredCloud>& parts, const std::string& title,
                       const std::string& png_path, int panel_px) {
  const std::vector<View> views = {{"front (from -y)", LookFrom({0, -1, 0})},
                                   {"side (from +x)", LookFrom({1, 0, 0})},
                                   {"top (from +z)", LookFrom({0, 0, 1})},
                                   {"oblique", LookFrom({1.0, -1.3, 0.8})}};
  Eigen::AlignedBox3d box;
  for (const auto& p : parts) {
    for (const auto& x : p.cloud.points) box.extend(x);
  }
  const int header = 40, legend = 28;
  const int W = panel_px * 2, H = panel_px * 2 + header + legend;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero());
  const Eigen::Vector3d centre = box.center();
  const double radius = std::max(0.05, 0.5 * box.sizes().norm());
  const double scale = 0.46 * panel_px / radius;                              // px per metre
  const Eigen::Vector3d light = Eigen::Vector3d(0.3, 0.4, 1.0).normalized();  // view frame

  for (size_t v = 0; v < views.size(); ++v) {
    const int ox = static_cast<int>(v % 2) * panel_px,
              oy = header + static_cast<int>(v / 2) * panel_px;
    std::vector<float> zbuf(static_cast<size_t>(panel_px) * panel_px, -1e30f);
    const Eigen::Matrix3d& R = views[v].R_view_world;
    const int splat = std::max(1, static_cast<int>(std::round(scale * 0.0025)));
    for (const auto& part : parts) {
      for (size_t i = 0; i < part.cloud.size(); ++i) {
        const Eigen::Vector3d p = R * (part.cloud.points[i] - centre);
        const Eigen::Vector3d n = i < part.cloud.normals.size()
                                      ? Eigen::Vector3d(R * part.cloud.normals[i])
                                      : Eigen::Vector3d::UnitZ();
        if (n.z() < -0.05) continue;  // facing away: hidden by the front surface anyway
        const int cx = static_cast<int>(std::lround(panel_px / 2 + p.x() * scale));
        const int cy = static_cast<int>(std::lround(panel_px / 2 - p.y() * scale));
        const double shade = 0.35 + 0.65 * std::max(0.0, n.dot(light));
        const cv::Vec3b bgr(static_cast<uchar>(part.rgb[2] * shade),
                            static_cast<uchar>(part.rgb[1] * shade),
                            static_cast<uchar>(part.rgb[0] * shade));
        for (int dy = -splat; dy <= splat; ++dy) {
          for (int dx = -splat; dx <= splat; ++dx) {
            const int x = cx + dx, y = cy + dy;
            if (x < 0 || y < 0 || x >= panel_px || y >= panel_px) continue;
            float& z = zbuf[static_cast<size_t>(y) * panel_px + x];
            if (p.z() > z) {
              z = static_cast<float>(p.z());
              img.at<cv::Vec3b>(oy + y, ox + x) = bgr;
            }
          }
        }
      }
    }
    cv::rectangle(img, cv::Rect(ox, oy, panel_px, panel_px), cv::Scalar(200, 200, 200), 1);
    cv::putText(img, views[v].name, cv::Point(ox + 8, oy + 20), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  // Scale bar: 10 cm.
  const int bar = static_cast<int>(std::lround(0.1 * scale));
  cv::line(img, cv::Point(W - bar - 16, header + panel_px - 14),
           cv::Point(W - 16, header + panel_px - 14), cv::Scalar(0, 0, 0), 2);
  cv::putText(img, "10 cm", cv::Point(W - bar - 16, header + panel_px - 20),
              cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, title, cv::Point(8, 26), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  int lx = 8;
  for (const auto& part : parts) {
    const cv::Scalar c(part.rgb[2], part.rgb[1], part.rgb[0]);
    cv::rectangle(img, cv::Rect(lx, H - legend + 8, 12, 12), c, cv::FILLED);
    cv::putText(img, part.label, cv::Point(lx + 16, H - legend + 19), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    lx += 22 + 8 * static_cast<int>(part.label.size());
  }
  if (!cv::imwrite(png_path, img)) throw std::runtime_error("cannot write " + png_path);
}

}  // namespace armsight::harness
