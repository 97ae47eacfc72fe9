#pragma once
/// @file Reading a ROS 1 bag with Debian's librosbag_storage: the topics, depth images one at a
/// time, camera infos, joint states and static transforms (bags/bag_types.hpp). What the `bag:`
/// frame source (sources/bag_frame_source.hpp) and `armsight track`'s scoring against a bag's
/// /joint_states are built on.
///
/// Errors are std::runtime_error naming the bag and, where there is one, the topic: a file that
/// is not a bag, a truncated or unindexed bag (rosbag reindex repairs those), a message of
/// another type than expected, an image encoding other than 16UC1 / 32FC1, an image whose data
/// is shorter than its size says.

#include "bags/bag_types.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace armsight::bags {

struct TopicInfo {
  std::string topic;
  std::string datatype;  ///< "sensor_msgs/Image", ...
  long messages = 0;
};

/// What one Image message says of itself without its pixels.
struct ImageHeader {
  double stamp = 0;
  std::string frame_id;
  std::string encoding;  ///< as in the bag ("16UC1", "32FC1", "rgb8", ...)
  int width = 0, height = 0;
};

class BagReader {
 public:
  explicit BagReader(const std::string& path);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  const std::string& path() const { return path_; }
  /// Every topic, sorted by name.
  const std::vector<TopicInfo>& Topics() const { return topics_; }
  /// nullptr when the bag has no such topic.
  const TopicInfo* Find(const std::string& topic) const;

  /// The headers of every sensor_msgs/Image on `topic`, in bag order.
  std::vector<ImageHeader> ImageHeaders(const std::string& topic) const;
  /// The `index`-th image of `topic` (bag order), converted to packed rows. Reading the images
  /// of a topic in increasing order is one pass over the bag. Throws for an encoding other than
  /// 16UC1 / 32FC1 (naming it and the topic), an index past the end, or short data.
  DepthImage ReadDepth(const std::string& topic, long index);
  /// The first sensor_msgs/CameraInfo on `topic` as intrinsics (K; plumb_bob or no distortion);
  /// nullopt when the topic is not in the bag or empty.
  std::optional<CameraIntrinsics> FirstCameraInfo(const std::string& topic) const;
  /// Every sensor_msgs/JointState on `topic`, in bag order.
  std::vector<JointStateSample> JointStates(const std::string& topic) const;
  /// Every transform of every tf2_msgs/TFMessage on `topic` (/tf_static).
  std::vector<FrameTransform> Transforms(const std::string& topic) const;
  /// Every std_msgs/String on `topic`, in bag order (none when the bag lacks it).
  std::vector<std::string> Strings(const std::string& topic) const;

 private:
  struct Impl;
  std::string path_;
  std::vector<TopicInfo> topics_;
  std::unique_ptr<Impl> impl_;
};

/// T_root_frame by chaining `transforms` from `frame` up to `root` (each child has one parent);
/// nullopt when `frame` does not lead to `root`.
std::optional<Eigen::Isometry3d> ChainTransforms(const std::vector<FrameTransform>& transforms,
                                                 const std::string& root, const std::string& frame);

}  // namespace armsight::bags
