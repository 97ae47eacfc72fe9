#include "harness/pipeline/sim_robot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armsight::harness {

SimRobot::SimRobot(const RobotModel& robot, Eigen::VectorXd encoder_offset,
                   const Eigen::VectorXd& start_encoder)
    : lower_(robot.LowerLimits()), upper_(robot.UpperLimits()), offset_(std::move(encoder_offset)) {
  if (offset_.size() == 0) offset_ = Eigen::VectorXd::Zero(robot.dof());
  reference_.time = 0;
  reference_.q = start_encoder;
  reference_.qd = Eigen::VectorXd::Zero(robot.dof());
}

sim::JointTarget SimRobot::MotorReference(double t) const {
  const double dt = std::clamp(t - reference_.time, 0.0, kMaxExtrapolation_s);
  sim::JointTarget m{reference_.q + reference_.qd * dt - offset_, reference_.qd};
  for (Eigen::Index j = 0; j < m.q.size(); ++j) {
    if (m.q[j] <= lower_[j] || m.q[j] >= upper_[j]) {  // the robot's own limits stop it
      m.q[j] = std::clamp(m.q[j], lower_[j], upper_[j]);
      m.qd[j] = 0;
    }
  }
  if (t - reference_.time > kMaxExtrapolation_s) m.qd.setZero();
  return m;
}

control::JointFeedback SimRobot::Read() {
  if (!state_) throw std::logic_error("SimRobot::Read before Observe");
  return {state_->time, state_->q + offset_, state_->qd};
}

void SimRobot::Send(const control::JointReference& r) {
  const Eigen::Index n = offset_.size();
  if (r.q.size() != n || r.qd.size() != n) {
    throw std::invalid_argument("SimRobot::Send: expected " + std::to_string(n) +
                                " joints, got q " + std::to_string(r.q.size()) + ", qd " +
                                std::to_string(r.qd.size()));
  }
  if (!r.q.allFinite() || !r.qd.allFinite() || !std::isfinite(r.time)) {
    throw std::invalid_argument("SimRobot::Send: a non-finite reference");
  }
  reference_ = r;
}

}  // namespace armsight::harness
