#include "sources/dir_frame_source.hpp"

#include "sources/camera_info.hpp"
#include "sources/depth_png.hpp"
#include "sources/tum_rgbd_source.hpp"

#include "config/range.hpp"
#include "config/yaml_reader.hpp"

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace armsight::sources {
namespace fs = std::filesystem;

namespace {

std::string FrameFile(const fs::path& dir, long k) {
  char name[40];
  std::snprintf(name, sizeof name, "depth_%06ld.png", k);
  return (dir / name).string();
}

class DirFrameSource : public FrameSource {
 public:
  DirFrameSource(const std::string& path, const SourceOptions& options)
      : root_(path), camera_info_(options.camera_info), next_(options.start_frame) {
    if (!fs::is_directory(root_)) throw std::runtime_error("dir:" + path + ": no such folder");
    if (fs::exists(root_ / "cameras.yaml")) {
      ReadRig(root_ / "cameras.yaml");
    } else if (fs::exists(root_ / "camera_info.yaml")) {
      AddCamera(root_, root_.filename().string());
    } else {
      std::vector<fs::path> dirs;
      for (const auto& e : fs::directory_iterator(root_)) {
        if (e.is_directory() && fs::exists(e.path() / "camera_info.yaml")) dirs.push_back(e.path());
      }
      std::sort(dirs.begin(), dirs.end());
      for (const auto& d : dirs) AddCamera(d, d.filename().string());
    }
    if (cameras_.empty()) {
      throw std::runtime_error(
          "dir:" + path +
          ": no camera (expected cameras.yaml or sub-folders holding camera_info.yaml)");
    }
    frames_ = -1;
    for (const auto& d : dirs_) {
      long n = 0;
      while (fs::exists(FrameFile(d, n))) ++n;
      frames_ = frames_ < 0 ? n : std::min(frames_, n);
    }
    if (frames_ == 0)
      throw std::runtime_error("dir:" + path + ": no depth_000000.png in " +
                               dirs_.front().string());
    if (options.start_frame < 0 || options.start_frame >= frames_) {
      throw std::runtime_error("dir:" + path + ": start frame " +
                               std::to_string(options.start_frame) + " is out of range 0.." +
                               std::to_string(frames_ - 1));
    }
    for (auto& c : cameras_) c.frames = frames_ - options.start_frame;
  }

  std::string Describe() const override { return "dir:" + root_.string(); }
  const std::vector<SourceCamera>& Cameras() const override { return cameras_; }

  std::optional<double> PeekTime() const override {
    if (next_ >= frames_) return std::nullopt;
    return Time(0, next_);
  }
  bool Skip() override {
    if (next_ >= frames_) return false;
    ++next_;
    return true;
  }
  std::optional<FrameSet> Next() override {
    if (next_ >= frames_) return std::nullopt;
    const long k = next_++;
    FrameSet set;
    set.index = k;
    set.time = Time(0, k);
    for (size_t i = 0; i < cameras_.size(); ++i) {
      DepthFrame f;
      f.camera = cameras_[i].name;
      f.intrinsics = cameras_[i].intrinsics;
      f.T_world_camera = cameras_[i].T_world_camera;
      f.time = Time(i, k);
      f.depth = ReadDepthPngMm(FrameFile(dirs_[i], k), f.intrinsics.width, f.intrinsics.height);
      set.frames.push_back(std::move(f));
    }
    return set;
  }

 private:
  double Time(size_t camera, long k) const {
    const auto& t = times_[camera];
    if (static_cast<size_t>(k) < t.size()) return t[k];
    const double rate = cameras_[camera].rate_hz > 0 ? cameras_[camera].rate_hz : 30.0;
    return k / rate;
  }

  void ReadRig(const fs::path& file) {
    // The config layer's reader: malformed YAML and duplicate keys with their line; values as
    // every armsight config reports them ("cameras[0].rate_hz: expected > 0, got -5").
    const YAML::Node root = config::YamlReader::LoadFile(file.string());
    const config::YamlReader reader(file.string());
    const YAML::Node cams = root.IsMap() ? root["cameras"] : YAML::Node();
    if (!cams || !cams.IsSequence())
      throw std::runtime_error(file.string() + ": expected a 'cameras' list");
    for (size_t i = 0; i < cams.size(); ++i) {
      const YAML::Node c = cams[i];
      const std::string key = "cameras[" + std::to_string(i) + "]";
      const std::string at = file.string() + ":" + std::to_string(c.Mark().line + 1) + ": ";
      if (!c.IsMap())
        throw std::runtime_error(at + "expected a camera (name, rate_hz, T_world_camera)");
      const std::string name = c["name"] && c["name"].IsScalar() ? c["name"].Scalar() : "";
      if (name.empty()) throw std::runtime_error(at + "camera without a name");
      // The name is a sub-folder of the render: never a path that leaves it.
      if (name == "." || name == ".." || name.find('/') != std::string::npos) {
        throw std::runtime_error(at + "camera name '" + name + "' is not a folder name");
      }
      AddCamera(root_ / name, name);
      SourceCamera& sc = cameras_.back();
      if (c["rate_hz"])
        sc.rate_hz = reader.NumberAt(c["rate_hz"], key + ".rate_hz", config::Range::Above(0));
      if (const YAML::Node T = c["T_world_camera"]) {
        const std::string tk = key + ".T_world_camera";
        if (!T.IsMap()) reader.Fail(T, tk, "expected a map (xyz, quaternion_wxyz)");
        const Eigen::VectorXd p = reader.VectorAt(reader.Required(T, "xyz", tk), tk + ".xyz", 3);
        const Eigen::VectorXd q =
            reader.VectorAt(reader.Required(T, "quaternion_wxyz", tk), tk + ".quaternion_wxyz", 4);
        if (!(q.norm() > 1e-9))
          reader.Fail(T["quaternion_wxyz"], tk + ".quaternion_wxyz",
                      "expected a non-zero quaternion, got 0");
        sc.T_world_camera = Eigen::Isometry3d::Identity();
        sc.T_world_camera.translation() = p;
        sc.T_world_camera.linear() =
            Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
        sc.has_extrinsics = true;
      }
    }
  }

  void AddCamera(const fs::path& dir, const std::string& name) {
    if (!fs::is_directory(dir))
      throw std::runtime_error("dir:" + root_.string() + ": no folder for camera '" + name + "' (" +
                               dir.string() + ")");
    SourceCamera c;
    c.name = name;
    c.intrinsics = ReadCameraInfo((dir / "camera_info.yaml").string());
    if (const auto other = camera_info_.find(name); other != camera_info_.end()) {  // --camera-info
      const CameraIntrinsics K = ReadCameraInfo(other->second);
      if (K.width != c.intrinsics.width || K.height != c.intrinsics.height) {
        throw std::runtime_error(
            "dir:" + root_.string() + ": camera '" + name + "': " + other->second + " is for " +
            std::to_string(K.width) + "x" + std::to_string(K.height) + ", the recording is " +
            std::to_string(c.intrinsics.width) + "x" + std::to_string(c.intrinsics.height));
      }
      c.intrinsics = K;
    }
    cameras_.push_back(c);
    dirs_.push_back(dir);
    std::vector<double> t;
    std::ifstream f(dir / "timestamps.csv");
    std::string line;
    if (f && std::getline(f, line)) {  // header "frame,t"
      long k = 0;
      while (std::getline(f, line)) {
        std::istringstream s(line);
        long idx = 0;
        char comma = 0;
        double ti = 0;
        if (!(s >> idx >> comma >> ti) || comma != ',' || idx != k) {
          throw std::runtime_error((dir / "timestamps.csv").string() + ":" + std::to_string(k + 2) +
                                   ": expected 'frame,t' for frame " + std::to_string(k));
        }
        t.push_back(ti);
        ++k;
      }
    }
    times_.push_back(std::move(t));
  }

  fs::path root_;
  std::map<std::string, std::string> camera_info_;
  std::vector<SourceCamera> cameras_;
  std::vector<fs::path> dirs_;
  std::vector<std::vector<double>> times_;
  long frames_ = 0, next_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> OpenDirSource(const std::string& path, const SourceOptions& options) {
  if (IsTumRgbdFolder(path)) return OpenTumRgbdSource(path, options);
  return std::make_unique<DirFrameSource>(path, options);
}

}  // namespace armsight::sources
