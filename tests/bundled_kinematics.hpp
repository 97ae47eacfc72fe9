#pragma once
/// @file The bundled IRB 120 without its meshes (kinematics only), loaded once per test process:
/// for tests of kinematics and of what is built on it (IK, the servo controller).

#include "robots/robot_model.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

namespace armsight::test {

inline const RobotModel& BundledKinematics() {
  static const RobotModel robot = [] {
    UrdfLoadOptions o;
    o.load_geometry = false;
    return LoadRobot(BundledRobot(), o);
  }();
  return robot;
}

}  // namespace armsight::test
