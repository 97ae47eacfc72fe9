#include "bags/bag_reader.hpp"

#include "bags/bag_structure.hpp"
#include "bags/ros_time.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

namespace armsight::bags {

using detail::ToSeconds;

namespace {

/// One pass over one topic, remembered so that reading its messages in order stays one pass.
struct Cursor {
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  long index = 0;  ///< the ordinal of *it
};

}  // namespace

struct BagReader::Impl {
  rosbag::Bag bag;
  std::map<std::string, Cursor> cursors;
};

BagReader::BagReader(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error("bag " + path + ": no such file");
  CheckBagStructure(
      path);  // rosbag trusts the file's offsets: a corrupt one would make it read out of bounds
  try {
    impl_->bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagUnindexedException&) {
    throw std::runtime_error(
        "bag " + path + ": truncated or not closed (it has no index; `rosbag reindex` repairs it)");
  } catch (const ros::Exception& e) {
    // A recording cut short loses its index at the end (`rosbag reindex` rebuilds it from the
    // chunks that are whole); anything else is not a ROS 1 bag.
    throw std::runtime_error(
        "bag " + path + ": truncated, corrupt or not a ROS 1 bag (" + e.what() +
        "); a recording that was cut short may be repaired with `rosbag reindex`");
  }
  try {
    rosbag::View all(impl_->bag);
    std::map<std::string, TopicInfo> topics;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      TopicInfo& t = topics[c->topic];
      t.topic = c->topic;
      t.datatype = c->datatype;
    }
    for (auto& [name, t] : topics)
      t.messages = static_cast<long>(rosbag::View(impl_->bag, rosbag::TopicQuery(name)).size());
    for (auto& [name, t] : topics) topics_.push_back(t);
  } catch (const ros::Exception& e) {
    throw std::runtime_error("bag " + path + ": cannot read its index: " + e.what());
  }
}

BagReader::~BagReader() = default;

const TopicInfo* BagReader::Find(const std::string& topic) const {
  for (const TopicInfo& t : topics_) {
    if (t.topic == topic) return &t;
  }
  return nullptr;
}

namespace {

/// Calls f(message) for every message of `topic` of type Msg; throws naming the topic when one
/// is of another type.
template <class Msg, class F>
void ForEach(rosbag::Bag& bag, const std::string& path, const std::string& topic, const char* type,
             F&& f) {
  try {
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
      const boost::shared_ptr<Msg> msg = m.instantiate<Msg>();
      if (!msg) {
        throw std::runtime_error("bag " + path + ": topic " + topic + " holds " + m.getDataType() +
                                 ", expected " + type);
      }
      f(*msg);
    }
  } catch (
      const ros::Exception& e) {  // rosbag's and the messages' deserialisation (a buffer overrun)
    throw std::runtime_error("bag " + path + ": topic " + topic +
                             ": cannot read it (truncated or corrupt?): " + e.what());
  }
}

}  // namespace

std::vector<ImageHeader> BagReader::ImageHeaders(const std::string& topic) const {
  std::vector<ImageHeader> out;
  ForEach<sensor_msgs::Image>(
      impl_->bag, path_, topic, "sensor_msgs/Image", [&](const sensor_msgs::Image& im) {
        out.push_back({ToSeconds(im.header.stamp), im.header.frame_id, im.encoding,
                       static_cast<int>(im.width), static_cast<int>(im.height)});
      });
  return out;
}

namespace {

DepthImage Convert(const sensor_msgs::Image& im, const std::string& where) {
  DepthImage d;
  d.stamp = ToSeconds(im.header.stamp);
  d.frame_id = im.header.frame_id;
  d.width = static_cast<int>(im.width);
  d.height = static_cast<int>(im.height);
  size_t bytes = 0;
  if (im.encoding == "16UC1") {
    d.encoding = DepthEncoding::kMono16Mm;
    bytes = 2;
  } else if (im.encoding == "32FC1") {
    d.encoding = DepthEncoding::kFloat32M;
    bytes = 4;
  } else {
    throw std::runtime_error(where + ": depth encoding '" + im.encoding +
                             "' cannot be read (expected 16UC1 in millimetres or 32FC1 in metres)");
  }
  const size_t w = im.width, h = im.height;
  if (w == 0 || h == 0 || w > static_cast<size_t>(kMaxImageSide) ||
      h > static_cast<size_t>(kMaxImageSide)) {
    throw std::runtime_error(where + ": image size " + std::to_string(w) + "x" + std::to_string(h) +
                             " (expected 1.." + std::to_string(kMaxImageSide) + " each way)");
  }
  if (im.step < w * bytes || im.data.size() < static_cast<size_t>(im.step) * (h - 1) + w * bytes) {
    throw std::runtime_error(where + ": " + std::to_string(im.data.size()) +
                             " bytes of data (step " + std::to_string(im.step) + ") for a " +
                             std::to_string(w) + "x" + std::to_string(h) + " " + im.encoding +
                             " image");
  }
  const bool swap = im.is_bigendian != 0;
  if (bytes == 2)
    d.mm.resize(w * h);
  else
    d.metres.resize(w * h);
  for (size_t v = 0; v < h; ++v) {
    const std::uint8_t* row = im.data.data() + v * im.step;
    for (size_t u = 0; u < w; ++u) {
      std::uint8_t b[4];
      std::memcpy(b, row + u * bytes, bytes);
      if (swap) std::reverse(b, b + bytes);
      if (bytes == 2)
        std::memcpy(&d.mm[v * w + u], b, 2);
      else
        std::memcpy(&d.metres[v * w + u], b, 4);
    }
  }
  return d;
}

}  // namespace

DepthImage BagReader::ReadDepth(const std::string& topic, long index) {
  const std::string where =
      "bag " + path_ + ": topic " + topic + ", image " + std::to_string(index);
  try {
    Cursor& c = impl_->cursors[topic];
    if (!c.view || index < c.index) {  // first use, or going back: a new pass
      c.view = std::make_unique<rosbag::View>(impl_->bag, rosbag::TopicQuery(topic));
      c.it = c.view->begin();
      c.index = 0;
    }
    while (c.it != c.view->end() && c.index < index) ++c.it, ++c.index;
    if (c.it == c.view->end()) throw std::runtime_error(where + ": past the topic's last image");
    const boost::shared_ptr<sensor_msgs::Image> im = c.it->instantiate<sensor_msgs::Image>();
    if (!im)
      throw std::runtime_error(where + ": holds " + c.it->getDataType() +
                               ", expected sensor_msgs/Image");
    return Convert(*im, where);
  } catch (const ros::Exception& e) {
    throw std::runtime_error(where + ": cannot read it (truncated or corrupt?): " + e.what());
  }
}

std::optional<CameraIntrinsics> BagReader::FirstCameraInfo(const std::string& topic) const {
  if (!Find(topic)) return std::nullopt;
  std::optional<CameraIntrinsics> out;
  try {
    rosbag::View view(impl_->bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
      const boost::shared_ptr<sensor_msgs::CameraInfo> ci =
          m.instantiate<sensor_msgs::CameraInfo>();
      if (!ci)
        throw std::runtime_error("bag " + path_ + ": topic " + topic + " holds " + m.getDataType() +
                                 ", expected sensor_msgs/CameraInfo");
      CameraIntrinsics K;
      K.width = static_cast<int>(ci->width);
      K.height = static_cast<int>(ci->height);
      K.fx = ci->K[0];
      K.cx = ci->K[2];
      K.fy = ci->K[4];
      K.cy = ci->K[5];
      const std::string& model = ci->distortion_model;
      const std::vector<double>& D = ci->D;
      if (model == "plumb_bob" || model == "rational_polynomial") {
        // rational_polynomial's k4..k6 are not modelled; a real driver's are 0 or small.
        double* k[] = {&K.distortion.k1, &K.distortion.k2, &K.distortion.p1, &K.distortion.p2,
                       &K.distortion.k3};
        for (size_t i = 0; i < D.size() && i < 5; ++i) *k[i] = D[i];
      } else if (!model.empty() &&
                 std::any_of(D.begin(), D.end(), [](double v) { return v != 0; })) {
        throw std::runtime_error("bag " + path_ + ": topic " + topic + ": distortion model '" +
                                 model + "' is not supported (expected plumb_bob)");
      }
      try {
        K.ValidateOrThrow();
      } catch (const std::exception& e) {
        throw std::runtime_error("bag " + path_ + ": topic " + topic + ": " + e.what());
      }
      out = K;
      break;
    }
  } catch (const ros::Exception& e) {
    throw std::runtime_error("bag " + path_ + ": topic " + topic +
                             ": cannot read it (truncated or corrupt?): " + e.what());
  }
  return out;
}

std::vector<JointStateSample> BagReader::JointStates(const std::string& topic) const {
  std::vector<JointStateSample> out;
  ForEach<sensor_msgs::JointState>(
      impl_->bag, path_, topic, "sensor_msgs/JointState", [&](const sensor_msgs::JointState& js) {
        if (js.position.size() != js.name.size()) {
          throw std::runtime_error("bag " + path_ + ": topic " + topic + ": a message with " +
                                   std::to_string(js.name.size()) + " names and " +
                                   std::to_string(js.position.size()) + " positions");
        }
        out.push_back({ToSeconds(js.header.stamp), js.name, js.position});
      });
  return out;
}

std::vector<FrameTransform> BagReader::Transforms(const std::string& topic) const {
  std::vector<FrameTransform> out;
  if (!Find(topic)) return out;
  ForEach<tf2_msgs::TFMessage>(
      impl_->bag, path_, topic, "tf2_msgs/TFMessage", [&](const tf2_msgs::TFMessage& m) {
        for (const auto& ts : m.transforms) {
          FrameTransform f;
          f.parent = ts.header.frame_id;
          f.child = ts.child_frame_id;
          // tf frame ids may carry a leading '/' (tf1 style); the image's frame_id may not.
          if (!f.parent.empty() && f.parent[0] == '/') f.parent.erase(0, 1);
          if (!f.child.empty() && f.child[0] == '/') f.child.erase(0, 1);
          const auto& r = ts.transform.rotation;
          const auto& p = ts.transform.translation;
          f.T_parent_child.linear() =
              Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
          f.T_parent_child.translation() = Eigen::Vector3d(p.x, p.y, p.z);
          out.push_back(f);
        }
      });
  return out;
}

std::vector<std::string> BagReader::Strings(const std::string& topic) const {
  std::vector<std::string> out;
  if (!Find(topic)) return out;
  ForEach<std_msgs::String>(impl_->bag, path_, topic, "std_msgs/String",
                            [&](const std_msgs::String& m) { out.push_back(m.data); });
  return out;
}

std::optional<Eigen::Isometry3d> ChainTransforms(const std::vector<FrameTransform>& transforms,
                                                 const std::string& root,
                                                 const std::string& frame) {
  const auto strip = [](std::string s) { return !s.empty() && s[0] == '/' ? s.substr(1) : s; };
  std::map<std::string, const FrameTransform*> parent_of;
  for (const FrameTransform& t : transforms)
    parent_of[t.child] = &t;                            // a later one replaces an earlier
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // T_current_frame
  std::string current = strip(frame);
  std::set<std::string> seen;
  while (current != strip(root)) {
    if (!seen.insert(current).second) return std::nullopt;  // a cycle
    const auto it = parent_of.find(current);
    if (it == parent_of.end()) return std::nullopt;
    T = it->second->T_parent_child * T;
    current = it->second->parent;
  }
  return T;
}

}  // namespace armsight::bags
