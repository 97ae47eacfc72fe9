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

}  // namespace

// Long (over ~80 lines) on purpose: one loop over frames and cameras writing each file kind in
// turn; the files share the frame's capture.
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
  {
    std::ofstream f(out / "labels.yaml");
    f << "# label id: what the pixel sees (label PNGs, cloud PCDs)\n0: nothing\n";
    for (const auto& o : scene.objects) f << o.label << ": " << o.name << "\n";
  }
  std::ofstream truth(out / "truth.csv");
  truth << "frame,camera,t";
  for (int i = 0; i < s.robot.dof(); ++i) truth << ",q_true_" << i + 1;
  truth << "\n" << std::setprecision(17);

  std::vector<const sim::CameraConfig*> all;
  for (const auto& c : s.cameras) all.push_back(&c);
  std::vector<std::ofstream> stamps;  // per camera: frame,t (what `dir:` sources read back)
  for (const auto& c : s.cameras) {
    fs::create_directories(SafeJoin(out, c.name, "camera name"));
    WriteCameraInfo((SafeJoin(out, c.name, "camera name") / "camera_info.yaml").string(), c.name,
                    c.intrinsics);
    stamps.emplace_back(SafeJoin(out, c.name, "camera name") / "timestamps.csv");
    stamps.back() << "frame,t\n" << std::setprecision(17);
  }
  sim::Renderer renderer;
  RenderSummary summary;
  summary.cameras = static_cast<int>(s.cameras.size());
  summary.frames = options.frames;
  size_t valid = 0, pixels = 0;
  std::vector<cv::Mat> first_previews;
  const int total = options.frames * summary.cameras;
  std::ofstream contacts(out / "contacts.csv");
  contacts << "t,body_a,body_b,depth_mm,x,y,z,onset\n" << std::setprecision(10);
  // Every camera frame in sim-time order (cameras may run at different rates and phases).
  std::vector<std::tuple<double, int, int>> events;  // t, camera, frame
  for (int f = 0; f < options.frames; ++f) {
    for (size_t ci = 0; ci < s.cameras.size(); ++ci) {
      events.emplace_back(s.cameras[ci].time_offset_s + f / s.cameras[ci].rate_hz,
                          static_cast<int>(ci), f);
    }
  }
  std::sort(events.begin(), events.end());
  std::map<int, std::vector<LabelledPoint>> clouds;
  std::map<int, int> cameras_done;
  std::map<int, double> cloud_time;  // per frame: its first camera frame's time (the cloud's stamp)
  std::unique_ptr<BagExport> bag;
  if (!options.bag.path.empty()) {
    bag = std::make_unique<BagExport>(options.bag, s.robot, s.cameras, 0.0, BagInfo("render", s));
  }
  double last_joint_stamp = -1;
  int done = 0;
  for (const auto& [t, ci, f] : events) {
    const sim::CameraConfig& c = s.cameras[ci];
    state = playback.AdvanceTo(t);
    for (const auto& e : playback.TakeContacts()) {
      contacts << e.time << "," << e.body_a << "," << e.body_b << "," << e.depth_m * 1e3 << ","
               << e.position_world.x() << "," << e.position_world.y() << "," << e.position_world.z()
               << "," << (e.onset ? 1 : 0) << "\n";
    }
    const sim::CapturedFrame frame =
        sim::CaptureFrame(renderer, scene, pose, c, t, sim::FrameSeed(s.seed, ci, f), all);
    const int w = c.intrinsics.width, h = c.intrinsics.height;
    const fs::path dir = SafeJoin(out, c.name, "camera name");
    WriteDepthPng((dir / Frame("depth", f, "png")).string(), frame.depth, w, h);
    WriteLabelPng((dir / Frame("label", f, "png")).string(), frame.truth.label, w, h);
    std::ostringstream title;
    title << c.name << " (" << c.sensor.preset << ")  t = " << std::fixed << std::setprecision(3)
          << t << " s";
    const std::string preview = (dir / Frame("preview", f, "png")).string();
    WriteDepthPreview(preview, frame.depth, frame.truth.label, w, h, title.str(), 0.5, 2.5);
    if (f == 0) first_previews.push_back(cv::imread(preview));
    stamps[ci] << f << "," << frame.time << "\n";
    if (bag) {
      bag->writer().WriteDepth(c.name, frame.time, c.intrinsics, frame.depth, bag->encoding());
      if (t != last_joint_stamp)
        bag->writer().WriteJointState(bags::kJointStatesTopic, t, bag->joint_names(), state.q);
      last_joint_stamp = t;
      if (!cloud_time.count(f)) cloud_time[f] = frame.time;
    }
    truth << f << "," << c.name << "," << t;
    for (int i = 0; i < state.q.size(); ++i) truth << "," << state.q[i] * 180.0 / M_PI;
    truth << "\n";
    std::vector<LabelledPoint>& cloud = clouds[f];
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const size_t k = static_cast<size_t>(v) * w + u;
        ++pixels;
        const float d = frame.depth[k];
        if (!(d > 0)) continue;
        ++valid;
        const Eigen::Vector3d p = c.T_world_camera * Unproject(c.intrinsics, u, v, d);
        cloud.push_back({p.cast<float>(), frame.truth.label[k], static_cast<std::uint8_t>(ci)});
      }
    }
    if (++cameras_done[f] == summary.cameras) {
      WriteLabelledPcd((out / Frame("cloud", f, "pcd")).string(), cloud);
      if (bag) {
        bags::LabelledCloud m;
        m.stamp = cloud_time[f];
        m.frame_id = s.robot.links.front().name;
        for (const LabelledPoint& p : cloud) {
          m.points.push_back(p.p);
          m.labels.push_back(p.label);
          m.cameras.push_back(p.camera);
        }
        bag->writer().WriteCloud(bags::kCloudTopic, m);
      }
      clouds.erase(f);
    }
    if (progress) progress(++done, total);
  }
  summary.valid_fraction = pixels ? static_cast<double>(valid) / pixels : 0;
  // Contact sheet of frame 0: every camera's preview, one below the other.
  int width = 0, height = 0;
  for (const auto& m : first_previews) {
    width = std::max(width, m.cols);
    height += m.rows;
  }
  cv::Mat sheet(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  int y = 0;
  for (const auto& m : first_previews) {
    m.copyTo(sheet(cv::Rect(0, y, m.cols, m.rows)));
    y += m.rows;
  }
  summary.preview_path = (out / "preview.png").string();
  if (!cv::imwrite(summary.preview_path, sheet))
    throw std::runtime_error("cannot write " + summary.preview_path);
  if (!truth) throw std::runtime_error("cannot write " + (out / "truth.csv").string());
  for (size_t ci = 0; ci < stamps.size(); ++ci) {
    if (!stamps[ci])
      throw std::runtime_error("cannot write " +
                               (out / s.cameras[ci].name / "timestamps.csv").string());
  }
  if (!contacts) throw std::runtime_error("cannot write " + (out / "contacts.csv").string());
  if (bag) bag->Commit();
  return summary;
}

}  // namespace armsight::harness
