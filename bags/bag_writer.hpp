#pragma once
/// @file Writing a ROS 1 bag (format 2.0, uncompressed) with Debian's librosbag_storage: what
/// `armsight render --bag` and `armsight run --bag` export, so that rviz, Foxglove, rosbag and
/// python3-rosbag open a simulation. Message types: bags/bag_types.hpp.

#include "bags/bag_types.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace armsight::bags {

class BagWriter {
 public:
  /// Creates (replaces) `path`. Throws std::runtime_error naming the file when it cannot.
  explicit BagWriter(const std::string& path);
  ~BagWriter();  ///< closes the bag (writes its index) if Close() was not called
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  /// One camera frame: `depth_m` (metres, width x height, 0 or NaN = invalid) as a
  /// sensor_msgs/Image on DepthTopic(camera) in `encoding` (16UC1: rounded to whole millimetres,
  /// beyond 65.535 m invalid, as the render's PNGs), and the intrinsics as a
  /// sensor_msgs/CameraInfo on CameraInfoTopic(camera), both stamped `t`, frame OpticalFrame().
  void WriteDepth(const std::string& camera, double t, const CameraIntrinsics& K,
                  const std::vector<float>& depth_m, DepthEncoding encoding);
  /// A sensor_msgs/JointState on `topic` (positions only).
  void WriteJointState(const std::string& topic, double t, const std::vector<std::string>& names,
                       const Eigen::VectorXd& q);
  /// One tf2_msgs/TFMessage on /tf_static holding every transform, stamped `t`.
  void WriteStaticTransforms(double t, const std::vector<FrameTransform>& transforms);
  void WriteCloud(const std::string& topic, const LabelledCloud& cloud);
  /// A std_msgs/String on `topic`.
  void WriteString(const std::string& topic, double t, const std::string& text);
  /// Writes the index and closes; throws std::runtime_error naming the file on failure.
  void Close();
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
};

/// The whole millimetres of a depth in metres as 16-bit depth images and PNGs hold it: rounded,
/// 0 for invalid (not > 0, not finite) and for more than 65535 mm.
std::uint16_t DepthToMillimetres(float depth_m);

}  // namespace armsight::bags
