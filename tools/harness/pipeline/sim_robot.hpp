#pragma once
/// @file The simulated robot behind control::RobotInterface: what a controller streams goes to
/// the Bullet world's joint servo as an EGM-like reference (hold q + qd (t - time), at most
/// kMaxExtrapolation_s ahead, clamped into the true robot's joint limits), in the encoders'
/// terms: the world's motors are commanded to the reference minus the hidden encoder offset
/// (belief.robot.encoder_offset_deg), and Read() returns the world's motor angles plus it. The
/// controller never learns the offset from here; only the cameras can show it.

#include "control/robot_interface.hpp"
#include "robots/robot_model.hpp"
#include "sim/physics/world_playback.hpp"

namespace armsight::harness {

class SimRobot : public control::RobotInterface {
 public:
  /// A reference not refreshed for this long is held where it got to (EGM's comm timeout does
  /// the same), s.
  static constexpr double kMaxExtrapolation_s = 0.2;

  /// `robot`: the true robot (its limits); `encoder_offset`: rad per joint (empty: none); the
  /// first reference: at rest at `start_encoder` (encoder terms) at time 0.
  SimRobot(const RobotModel& robot, Eigen::VectorXd encoder_offset,
           const Eigen::VectorXd& start_encoder);

  /// What the world's motors follow (sim::WorldPlayback): the last reference at t, minus the
  /// offset.
  sim::JointTarget MotorReference(double t) const;
  /// The reference for the world (holds `this`, which must outlive it).
  sim::ReferenceFn Reference() const {
    return [this](double t) { return MotorReference(t); };
  }
  /// Where Read() takes the world's joints from (the source's truth(): the state at the last
  /// frame).
  void Observe(const sim::JointState* state) { state_ = state; }

  control::JointFeedback Read() override;
  void Send(const control::JointReference& reference) override;

  const control::JointReference& last_reference() const { return reference_; }
  const Eigen::VectorXd& encoder_offset() const { return offset_; }

 private:
  Eigen::VectorXd lower_, upper_, offset_;
  control::JointReference reference_;
  const sim::JointState* state_ = nullptr;
};

}  // namespace armsight::harness
