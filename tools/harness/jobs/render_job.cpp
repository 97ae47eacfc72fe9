#include "harness/jobs/render_job.hpp"

#include "harness/outputs/output_dir.hpp"
#include "harness/outputs/camera_frame_files.hpp"
#include "harness/pipeline/sim_frames.hpp"
#include "robots/kinematics.hpp"
#include "sim/cameras/camera_capture.hpp"
#include "sim/render/scene_builder.hpp"
#include "sim/physics/world_playback.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <map>
#include <tuple>
#include <iomanip>
#include <sstream>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

std::string Frame(const std::string& stem, int f, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%s_%06d.%s", stem.c_str(), f, ext);
  return buf;
}

void WriteRigYaml(const fs::path& path, const std::vector<sim::CameraConfig>& cameras) {
  std::ofstream f(path);
  f << std::setprecision(17)
    << "# The rig as rendered: intrinsics and T_world_camera (optical frame) per "
       "camera.\ncameras:\n";
  for (const auto& c : cameras) {
    const Eigen::Quaterniond q(c.T_world_camera.linear());
    const Eigen::Vector3d p = c.T_world_camera.translation();
    const auto& K = c.intrinsics;
    f << "  - name: " << c.name << "\n    preset: " << c.preset
      << "\n    sensor: " << c.sensor.preset << "\n    rate_hz: " << c.rate_hz
      << "\n    intrinsics: {width: " << K.width << ", height: " << K.height << ", fx: " << K.fx
      << ", fy: " << K.fy << ", cx: " << K.cx << ", cy: " << K.cy << ", distortion: ["
      << K.distortion.k1 << ", " << K.distortion.k2 << ", " << K.distortion.p1 << ", "
      << K.distortion.p2 << ", " << K.distortion.k3 << "]}\n    T_world_camera: {xyz: [" << p.x()
      << ", " << p.y() << ", " << p.z() << "], quaternion_wxyz: [" << q.w() << ", " << q.x() << ", "
      << q.y() << ", " << q.z() << "]}\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

void WriteLabelsYaml(const fs::path& path, const sim::Scene& scene) {
  std::ofstream f(path);
  f << "# label id: what the pixel sees (label PNGs, cloud PCDs)\n0: nothing\n";
  for (const auto& o : scene.objects) f << o.label << ": " << o.name << "\n";
}

/// Every camera frame in sim-time order (cameras may run at different rates and phases):
/// (t, camera, frame).
std::vector<std::tuple<double, int, int>> FrameEvents(const Scenario& s, int frames) {
  std::vector<std::tuple<double, int, int>> events;
  for (int f = 0; f < frames; ++f) {
    for (size_t ci = 0; ci < s.cameras.size(); ++ci) {
      events.emplace_back(s.cameras[ci].time_offset_s + f / s.cameras[ci].rate_hz,
                          static_cast<int>(ci), f);
    }
  }
  std::sort(events.begin(), events.end());
  return events;
}

/// Contact sheet of frame 0: every camera's preview, one below the other.
void WriteContactSheet(const std::vector<cv::Mat>& previews, const std::string& path) {
  int width = 0, height = 0;
  for (const auto& m : previews) {
    width = std::max(width, m.cols);
    height += m.rows;
  }
  cv::Mat sheet(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  int y = 0;
  for (const auto& m : previews) {
    m.copyTo(sheet(cv::Rect(0, y, m.cols, m.rows)));
    y += m.rows;
  }
  if (!cv::imwrite(path, sheet)) throw std::runtime_error("cannot write " + path);
}

/// The files of a render besides each camera's images: truth.csv, each camera's timestamps.csv
/// and camera_info.yaml, contacts.csv, the fused cloud per frame, and the bag when asked for.
class RenderFiles {
 public:
  RenderFiles(const fs::path& out, const Scenario& s, const RenderOptions& options)
      : out_(out), s_(s), truth_(out / "truth.csv"), contacts_(out / "contacts.csv") {
    truth_ << "frame,camera,t";
    for (int i = 0; i < s.robot.dof(); ++i) truth_ << ",q_true_" << i + 1;
    truth_ << "\n" << std::setprecision(17);
    for (const auto& c : s.cameras) {  // per camera: frame,t (what `dir:` sources read back)
      fs::create_directories(SafeJoin(out, c.name, "camera name"));
      WriteCameraInfo((SafeJoin(out, c.name, "camera name") / "camera_info.yaml").string(), c.name,
                      c.intrinsics);
      stamps_.emplace_back(SafeJoin(out, c.name, "camera name") / "timestamps.csv");
      stamps_.back() << "frame,t\n" << std::setprecision(17);
    }
    contacts_ << "t,body_a,body_b,depth_mm,x,y,z,onset\n" << std::setprecision(10);
    if (!options.bag.path.empty()) {
      bag_ =
          std::make_unique<BagExport>(options.bag, s.robot, s.cameras, 0.0, BagInfo("render", s));
    }
  }

  void AddContacts(const std::vector<sim::ContactEvent>& events) {
    for (const auto& e : events) {
      contacts_ << e.time << "," << e.body_a << "," << e.body_b << "," << e.depth_m * 1e3 << ","
                << e.position_world.x() << "," << e.position_world.y() << ","
                << e.position_world.z() << "," << (e.onset ? 1 : 0) << "\n";
    }
  }

  /// Camera `ci`'s frame `f` at sim time t, with the true joints then.
  void AddFrame(int ci, int f, double t, const sim::CapturedFrame& frame,
                const Eigen::VectorXd& q) {
    const sim::CameraConfig& c = s_.cameras[ci];
    stamps_[ci] << f << "," << frame.time << "\n";
    if (bag_) {
      bag_->writer().WriteDepth(c.name, frame.time, c.intrinsics, frame.depth, bag_->encoding());
      if (t != last_joint_stamp_)
        bag_->writer().WriteJointState(bags::kJointStatesTopic, t, bag_->joint_names(), q);
      last_joint_stamp_ = t;
      if (!cloud_time_.count(f)) cloud_time_[f] = frame.time;
    }
    truth_ << f << "," << c.name << "," << t;
    for (int i = 0; i < q.size(); ++i) truth_ << "," << q[i] * 180.0 / M_PI;
    truth_ << "\n";
    AddToCloud(ci, f, frame);
    if (++cameras_done_[f] == static_cast<int>(s_.cameras.size())) WriteCloud(f);
  }

  double valid_fraction() const { return pixels_ ? static_cast<double>(valid_) / pixels_ : 0; }

  void Finish() {
    if (!truth_) throw std::runtime_error("cannot write " + (out_ / "truth.csv").string());
    for (size_t ci = 0; ci < stamps_.size(); ++ci) {
      if (!stamps_[ci])
        throw std::runtime_error("cannot write " +
                                 (out_ / s_.cameras[ci].name / "timestamps.csv").string());
    }
    if (!contacts_) throw std::runtime_error("cannot write " + (out_ / "contacts.csv").string());
    if (bag_) bag_->Commit();
  }

 private:
  /// The frame's valid pixels in the world frame, labelled, into frame f's fused cloud.
  void AddToCloud(int ci, int f, const sim::CapturedFrame& frame) {
    const sim::CameraConfig& c = s_.cameras[ci];
    const int w = c.intrinsics.width, h = c.intrinsics.height;
    std::vector<LabelledPoint>& cloud = clouds_[f];
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const size_t k = static_cast<size_t>(v) * w + u;
        ++pixels_;
        const float d = frame.depth[k];
        if (!(d > 0)) continue;
        ++valid_;
        const Eigen::Vector3d p = c.T_world_camera * Unproject(c.intrinsics, u, v, d);
        cloud.push_back({p.cast<float>(), frame.truth.label[k], static_cast<std::uint8_t>(ci)});
      }
    }
  }

  /// Frame f's fused cloud, once every camera has added to it: a PCD, and into the bag.
  void WriteCloud(int f) {
    const std::vector<LabelledPoint>& cloud = clouds_[f];
    WriteLabelledPcd((out_ / Frame("cloud", f, "pcd")).string(), cloud);
    if (bag_) {
      bags::LabelledCloud m;
      m.stamp = cloud_time_[f];
      m.frame_id = s_.robot.links.front().name;
      for (const LabelledPoint& p : cloud) {
        m.points.push_back(p.p);
        m.labels.push_back(p.label);
        m.cameras.push_back(p.camera);
      }
      bag_->writer().WriteCloud(bags::kCloudTopic, m);
    }
    clouds_.erase(f);
  }

  const fs::path out_;
  const Scenario& s_;
  std::ofstream truth_;
  std::vector<std::ofstream> stamps_;
  std::ofstream contacts_;
  std::unique_ptr<BagExport> bag_;
  std::map<int, std::vector<LabelledPoint>> clouds_;
  std::map<int, int> cameras_done_;
  std::map<int, double>
      cloud_time_;  // per frame: its first camera frame's time (the cloud's stamp)
  double last_joint_stamp_ = -1;
  size_t valid_ = 0, pixels_ = 0;
};

}  // namespace

RenderSummary RenderScenario(const Scenario& s, const RenderOptions& options,
                             const std::string& out_dir,
                             const std::function<void(int, int)>& progress) {
  if (options.frames < 1)
    throw std::invalid_argument("--frames: expected >= 1, got " + std::to_string(options.frames));
  const fs::path out(out_dir);
  fs::create_directories(out);
  sim::Scene scene = sim::BuildScene(s.robot, s.environment);
  // Ground truth: the Bullet world stepped along the trajectory. Sub-exposure instants around
  // a frame use the trajectory itself (kinematic) or the world's joint velocity (dynamic).
  sim::WorldPlayback playback(s.robot, s.environment, TrajectoryReference(s), s.physics);
  sim::JointState state;
  const sim::ScenePoser pose = TruthPoser(s, state);
  WriteRigYaml(out / "cameras.yaml", s.cameras);
  WriteLabelsYaml(out / "labels.yaml", scene);
  RenderFiles files(out, s, options);

  std::vector<const sim::CameraConfig*> all;
  for (const auto& c : s.cameras) all.push_back(&c);
  sim::Renderer renderer;
  RenderSummary summary;
  summary.cameras = static_cast<int>(s.cameras.size());
  summary.frames = options.frames;
  std::vector<cv::Mat> first_previews;
  const int total = options.frames * summary.cameras;
  int done = 0;
  for (const auto& [t, ci, f] : FrameEvents(s, options.frames)) {
    const sim::CameraConfig& c = s.cameras[ci];
    state = playback.AdvanceTo(t);
    files.AddContacts(playback.TakeContacts());
    const sim::CapturedFrame frame =
        sim::CaptureFrame(renderer, scene, pose, c, t, sim::FrameSeed(s.seed, ci, f), all);
    const int w = c.intrinsics.width, h = c.intrinsics.height;
    const fs::path dir = SafeJoin(out, c.name, "camera name");
    WriteDepthPng((dir / Frame("depth", f, "png")).string(), frame.depth, w, h);
    WriteLabelPng((dir / Frame("label", f, "png")).string(), frame.truth.label, w, h);
    if (!frame.ir.empty()) {  // the physical path: what the imager saw
      WriteIrPng((dir / Frame("ir", f, "png")).string(), frame.ir, w, h);
      if (f == 0)
        WriteIrPreview((dir / "ir_preview.png").string(), frame.ir, w, h,
                       c.name + " (" + c.sensor.preset + ", physical): infrared, frame 0");
    }
    std::ostringstream title;
    title << c.name << " (" << c.sensor.preset << ")  t = " << std::fixed << std::setprecision(3)
          << t << " s";
    const std::string preview = (dir / Frame("preview", f, "png")).string();
    WriteDepthPreview(preview, frame.depth, frame.truth.label, w, h, title.str(), 0.5, 2.5);
    if (f == 0) first_previews.push_back(cv::imread(preview));
    files.AddFrame(ci, f, t, frame, state.q);
    if (progress) progress(++done, total);
  }
  summary.valid_fraction = files.valid_fraction();
  summary.preview_path = (out / "preview.png").string();
  WriteContactSheet(first_previews, summary.preview_path);
  files.Finish();
  return summary;
}

}  // namespace armsight::harness
