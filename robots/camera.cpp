#include "robots/camera.hpp"

#include "robots/camera_fields.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armsight {

const std::vector<config::Field<CameraIntrinsics>>& IntrinsicsFields() {
  using K = CameraIntrinsics;
  const config::Range side = config::Range::Closed(1, kMaxImageSide);
  static const std::vector<config::Field<K>> fields = {
      config::Integer("width", &K::width, side),
      config::Integer("height", &K::height, side),
      config::Number("fx", &K::fx, config::Range::Above(0)),
      config::Number("fy", &K::fy, config::Range::Above(0)),
      config::Number("cx", &K::cx, config::Range::Finite()),
      config::Number("cy", &K::cy, config::Range::Finite()),
  };
  return fields;
}

void CameraIntrinsics::ValidateOrThrow() const {
  config::Validate(*this, IntrinsicsFields(), "intrinsics.");
  const config::Check c("intrinsics.");
  for (const double k :
       {distortion.k1, distortion.k2, distortion.p1, distortion.p2, distortion.k3}) {
    c.InRange("distortion", k, config::Range::Finite());
  }
}

Eigen::Vector2d Distort(const Distortion& d, const Eigen::Vector2d& xy) {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + d.k1 * r2 + d.k2 * r2 * r2 + d.k3 * r2 * r2 * r2;
  return {x * radial + 2 * d.p1 * x * y + d.p2 * (r2 + 2 * x * x),
          y * radial + d.p1 * (r2 + 2 * y * y) + 2 * d.p2 * x * y};
}

Eigen::Vector2d Undistort(const Distortion& d, const Eigen::Vector2d& xy_distorted) {
  if (d.IsZero()) return xy_distorted;
  Eigen::Vector2d xy = xy_distorted;
  for (int i = 0; i < 20; ++i) xy += xy_distorted - Distort(d, xy);
  return xy;
}

Eigen::Vector2d Project(const CameraIntrinsics& K, const Eigen::Vector3d& p) {
  const Eigen::Vector2d xy = Distort(K.distortion, p.head<2>() / p.z());
  return {K.fx * xy.x() + K.cx, K.fy * xy.y() + K.cy};
}

Eigen::Vector3d Unproject(const CameraIntrinsics& K, double u, double v, double z) {
  const Eigen::Vector2d xy = Undistort(K.distortion, {(u - K.cx) / K.fx, (v - K.cy) / K.fy});
  return {xy.x() * z, xy.y() * z, z};
}

double HorizontalFov(const CameraIntrinsics& K) {
  return std::atan((K.cx + 0.5) / K.fx) + std::atan((K.width - 0.5 - K.cx) / K.fx);
}
double VerticalFov(const CameraIntrinsics& K) {
  return std::atan((K.cy + 0.5) / K.fy) + std::atan((K.height - 0.5 - K.cy) / K.fy);
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = target - eye;
  if (z.norm() < 1e-12) throw std::invalid_argument("LookAt: eye and target coincide");
  const Eigen::Vector3d zn = z.normalized();
  const Eigen::Vector3d x = zn.cross(up);  // image right = forward x up
  if (x.norm() < 1e-9)
    throw std::invalid_argument("LookAt: the up vector is along the view direction");
  const Eigen::Vector3d xn = x.normalized();
  const Eigen::Vector3d yn = zn.cross(xn);  // image down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = xn;
  T.linear().col(1) = yn;
  T.linear().col(2) = zn;
  T.translation() = eye;
  return T;
}

namespace {
// Body (x forward, y left, z up) to optical (x right, y down, z forward).
Eigen::Matrix3d RBodyOptical() {
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return R;
}
}  // namespace

Eigen::Isometry3d CameraPoseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix() *
               RBodyOptical();
  T.translation() = xyz;
  return T;
}

Eigen::Vector3d CameraRollPitchYaw(const Eigen::Isometry3d& T_world_camera) {
  // R_world_body = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d R = T_world_camera.linear() * RBodyOptical().transpose();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

}  // namespace armsight
