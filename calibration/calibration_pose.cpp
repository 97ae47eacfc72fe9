#include "calibration/calibration_pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace armsight::calibration {

namespace {

double Wrap(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

}  // namespace

std::string DofMask::ToString() const {
  std::string s;
  const auto add = [&s](bool on, const char* name) {
    if (on) s += (s.empty() ? "" : " ") + std::string(name);
  };
  add(x, "x");
  add(y, "y");
  add(z, "z");
  add(roll, "roll");
  add(pitch, "pitch");
  add(yaw, "yaw");
  return s.empty() ? "none" : s;
}

PoseError ComparePoses(const Eigen::Isometry3d& est, const Eigen::Isometry3d& truth) {
  PoseError e;
  e.translation_xyz_m = est.translation() - truth.translation();
  e.translation_m = e.translation_xyz_m.norm();
  e.rotation_rad = Eigen::AngleAxisd(truth.linear().transpose() * est.linear()).angle();
  const Eigen::Vector3d a = CameraRollPitchYaw(est), b = CameraRollPitchYaw(truth);
  for (int i = 0; i < 3; ++i) e.rpy_rad[i] = Wrap(a[i] - b[i]);
  return e;
}

std::string PoseError::ToString() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3g mm, %.3g deg", translation_mm(), rotation_deg());
  return buf;
}

}  // namespace armsight::calibration
