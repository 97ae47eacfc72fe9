#include "sources/bag_frame_source.hpp"

#include "bags/bag_reader.hpp"
#include "sources/camera_info.hpp"
#include "tracker/depth_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

namespace armsight::sources {
namespace {

/// The camera a depth topic stands for: its first name.
std::string CameraName(const std::string& topic) {
  std::string t = topic;
  while (!t.empty() && t.front() == '/') t.erase(0, 1);
  const size_t slash = t.find('/');
  return slash == std::string::npos ? t : t.substr(0, slash);
}

std::string FormatMs(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", s * 1e3);
  return b;
}

bool IsDepthEncoding(const std::string& e) { return e == "16UC1" || e == "32FC1"; }

struct BagCamera {
  std::string topic;
  std::vector<bags::ImageHeader> headers;
  std::vector<long> by_time;  ///< image ordinals sorted by stamp (stable: bag order for ties)
};

class BagFrameSource : public FrameSource {
 public:
  BagFrameSource(const std::string& path, const SourceOptions& o)
      : reader_(path), describe_("bag:" + path) {
    ChooseTopics(o);
    for (size_t i = 0; i < bag_cameras_.size(); ++i) AddCamera(i, o);
    Group(o);
    if (o.start_frame < 0 ||
        (o.start_frame > 0 && o.start_frame >= static_cast<long>(sets_.size()))) {
      throw std::runtime_error(describe_ + ": start frame " + std::to_string(o.start_frame) +
                               " is out of range 0.." +
                               std::to_string(static_cast<long>(sets_.size()) - 1));
    }
    next_ = static_cast<size_t>(o.start_frame);
    for (auto& c : cameras_) c.frames = static_cast<long>(sets_.size()) - o.start_frame;
  }

  std::string Describe() const override { return describe_; }
  const std::vector<SourceCamera>& Cameras() const override { return cameras_; }
  std::optional<double> PeekTime() const override {
    if (next_ >= sets_.size()) return std::nullopt;
    return sets_[next_].time;
  }
  bool Skip() override {
    if (next_ >= sets_.size()) return false;
    ++next_;
    return true;
  }
  std::vector<std::string> Notes() const override {
    std::vector<std::string> notes;
    if (cameras_.size() > 1) {
      notes.push_back(
          std::to_string(sets_.size()) + " frame sets around camera " + cameras_.front().name +
          "'s images, every other camera's nearest image within " + FormatMs(tolerance_) + " ms");
    }
    if (passed_over_ > 0) {
      notes.push_back(std::to_string(passed_over_) + " image(s) of " + cameras_.front().name +
                      " passed over: no image of every other camera within " +
                      FormatMs(tolerance_) + " ms");
    }
    return notes;
  }
  std::optional<FrameSet> Next() override {
    if (next_ >= sets_.size()) return std::nullopt;
    const Set& s = sets_[next_];
    FrameSet set;
    set.index = static_cast<long>(next_++);
    set.time = s.time;
    for (size_t i = 0; i < cameras_.size(); ++i) {
      const BagCamera& bc = bag_cameras_[i];
      const bags::DepthImage im = reader_.ReadDepth(bc.topic, s.image[i]);
      const CameraIntrinsics& K = cameras_[i].intrinsics;
      if (im.width != K.width || im.height != K.height) {
        throw std::runtime_error(describe_ + ": topic " + bc.topic + ", image " +
                                 std::to_string(s.image[i]) + ": " + std::to_string(im.width) +
                                 "x" + std::to_string(im.height) + " but its camera info says " +
                                 std::to_string(K.width) + "x" + std::to_string(K.height));
      }
      DepthFrame f;
      f.camera = cameras_[i].name;
      f.time = im.stamp;
      f.intrinsics = K;
      f.T_world_camera = cameras_[i].T_world_camera;
      if (im.encoding == bags::DepthEncoding::kMono16Mm) {
        f.depth.resize(im.mm.size());
        for (size_t k = 0; k < im.mm.size(); ++k) f.depth[k] = DepthSampleToMetres(im.mm[k], 1e-3);
      } else {
        f.depth = im.metres;
        for (float& d : f.depth) {
          if (!std::isfinite(d) || d < 0) d = 0;  // invalid (NaN, +-inf, a negative depth)
        }
      }
      set.frames.push_back(std::move(f));
    }
    return set;
  }

 private:
  struct Set {
    double time = 0;
    std::vector<long> image;  ///< per camera, the image ordinal on its topic
  };

  void ChooseTopics(const SourceOptions& o) {
    std::vector<std::string> topics = o.depth_topics;
    std::map<std::string, std::vector<bags::ImageHeader>> headers;  // read once per topic
    if (topics.empty()) {
      std::vector<std::string> other;
      for (const bags::TopicInfo& t : reader_.Topics()) {
        if (t.datatype != "sensor_msgs/Image" || t.messages == 0) continue;
        const std::vector<bags::ImageHeader>& h = headers[t.topic] = reader_.ImageHeaders(t.topic);
        if (IsDepthEncoding(h.front().encoding))
          topics.push_back(t.topic);
        else
          other.push_back(t.topic + " (" + h.front().encoding + ")");
      }
      if (topics.empty()) {
        std::string list;
        for (const auto& t : other) list += (list.empty() ? "" : ", ") + t;
        throw std::runtime_error(
            describe_ + ": no depth topic (no sensor_msgs/Image topic in 16UC1 or 32FC1" +
            (list.empty() ? std::string(")") : "; its image topics: " + list + ")"));
      }
      // Two topics of one camera (image_raw and image_rect_raw, say): the user chooses.
      std::map<std::string, std::vector<std::string>> by_name;
      for (const auto& t : topics) by_name[CameraName(t)].push_back(t);
      for (const auto& [name, list] : by_name) {
        if (list.size() < 2) continue;
        std::string l;
        for (const auto& t : list) l += (l.empty() ? "" : ", ") + t;
        throw std::runtime_error(describe_ + ": depth topics " + l + " are all camera '" + name +
                                 "': choose the ones to track with --depth-topic TOPIC");
      }
    }
    std::map<std::string, std::string> names;
    for (const auto& t : topics) {
      const bags::TopicInfo* info = reader_.Find(t);
      if (!info) throw std::runtime_error(describe_ + ": no topic " + t + AvailableImageTopics());
      if (info->datatype != "sensor_msgs/Image") {
        throw std::runtime_error(describe_ + ": topic " + t + " holds " + info->datatype +
                                 ", expected sensor_msgs/Image");
      }
      const std::string name = CameraName(t);
      if (name.empty()) throw std::runtime_error(describe_ + ": topic '" + t + "' names no camera");
      if (names.count(name)) {
        throw std::runtime_error(describe_ + ": depth topics " + names[name] + " and " + t +
                                 " are both camera '" + name + "'");
      }
      names[name] = t;
      BagCamera bc;
      bc.topic = t;
      const auto known = headers.find(t);
      bc.headers = known != headers.end() ? std::move(known->second) : reader_.ImageHeaders(t);
      if (bc.headers.empty())
        throw std::runtime_error(describe_ + ": topic " + t + " has no image");
      for (const auto& h : bc.headers) {
        if (!IsDepthEncoding(h.encoding)) {
          throw std::runtime_error(
              describe_ + ": topic " + t + ": depth encoding '" + h.encoding +
              "' cannot be read (expected 16UC1 in millimetres or 32FC1 in metres)");
        }
      }
      bc.by_time.resize(bc.headers.size());
      for (size_t k = 0; k < bc.headers.size(); ++k) bc.by_time[k] = static_cast<long>(k);
      std::stable_sort(bc.by_time.begin(), bc.by_time.end(), [&h = bc.headers](long a, long b) {
        return h[static_cast<size_t>(a)].stamp < h[static_cast<size_t>(b)].stamp;
      });
      bag_cameras_.push_back(std::move(bc));
    }
  }

  std::string AvailableImageTopics() const {
    std::string l;
    for (const bags::TopicInfo& t : reader_.Topics()) {
      if (t.datatype == "sensor_msgs/Image") l += (l.empty() ? "" : ", ") + t.topic;
    }
    return l.empty() ? " (it has no sensor_msgs/Image topic)" : " (its image topics: " + l + ")";
  }

  void AddCamera(size_t i, const SourceOptions& o) {
    const BagCamera& bc = bag_cameras_[i];
    SourceCamera c;
    c.name = CameraName(bc.topic);
    const std::string info_topic = bags::SiblingCameraInfoTopic(bc.topic);
    const bags::ImageHeader& first = bc.headers.front();
    if (const auto it = o.camera_info.find(c.name); it != o.camera_info.end()) {
      c.intrinsics = ReadCameraInfo(it->second);
    } else if (const auto K = reader_.FirstCameraInfo(info_topic)) {
      c.intrinsics = *K;
    } else {
      throw std::runtime_error(describe_ + ": depth topic " + bc.topic +
                               " has no CameraInfo (no sensor_msgs/CameraInfo on " + info_topic +
                               "); give its intrinsics with --camera-info " + c.name + "=FILE");
    }
    if (c.intrinsics.width != first.width || c.intrinsics.height != first.height) {
      throw std::runtime_error(describe_ + ": topic " + bc.topic + ": images are " +
                               std::to_string(first.width) + "x" + std::to_string(first.height) +
                               " but the camera info says " + std::to_string(c.intrinsics.width) +
                               "x" + std::to_string(c.intrinsics.height));
    }
    if (bc.headers.size() > 1) {
      std::vector<double> dt;
      for (size_t k = 1; k < bc.by_time.size(); ++k) {
        dt.push_back(bc.headers[static_cast<size_t>(bc.by_time[k])].stamp -
                     bc.headers[static_cast<size_t>(bc.by_time[k - 1])].stamp);
      }
      std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
      const double median = dt[dt.size() / 2];
      c.rate_hz = median > 0 ? 1.0 / median : 0;
    }
    if (!first.frame_id.empty()) {
      if (transforms_.empty()) transforms_ = reader_.Transforms("/tf_static");
      if (const auto T = bags::ChainTransforms(transforms_, o.world_frame, first.frame_id)) {
        c.has_extrinsics = true;
        c.T_world_camera = *T;
      }
    }
    cameras_.push_back(c);
  }

  void Group(const SourceOptions& o) {
    const BagCamera& ref = bag_cameras_.front();
    double tol = o.sync_tolerance_s;
    if (!(tol > 0)) tol = cameras_.front().rate_hz > 0 ? 0.5 / cameras_.front().rate_hz : 0;
    tolerance_ = tol;
    std::vector<size_t> next(bag_cameras_.size(),
                             0);  // per camera: the first by_time position still free
    for (long r : ref.by_time) {
      Set s;
      s.time = ref.headers[static_cast<size_t>(r)].stamp;
      s.image.push_back(r);
      bool complete = true;
      for (size_t i = 1; i < bag_cameras_.size() && complete; ++i) {
        const BagCamera& c = bag_cameras_[i];
        // The nearest free image in time: the stamps from next[i] on are sorted.
        size_t best = c.by_time.size();
        double best_dt = std::numeric_limits<double>::infinity();
        for (size_t k = next[i]; k < c.by_time.size(); ++k) {
          const double dt = c.headers[static_cast<size_t>(c.by_time[k])].stamp - s.time;
          if (std::abs(dt) < best_dt) best_dt = std::abs(dt), best = k;
          if (dt > 0) break;  // later ones are farther
        }
        if (best == c.by_time.size() || best_dt > tol + 1e-9) {
          complete = false;
          break;
        }
        s.image.push_back(c.by_time[best]);
        next[i] = best + 1;
      }
      if (complete)
        sets_.push_back(std::move(s));
      else
        ++passed_over_;
    }
    if (sets_.empty()) {
      throw std::runtime_error(describe_ + ": no frame set: no image of " + cameras_.front().name +
                               " has an image of every other camera within " + FormatMs(tol) +
                               " ms (--sync-tolerance)");
    }
  }

  bags::BagReader reader_;
  std::string describe_;
  std::vector<BagCamera> bag_cameras_;
  std::vector<SourceCamera> cameras_;
  std::vector<bags::FrameTransform> transforms_;
  std::vector<Set> sets_;
  size_t next_ = 0;
  long passed_over_ = 0;
  double tolerance_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> OpenBagSource(const std::string& path, const SourceOptions& options) {
  return std::make_unique<BagFrameSource>(path, options);
}

}  // namespace armsight::sources
