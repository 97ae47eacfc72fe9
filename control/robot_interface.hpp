#pragma once
/// @file The one way a controller moves a robot: joint references streamed to it, joint feedback
/// read from it. The simulator implements it (harness/pipeline/sim_robot.hpp); a real robot's
/// streaming interface maps onto it one to one. For an ABB robot that is Externally Guided Motion
/// (EGM, joint mode): Send() is one EgmSensor message (planned.joints in degrees, speedRef.joints
/// in degrees/s, at up to 250 Hz), Read() the last EgmRobot message (feedback.joints,
/// feedBack.time) — a driver is a thin adapter with a UDP socket and the protobuf types
/// (docs/servo.md).
///
/// Units: rad and rad/s (m, m/s for a prismatic joint), seconds on the controller's clock; joints
/// in the RobotModel's q order. The robot's own joint servo follows the reference; its encoders
/// are what Read() returns: they may be off the true joint angles (an encoder offset, a link that
/// sags past its motor) without the robot knowing, which is why the cameras look.

#include <Eigen/Core>

namespace armsight::control {

/// A reference for the robot's joint servo: be at `q` at `time`, moving at `qd` (velocity
/// feed-forward). The robot holds q + qd (t - time) until the next reference (EGM does the same
/// with its speedRef), clamped into its joint limits.
struct JointReference {
  double time = 0;
  Eigen::VectorXd q;
  Eigen::VectorXd qd;
};

/// What the robot's encoders read at `time`.
struct JointFeedback {
  double time = 0;
  Eigen::VectorXd q;
  Eigen::VectorXd qd;
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  /// The latest feedback (does not block).
  virtual JointFeedback Read() = 0;
  /// Streams one reference (does not block). Throws std::invalid_argument for a wrong size or a
  /// non-finite value.
  virtual void Send(const JointReference& reference) = 0;
};

}  // namespace armsight::control
