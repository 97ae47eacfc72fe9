#include "control/servo_target.hpp"

#include "robots/kinematics.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <stdexcept>
#include <string>

namespace armsight::control {

namespace {

constexpr double kLambda = 1e-2;           // damping of the least-squares step (m and rad alike)
constexpr double kMaxStepRad = 0.2;        // largest change of any joint in one iteration
constexpr double kMaxPositionStepM = 0.1;  // the task-space error one step aims to remove
constexpr double kMaxRotationStepRad = 0.5;
constexpr double kPositionTolM = 1e-4;                      // 0.1 mm
constexpr double kOrientationTolRad = 0.01 * M_PI / 180.0;  // 0.01°

struct PoseError {
  Eigen::Matrix<double, 6, 1> twist;  // [p_target - p; w], w = log(R_target R^T), base frame
  double position = 0, orientation = 0;
};

PoseError ErrorAt(const RobotModel& model, int link, const Eigen::Isometry3d& T_base_target,
                  const Eigen::VectorXd& q, LinkPoses* poses) {
  *poses = ForwardKinematics(model, q);
  const Eigen::Isometry3d& T_base_link = (*poses)[link];
  PoseError e;
  e.twist.head<3>() = T_base_target.translation() - T_base_link.translation();
  // The rotation that takes the current frame onto the target, as a base-frame rotation vector:
  // the angular velocity (FrameJacobian rows 3-5) that removes it in unit time.
  const Eigen::AngleAxisd aa(T_base_target.linear() * T_base_link.linear().transpose());
  e.twist.tail<3>() = aa.axis() * aa.angle();
  e.position = e.twist.head<3>().norm();
  e.orientation = std::fabs(aa.angle());
  return e;
}

}  // namespace

IkResult SolveTcpTarget(const RobotModel& model, int tcp_link, const Eigen::Isometry3d& T_base_tcp,
                        const Eigen::VectorXd& q_start, int max_iterations) {
  if (tcp_link < 0 || tcp_link >= static_cast<int>(model.links.size()))
    throw std::invalid_argument("SolveTcpTarget: tcp_link: expected a link index in [0, " +
                                std::to_string(model.links.size()) + "), got " +
                                std::to_string(tcp_link));
  CheckJointVector(model, q_start);
  if (!T_base_tcp.matrix().allFinite())
    throw std::invalid_argument(
        "SolveTcpTarget: T_base_tcp: expected a finite pose, got a non-finite value");
  if (max_iterations < 0)
    throw std::invalid_argument("SolveTcpTarget: max_iterations: expected >= 0, got " +
                                std::to_string(max_iterations));

  const Eigen::VectorXd lower = model.LowerLimits(), upper = model.UpperLimits();
  Eigen::VectorXd q = q_start.cwiseMax(lower).cwiseMin(upper);
  LinkPoses poses;
  PoseError e = ErrorAt(model, tcp_link, T_base_tcp, q, &poses);

  IkResult best;
  best.q = q;
  best.position_error_m = e.position;
  best.orientation_error_rad = e.orientation;
  // The best configuration is judged by one number: metres plus radians, 1 rad ~ 1 m (a TCP
  // about a metre from the wrist moves that far per radian).
  double best_cost = e.position + e.orientation;

  for (int it = 0; it < max_iterations; ++it) {
    if (e.position < kPositionTolM && e.orientation < kOrientationTolRad) break;
    // Clamp the task-space error so that one linearised step does not aim too far.
    Eigen::Matrix<double, 6, 1> dx = e.twist;
    if (e.position > kMaxPositionStepM) dx.head<3>() *= kMaxPositionStepM / e.position;
    if (e.orientation > kMaxRotationStepRad) dx.tail<3>() *= kMaxRotationStepRad / e.orientation;
    // Damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 dx (Wampler 1986; Buss 2004 Eq. 11).
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = FrameJacobian(model, poses, tcp_link);
    Eigen::Matrix<double, 6, 6> A = J * J.transpose();
    A.diagonal().array() += kLambda * kLambda;
    Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(dx);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > kMaxStepRad) dq *= kMaxStepRad / largest;
    q = (q + dq).cwiseMax(lower).cwiseMin(upper);
    e = ErrorAt(model, tcp_link, T_base_tcp, q, &poses);
    best.iterations = it + 1;
    const double cost = e.position + e.orientation;
    if (cost < best_cost) {
      best_cost = cost;
      best.q = q;
      best.position_error_m = e.position;
      best.orientation_error_rad = e.orientation;
    }
  }
  const auto within = [](double position, double orientation) {
    return position < kPositionTolM && orientation < kOrientationTolRad;
  };
  if (within(e.position, e.orientation)) {  // the last step converged: that one, whatever its cost
    best.q = q;
    best.position_error_m = e.position;
    best.orientation_error_rad = e.orientation;
  }
  best.converged = within(best.position_error_m, best.orientation_error_rad);
  return best;
}

}  // namespace armsight::control
