#pragma once
/// @file Plain data that goes into and comes out of a ROS 1 bag (bags/bag_writer.hpp,
/// bags/bag_reader.hpp), so that no other library sees a ROS header.
///
/// The conventions are those of ROS drivers (REP 103, REP 118, sensor_msgs):
///   depth images `sensor_msgs/Image`: `16UC1` in millimetres (0 = invalid) or `32FC1` in metres
///   (NaN or 0 = invalid); `sensor_msgs/CameraInfo` on the sibling topic `.../camera_info`;
///   joints `sensor_msgs/JointState` in radians by joint name; camera poses on `/tf_static`
///   (`tf2_msgs/TFMessage`) as parent -> child transforms.

#include "robots/camera.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace armsight::bags {

/// The depth encodings armsight reads and writes.
enum class DepthEncoding { kMono16Mm, kFloat32M };

/// "16UC1" or "32FC1".
const char* EncodingName(DepthEncoding e);

/// A depth image as it is in the bag: its samples in the bag's encoding, rows packed (the reader
/// removes any row padding and converts big-endian data).
struct DepthImage {
  double stamp = 0;      ///< s, header.stamp
  std::string frame_id;  ///< header.frame_id: the optical frame
  int width = 0, height = 0;
  DepthEncoding encoding = DepthEncoding::kMono16Mm;
  std::vector<std::uint16_t> mm;  ///< 16UC1, width x height, row-major
  std::vector<float> metres;      ///< 32FC1, width x height, row-major
};

struct JointStateSample {
  double stamp = 0;  ///< s, header.stamp
  std::vector<std::string> names;
  std::vector<double> positions;  ///< rad (m for prismatic joints), in `names` order
};

/// One parent -> child transform: p_parent = T_parent_child * p_child.
struct FrameTransform {
  std::string parent, child;
  Eigen::Isometry3d T_parent_child = Eigen::Isometry3d::Identity();
};

/// A fused point cloud (`sensor_msgs/PointCloud2`, fields x y z float32, label uint16, camera
/// uint8), in the frame `frame_id`.
struct LabelledCloud {
  double stamp = 0;
  std::string frame_id;
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint16_t> labels;
  std::vector<std::uint8_t> cameras;
};

/// The topic names armsight writes for a camera, as ROS camera drivers name them
/// (openni2_camera, realsense2_camera): /CAMERA/depth/image_raw, /CAMERA/depth/camera_info, and
/// the optical frame CAMERA_depth_optical_frame.
std::string DepthTopic(const std::string& camera);
std::string CameraInfoTopic(const std::string& camera);
std::string OpticalFrame(const std::string& camera);
/// The CameraInfo topic beside an image topic: the last name replaced by camera_info
/// ("/cam/depth/image_raw" -> "/cam/depth/camera_info").
std::string SiblingCameraInfoTopic(const std::string& image_topic);

/// The topics of the true joints and of the tracker's estimate.
inline constexpr const char* kJointStatesTopic = "/joint_states";
inline constexpr const char* kEstimateTopic = "/armsight/estimate/joint_states";
inline constexpr const char* kCloudTopic = "/armsight/cloud";
/// std_msgs/String, JSON: what wrote the bag ({"armsight": "run", "scenario": ..., "scored_joints":
/// [1, ...]}).
inline constexpr const char* kInfoTopic = "/armsight/info";

}  // namespace armsight::bags
