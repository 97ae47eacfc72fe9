#pragma once
/// @file `--bag FILE.bag` of `armsight render` and `armsight run`: the simulation as a ROS 1 bag
/// (bags/bag_types.hpp has the conventions), written beside the output folder:
///
///   /CAMERA/depth/image_raw     sensor_msgs/Image, 16UC1 mm (or 32FC1 m),
///                               frame CAMERA_depth_optical_frame
///   /CAMERA/depth/camera_info   sensor_msgs/CameraInfo, the true intrinsics, same stamp
///   /joint_states               sensor_msgs/JointState, the true joints (rad, URDF joint names)
///   /armsight/estimate/joint_states  the tracker's estimate (`run` only)
///   /tf_static                  ROBOT_ROOT -> CAMERA_depth_optical_frame, the true extrinsics
///   /armsight/cloud             sensor_msgs/PointCloud2, every camera fused (`render` only)
///   /armsight/info              std_msgs/String, JSON: the command, the scenario, its scored
///                               joints
///
/// Stamps are the simulation clock (a bag's own record time is at least 1 ns: rosbag refuses 0).
/// Like the output folder (harness/outputs/output_dir.hpp) the bag is written as FILE.partial-PID
/// and renamed onto FILE when the command completes; a command that fails leaves it closed,
/// readable, as FILE.failed, and FILE as it was.

#include "bags/bag_writer.hpp"
#include "harness/scenario/scenario.hpp"
#include "robots/robot_model.hpp"
#include "sim/cameras/camera_rig.hpp"

#include <memory>
#include <string>
#include <vector>

namespace armsight::harness {

struct BagExportOptions {
  std::string path;  ///< "" = no bag
  bags::DepthEncoding encoding = bags::DepthEncoding::kMono16Mm;
};

/// Throws std::runtime_error when `path` exists and `force` is false ("--bag 'X' exists; pass
/// --force to replace it"), or when its folder does not exist. Call before the work starts.
void CheckBagPath(const std::string& path, bool force);

/// /armsight/info of a bag `command` ("run", "render") writes of `scenario`: {"armsight":
/// command, "scenario": name, "seed": seed, "scored_joints": [1-based]}.
std::string BagInfo(const std::string& command, const Scenario& scenario);

class BagExport {
 public:
  /// Opens FILE.partial-PID and writes /tf_static: every camera's true pose under the robot's
  /// root link, stamped `t0`.
  /// `info`: JSON for /armsight/info (what wrote the bag; harness/pipeline/bag_truth.hpp reads it
  /// back).
  BagExport(const BagExportOptions& options, const RobotModel& robot,
            const std::vector<sim::CameraConfig>& cameras, double t0, const std::string& info);
  /// Without Commit(): closes the bag and renames it to FILE.failed (replacing an earlier one).
  ~BagExport();
  BagExport(const BagExport&) = delete;
  BagExport& operator=(const BagExport&) = delete;

  bags::BagWriter& writer() { return *writer_; }
  bags::DepthEncoding encoding() const { return options_.encoding; }
  /// The robot's joint names in q order, for JointState messages.
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  /// Closes the bag and renames it onto FILE (replacing it). Throws naming the file.
  void Commit();

 private:
  BagExportOptions options_;
  std::string partial_;
  std::vector<std::string> joint_names_;
  std::unique_ptr<bags::BagWriter> writer_;
  bool done_ = false;
};

}  // namespace armsight::harness
