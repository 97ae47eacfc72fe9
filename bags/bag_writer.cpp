#include "bags/bag_writer.hpp"

#include "bags/ros_time.hpp"

#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/PointField.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstring>

namespace armsight::bags {

using detail::RecordTime;
using detail::ToRosTime;

struct BagWriter::Impl {
  rosbag::Bag bag;
  bool open = false;
};

std::uint16_t DepthToMillimetres(float depth_m) {
  const double mm = std::isfinite(depth_m) && depth_m > 0
                        ? std::round(static_cast<double>(depth_m) * 1000.0)
                        : 0.0;
  return mm > 65535 ? 0 : static_cast<std::uint16_t>(mm);
}

BagWriter::BagWriter(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  try {
    impl_->bag.open(path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot write bag " + path + ": " + e.what());
  }
  impl_->open = true;
}

BagWriter::~BagWriter() {
  if (!impl_->open) return;
  try {
    impl_->bag.close();
  } catch (...) {  // a destructor must not throw; Close() reports
  }
}

void BagWriter::Close() {
  if (!impl_->open) return;
  impl_->open = false;
  try {
    impl_->bag.close();
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot write bag " + path_ + ": " + e.what());
  }
}

namespace {

template <class Msg>
void Write(rosbag::Bag& bag, const std::string& path, const std::string& topic,
           const ros::Time& stamp, const Msg& m) {
  try {
    bag.write(topic, RecordTime(stamp), m);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot write bag " + path + " (topic " + topic + "): " + e.what());
  }
}

}  // namespace

void BagWriter::WriteDepth(const std::string& camera, double t, const CameraIntrinsics& K,
                           const std::vector<float>& depth_m, DepthEncoding encoding) {
  const size_t n = static_cast<size_t>(K.width) * static_cast<size_t>(K.height);
  if (depth_m.size() != n) {
    throw std::invalid_argument("bag " + path_ + ": camera '" + camera +
                                "': " + std::to_string(depth_m.size()) + " depth samples for a " +
                                std::to_string(K.width) + "x" + std::to_string(K.height) +
                                " image");
  }
  const ros::Time stamp = ToRosTime(t);
  sensor_msgs::Image im;
  im.header.stamp = stamp;
  im.header.frame_id = OpticalFrame(camera);
  im.width = static_cast<std::uint32_t>(K.width);
  im.height = static_cast<std::uint32_t>(K.height);
  im.encoding = EncodingName(encoding);
  im.is_bigendian = 0;
  if (encoding == DepthEncoding::kMono16Mm) {
    im.step = im.width * 2;
    im.data.resize(n * 2);
    for (size_t i = 0; i < n; ++i) {
      const std::uint16_t mm = DepthToMillimetres(depth_m[i]);
      im.data[2 * i] = static_cast<std::uint8_t>(mm & 0xff);  // little-endian
      im.data[2 * i + 1] = static_cast<std::uint8_t>(mm >> 8);
    }
  } else {
    static_assert(sizeof(float) == 4, "32FC1 needs 4-byte floats");
    im.step = im.width * 4;
    im.data.resize(n * 4);
    std::memcpy(im.data.data(), depth_m.data(), n * 4);  // x86 and ARM: little-endian
  }
  Write(impl_->bag, path_, DepthTopic(camera), stamp, im);

  // sensor_msgs/CameraInfo: K row-major, P = [K | 0] (no stereo baseline), R = I.
  sensor_msgs::CameraInfo ci;
  ci.header = im.header;
  ci.width = im.width;
  ci.height = im.height;
  ci.distortion_model = "plumb_bob";
  ci.D = {K.distortion.k1, K.distortion.k2, K.distortion.p1, K.distortion.p2, K.distortion.k3};
  ci.K = {K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1};
  ci.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  ci.P = {K.fx, 0, K.cx, 0, 0, K.fy, K.cy, 0, 0, 0, 1, 0};
  Write(impl_->bag, path_, CameraInfoTopic(camera), stamp, ci);
}

void BagWriter::WriteJointState(const std::string& topic, double t,
                                const std::vector<std::string>& names, const Eigen::VectorXd& q) {
  if (static_cast<size_t>(q.size()) != names.size()) {
    throw std::invalid_argument("bag " + path_ + ": topic " + topic + ": " +
                                std::to_string(q.size()) + " positions for " +
                                std::to_string(names.size()) + " joint names");
  }
  sensor_msgs::JointState js;
  js.header.stamp = ToRosTime(t);
  js.name = names;
  js.position.assign(q.data(), q.data() + q.size());
  Write(impl_->bag, path_, topic, js.header.stamp, js);
}

void BagWriter::WriteStaticTransforms(double t, const std::vector<FrameTransform>& transforms) {
  tf2_msgs::TFMessage m;
  const ros::Time stamp = ToRosTime(t);
  for (const FrameTransform& f : transforms) {
    geometry_msgs::TransformStamped ts;
    ts.header.stamp = stamp;
    ts.header.frame_id = f.parent;
    ts.child_frame_id = f.child;
    const Eigen::Vector3d p = f.T_parent_child.translation();
    const Eigen::Quaterniond q(f.T_parent_child.linear());
    ts.transform.translation.x = p.x();
    ts.transform.translation.y = p.y();
    ts.transform.translation.z = p.z();
    ts.transform.rotation.x = q.x();
    ts.transform.rotation.y = q.y();
    ts.transform.rotation.z = q.z();
    ts.transform.rotation.w = q.w();
    m.transforms.push_back(ts);
  }
  Write(impl_->bag, path_, "/tf_static", stamp, m);
}

void BagWriter::WriteCloud(const std::string& topic, const LabelledCloud& c) {
  if (c.labels.size() != c.points.size() || c.cameras.size() != c.points.size()) {
    throw std::invalid_argument("bag " + path_ + ": topic " + topic +
                                ": points, labels and cameras differ in number");
  }
  sensor_msgs::PointCloud2 m;
  m.header.stamp = ToRosTime(c.stamp);
  m.header.frame_id = c.frame_id;
  m.height = 1;
  m.width = static_cast<std::uint32_t>(c.points.size());
  const auto field = [](const char* name, std::uint32_t offset, std::uint8_t type) {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    return f;
  };
  m.fields = {field("x", 0, sensor_msgs::PointField::FLOAT32),
              field("y", 4, sensor_msgs::PointField::FLOAT32),
              field("z", 8, sensor_msgs::PointField::FLOAT32),
              field("label", 12, sensor_msgs::PointField::UINT16),
              field("camera", 14, sensor_msgs::PointField::UINT8)};
  m.is_bigendian = false;
  m.point_step = 16;
  m.row_step = m.point_step * m.width;
  m.is_dense = true;
  m.data.assign(static_cast<size_t>(m.row_step), 0);
  for (size_t i = 0; i < c.points.size(); ++i) {
    std::uint8_t* p = m.data.data() + i * 16;
    std::memcpy(p, c.points[i].data(), 12);
    std::memcpy(p + 12, &c.labels[i], 2);
    p[14] = c.cameras[i];
  }
  Write(impl_->bag, path_, topic, m.header.stamp, m);
}

void BagWriter::WriteString(const std::string& topic, double t, const std::string& text) {
  std_msgs::String m;
  m.data = text;
  Write(impl_->bag, path_, topic, ToRosTime(t), m);
}

}  // namespace armsight::bags
