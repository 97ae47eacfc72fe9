#pragma once
/// @file Ground truth from a bag's `sensor_msgs/JointState` topic (a real robot's encoders, or
/// the simulator's truth in a bag `armsight run --bag` wrote), as `armsight track --source bag:`
/// scores against it.

#include "bags/bag_reader.hpp"
#include "robots/robot_model.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace armsight::harness {

class BagJointTruth {
 public:
  /// Reads `topic` of `bag` and matches its joint names to the robot's q joints (extra joints in
  /// the bag, a gripper's say, are ignored). Returns nullopt when the bag has no such topic.
  /// Throws std::runtime_error naming the bag and topic for a robot joint missing from the
  /// messages ("bag B: /joint_states has no joint 'joint_5' of the robot (its joints: ...)").
  static std::optional<BagJointTruth> Load(const bags::BagReader& bag, const std::string& topic,
                                           const RobotModel& robot);

  /// rad, the joints at `t`: a message stamped within 1 µs of t as it is, else linear between the
  /// messages before and after t when both are within `max_gap_s` of t; nullopt otherwise.
  std::optional<Eigen::VectorXd> At(double t, double max_gap_s = 0.1) const;
  size_t size() const { return stamps_.size(); }
  std::string describe() const { return bag_ + " " + topic_; }

 private:
  std::string bag_, topic_;
  std::vector<double> stamps_;      ///< sorted
  std::vector<Eigen::VectorXd> q_;  ///< per stamp, in robot q order
};

/// The scored joints (0-based) that the armsight command that wrote `bag` scored (its
/// /armsight/info), so that tracking the bag scores the same joints; nullopt for a bag without
/// it. Throws std::runtime_error naming the bag for malformed info or a joint outside 1..dof.
std::optional<std::vector<int>> BagScoredJoints(const bags::BagReader& bag, int dof);

}  // namespace armsight::harness
