#include "harness/outputs/overlay.hpp"

#include "harness/outputs/cloud_preview.hpp"
#include "robots/kinematics.hpp"
#include "robots/link_cloud.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armsight::harness {

std::vector<SurfaceCloud> OverlayModels(const RobotModel& robot, double resolution_m) {
  std::vector<SurfaceCloud> models(robot.links.size());
  LinkCloudOptions o;
  o.resolution = resolution_m;
  for (size_t l = 0; l < robot.links.size(); ++l) {
    if (!robot.links[l].visual.empty()) models[l] = SampleLinkCloud(robot.links[l].visual, o);
  }
  return models;
}

void WriteOverlay(const std::string& png_path, const tracker::DepthFrame& frame,
                  const RobotModel& robot, const std::vector<SurfaceCloud>& models,
                  const Eigen::VectorXd& q, const std::string& title) {
  const CameraIntrinsics& K = frame.intrinsics;
  const int w = K.width, h = K.height;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(40, 40, 40));
  // Captured depth: grey by depth over the valid range (near light, far dark).
  float lo = 1e9f, hi = 0;
  for (float d : frame.depth) {
    if (d > 0 && std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
  }
  if (frame.depth.size() == static_cast<size_t>(w) * h) {
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const float d = frame.depth[static_cast<size_t>(v) * w + u];
        if (!(d > 0) || !std::isfinite(d)) continue;
        const double g = 230 - 170 * (hi > lo ? (d - lo) / (hi - lo) : 0);
        img.at<cv::Vec3b>(v, u) =
            cv::Vec3b(static_cast<uchar>(g), static_cast<uchar>(g), static_cast<uchar>(g));
      }
    }
  }
  // Model points of each link at q, facing the camera, not behind the captured surface.
  const LinkPoses T = ForwardKinematics(robot, q);
  const Eigen::Isometry3d T_camera_world = frame.T_world_camera.inverse();
  const Eigen::Vector3d centre = frame.T_world_camera.translation();
  size_t colour = 0;
  for (size_t l = 0; l < models.size(); ++l) {
    if (models[l].size() == 0) continue;
    const auto rgb = PartColour(colour++);
    const cv::Vec3b bgr(rgb[2], rgb[1], rgb[0]);
    for (size_t i = 0; i < models[l].size(); ++i) {
      const Eigen::Vector3d p = T[l] * models[l].points[i];
      const Eigen::Vector3d n = T[l].linear() * models[l].normals[i];
      if (n.dot(centre - p) <= 0) continue;
      const Eigen::Vector3d pc = T_camera_world * p;
      if (pc.z() <= 0.05) continue;
      const Eigen::Vector2d uv = Project(K, pc);
      const int u = static_cast<int>(std::lround(uv.x())),
                v = static_cast<int>(std::lround(uv.y()));
      if (u < 0 || v < 0 || u >= w || v >= h) continue;
      if (frame.depth.size() == static_cast<size_t>(w) * h) {
        const float d = frame.depth[static_cast<size_t>(v) * w + u];
        if (d > 0 && pc.z() > d + 0.03) continue;  // hidden behind what the camera saw
      }
      img.at<cv::Vec3b>(v, u) = bgr;
    }
  }
  cv::rectangle(img, cv::Rect(0, 0, w, 22), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::putText(img, title, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  if (!cv::imwrite(png_path, img)) throw std::runtime_error("cannot write " + png_path);
}

}  // namespace armsight::harness
