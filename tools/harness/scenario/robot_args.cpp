#include "harness/scenario/robot_args.hpp"

#include "robots/robot_checks.hpp"
#include "robots/tool_mount.hpp"
#include "robots/urdf_loader.hpp"

namespace armsight::harness {

std::string BundledRobotPath() { return std::string(ARMSIGHT_SOURCE_DIR) + "/robots/irb120_cad"; }
std::string BundledGripperPath() {
  return std::string(ARMSIGHT_SOURCE_DIR) + "/robots/end_effectors/two_finger_gripper";
}

RobotModel LoadRobotWithTool(const std::string& robot_path, const std::string& tool_path,
                             bool load_geometry) {
  UrdfLoadOptions options;
  options.load_geometry = load_geometry;
  RobotModel robot = LoadRobot(robot_path, options);
  CheckTrackable(robot);
  if (tool_path.empty()) return robot;
  const std::string path = tool_path == "gripper" ? BundledGripperPath() : tool_path;
  return MountTool(robot, LoadRobot(path, options), "tool0");
}

}  // namespace armsight::harness
