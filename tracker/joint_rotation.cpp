#include "tracker/joint_rotation.hpp"

#include <cmath>

namespace armsight::tracker {

SwingTwist DecomposeSwingTwist(const Eigen::Quaterniond& R, const Eigen::Vector3d& axis) {
  SwingTwist out;
  const double axis_norm = axis.norm();
  if (!(axis_norm > 0)) return out;
  const Eigen::Vector3d a = axis / axis_norm;
  Eigen::Quaterniond q = R.normalized();
  // The twist is the projection of q onto the axis: (w, (v . a) a), renormalised. It does not
  // depend on whether the swing is applied before or after the twist.
  const double along = q.vec().dot(a);
  const double norm = std::hypot(q.w(), along);
  if (norm < 1e-12) return out;  // a half-turn swing: the twist is undefined
  out.twist = Eigen::Quaterniond(q.w() / norm, a.x() * along / norm, a.y() * along / norm,
                                 a.z() * along / norm);
  out.swing = q * out.twist.conjugate();
  double angle = 2.0 * std::atan2(along, q.w());  // (-2 pi, 2 pi]
  if (angle > M_PI) angle -= 2.0 * M_PI;
  if (angle <= -M_PI) angle += 2.0 * M_PI;
  out.twist_rad = angle;
  return out;
}

double TwistAngle(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis) {
  return DecomposeSwingTwist(Eigen::Quaterniond(R), axis).twist_rad;
}

}  // namespace armsight::tracker
