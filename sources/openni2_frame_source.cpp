#include "sources/openni2_frame_source.hpp"

#include "sources/camera_info.hpp"
#include "sources/openni2_devices.hpp"
#include "sources/openni2_session.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace armsight::sources {
namespace {

namespace fs = std::filesystem;
using openni2::DepthDevice;

struct Camera {
  std::unique_ptr<DepthDevice> dev;
  SourceCamera info;
  double metres_per_unit = 1e-3;
  long total = -1;  ///< a recording's frames; -1 = live
  long next = 0;    ///< frames this stream has delivered (a recording: its next frame number)
};

class OpenNI2FrameSource : public FrameSource {
 public:
  OpenNI2FrameSource(std::string describe, double timeout_s)
      : describe_(std::move(describe)), timeout_s_(timeout_s) {}
  ~OpenNI2FrameSource() override { cameras_.clear(); }  // streams and devices before the session

  std::string Describe() const override { return describe_; }
  const std::vector<SourceCamera>& Cameras() const override { return infos_; }
  std::optional<FrameSet> Next() override;

  void Add(std::unique_ptr<DepthDevice> dev, const SourceOptions& options, long total, long start);
  void Start();

 private:
  void Read(Camera& c, DepthFrame& out, long& index);
  OpenNI2Session session_;  // first: it outlives the devices
  std::string describe_;
  double timeout_s_;
  std::vector<Camera> cameras_;
  std::vector<SourceCamera> infos_;
  long sets_ = 0;
};

CameraIntrinsics FromFieldOfView(openni::VideoStream& s, const openni::VideoMode& m) {
  CameraIntrinsics K;
  K.width = m.getResolutionX();
  K.height = m.getResolutionY();
  const double hfov = s.getHorizontalFieldOfView(), vfov = s.getVerticalFieldOfView();
  K.fx = (K.width / 2.0) / std::tan(hfov / 2);
  K.fy = (K.height / 2.0) / std::tan(vfov / 2);
  K.cx = (K.width - 1) / 2.0;
  K.cy = (K.height - 1) / 2.0;
  return K;
}

void OpenNI2FrameSource::Add(std::unique_ptr<DepthDevice> dev, const SourceOptions& options,
                             long total, long start) {
  Camera c;
  c.info.name = dev->camera;
  c.metres_per_unit = openni2::MetresPerUnit(dev->mode.getPixelFormat(), describe_, dev->camera);
  c.info.rate_hz = dev->mode.getFps();
  const auto file = options.camera_info.find(dev->camera);
  if (file != options.camera_info.end()) {
    c.info.intrinsics = ReadCameraInfo(file->second);
    if (c.info.intrinsics.width != dev->mode.getResolutionX() ||
        c.info.intrinsics.height != dev->mode.getResolutionY()) {
      throw std::runtime_error(describe_ + ": camera '" + dev->camera + "': " + file->second +
                               " is for " + std::to_string(c.info.intrinsics.width) + "x" +
                               std::to_string(c.info.intrinsics.height) + ", the stream is " +
                               std::to_string(dev->mode.getResolutionX()) + "x" +
                               std::to_string(dev->mode.getResolutionY()));
    }
  } else {
    c.info.intrinsics = FromFieldOfView(*dev->depth, dev->mode);
  }
  c.total = total;
  c.info.frames = total < 0 ? -1 : total - start;
  c.next = start;
  c.dev = std::move(dev);
  infos_.push_back(c.info);
  cameras_.push_back(std::move(c));
}

void OpenNI2FrameSource::Start() {
  for (auto& c : cameras_) {
    if (c.dev->depth->start() != openni::STATUS_OK) {
      throw std::runtime_error(describe_ + ": cannot start the depth stream of '" + c.info.name +
                               "': " + openni2::LastError());
    }
  }
}

void OpenNI2FrameSource::Read(Camera& c, DepthFrame& out, long& index) {
  openni::VideoFrameRef f;
  if (c.dev->depth->readFrame(&f) != openni::STATUS_OK) {
    throw std::runtime_error(describe_ + ": cannot read a frame of '" + c.info.name +
                             "': " + openni2::LastError());
  }
  const openni::VideoMode m = f.getVideoMode();
  const double unit = openni2::MetresPerUnit(m.getPixelFormat(), describe_, c.info.name);
  const CameraIntrinsics& K = c.info.intrinsics;
  if (f.getWidth() != K.width || f.getHeight() != K.height) {
    throw std::runtime_error(describe_ + ": camera '" + c.info.name + "' delivered a " +
                             std::to_string(f.getWidth()) + "x" + std::to_string(f.getHeight()) +
                             " frame, expected " + std::to_string(K.width) + "x" +
                             std::to_string(K.height));
  }
  out.camera = c.info.name;
  out.intrinsics = K;
  out.time = f.getTimestamp() * 1e-6;
  out.depth.resize(static_cast<size_t>(K.width) * K.height);
  const auto* bytes = static_cast<const std::uint8_t*>(f.getData());
  for (int v = 0; v < K.height; ++v) {
    const auto* row = reinterpret_cast<const std::uint16_t*>(bytes + static_cast<size_t>(v) *
                                                                         f.getStrideInBytes());
    float* dst = out.depth.data() + static_cast<size_t>(v) * K.width;
    for (int u = 0; u < K.width; ++u) dst[u] = DepthSampleToMetres(row[u], unit);
  }
  // Recordings: OniFile numbers frames from 1; live devices report their own index.
  index = c.total >= 0 ? c.next : f.getFrameIndex();
  ++c.next;
}

std::optional<FrameSet> OpenNI2FrameSource::Next() {
  const size_t n = cameras_.size();
  for (const auto& c : cameras_) {
    if (c.total >= 0 && c.next >= c.total)
      return std::nullopt;  // a recording's last frame was delivered
  }
  FrameSet set;
  set.frames.resize(n);
  std::vector<bool> have(n, false);
  size_t got = 0;
  while (got < n) {
    std::vector<openni::VideoStream*> waiting;
    std::vector<size_t> which;
    for (size_t i = 0; i < n; ++i) {
      if (!have[i]) {
        waiting.push_back(cameras_[i].dev->depth.get());
        which.push_back(i);
      }
    }
    int ready = -1;
    const int timeout_ms = static_cast<int>(std::lround(timeout_s_ * 1000));
    const openni::Status rc = openni::OpenNI::waitForAnyStream(
        waiting.data(), static_cast<int>(waiting.size()), &ready, timeout_ms);
    if (rc == openni::STATUS_TIME_OUT) {
      std::ostringstream m;
      m << describe_ << ": no frame for " << timeout_s_ << " s after frame " << (sets_ - 1);
      if (n > 1) m << " from camera '" << cameras_[which.front()].info.name << "'";
      m << " (the device stopped delivering)";
      throw std::runtime_error(m.str());
    }
    if (rc != openni::STATUS_OK || ready < 0 || ready >= static_cast<int>(which.size())) {
      throw std::runtime_error(describe_ + ": waiting for frames failed: " + openni2::LastError());
    }
    const size_t i = which[static_cast<size_t>(ready)];
    long index = -1;
    Read(cameras_[i], set.frames[i], index);
    if (i == 0) {
      set.index = index;
      set.time = set.frames[0].time;
    }
    have[i] = true;
    ++got;
  }
  ++sets_;
  return set;
}

}  // namespace

std::unique_ptr<FrameSource> OpenOpenNI2Source(const std::string& device,
                                               const SourceOptions& options) {
  const std::string describe = "openni2:" + device;
  auto source = std::make_unique<OpenNI2FrameSource>(describe, options.timeout_s);
  for (const std::string& uri : openni2::SelectDevices(device, describe)) {
    auto dev = openni2::OpenDepthDevice(uri, options, describe);
    openni2::SetPlaybackSpeed(*dev->device, options.speed, describe);
    // A device that knows where its stream ends (the simulated device serving a scenario or a
    // render) says so as a recording does; a camera does not, and runs until stopped.
    int frames = -1;
    const bool ends = dev->depth->getProperty<int>(openni::STREAM_PROPERTY_NUMBER_OF_FRAMES,
                                                   &frames) == openni::STATUS_OK &&
                      frames > 0;
    source->Add(std::move(dev), options, ends ? frames : -1, 0);
  }
  source->Start();
  return source;
}

std::unique_ptr<FrameSource> OpenOniSource(const std::string& uri, const SourceOptions& options) {
  const std::string describe = "oni:" + uri;
  const size_t hash = uri.rfind('#');
  const std::string file = hash == std::string::npos ? uri : uri.substr(0, hash);
  if (!fs::is_regular_file(file))
    throw std::runtime_error(describe + ": recording not found: " + file);
  auto source = std::make_unique<OpenNI2FrameSource>(describe, options.timeout_s);
  auto dev = std::make_unique<DepthDevice>();
  dev->uri = file;
  dev->camera = hash == std::string::npos ? fs::path(file).stem().string() : uri.substr(hash + 1);
  if (dev->camera.empty()) throw std::runtime_error(describe + ": empty camera name after '#'");
  dev->device = std::make_unique<openni::Device>();
  if (dev->device->open(file.c_str()) != openni::STATUS_OK) {
    throw std::runtime_error(describe + ": OpenNI2 cannot open " + file +
                             " (truncated or not an .oni recording?): " + openni2::LastError());
  }
  if (dev->device->getSensorInfo(openni::SENSOR_DEPTH) == nullptr) {
    throw std::runtime_error(describe + ": " + file + " has no depth stream");
  }
  dev->depth = std::make_unique<openni::VideoStream>();
  if (dev->depth->create(*dev->device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
    throw std::runtime_error(describe + ": " + file +
                             ": cannot create its depth stream: " + openni2::LastError());
  }
  dev->mode = dev->depth->getVideoMode();
  openni::PlaybackControl* playback = dev->device->getPlaybackControl();
  if (playback == nullptr)
    throw std::runtime_error(describe + ": " + file + " is not played as a recording");
  playback->setRepeatEnabled(false);
  const long total = playback->getNumberOfFrames(*dev->depth);
  if (total <= 0) throw std::runtime_error(describe + ": " + file + " has no depth frames");
  if (options.start_frame < 0 || options.start_frame >= total) {
    throw std::runtime_error(describe + ": start frame " + std::to_string(options.start_frame) +
                             " outside the recording's " + std::to_string(total) + " frames");
  }
  openni::Device* device = dev->device.get();
  // start_frame: Debian's OniFile 2.2.0.33 crashes in PlaybackControl::seek (a segfault in its
  // player thread, strcmp in SeekToFrame, on recordings made by openni::Recorder), so the frames
  // before it are read and dropped instead, in manual mode (each exactly once).
  openni2::SetPlaybackSpeed(*device, options.start_frame > 0 ? 0 : options.speed, describe);
  source->Add(std::move(dev), options, total, 0);
  source->Start();
  for (long k = 0; k < options.start_frame; ++k) {
    if (!source->Next())
      throw std::runtime_error(describe + ": ended before start frame " +
                               std::to_string(options.start_frame));
  }
  if (options.start_frame > 0) openni2::SetPlaybackSpeed(*device, options.speed, describe);
  return source;
}

}  // namespace armsight::sources
