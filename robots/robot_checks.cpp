#include "robots/robot_checks.hpp"

#include <stdexcept>

namespace armsight {

void CheckTrackable(const RobotModel& robot) {
  if (robot.dof() > 0) return;
  throw std::invalid_argument("URDF " + robot.source + ": robot '" + robot.name +
                              "' has no movable joints; armsight needs a chain of revolute, "
                              "continuous or prismatic joints to track or pose a robot");
}

}  // namespace armsight
