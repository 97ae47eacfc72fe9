#include "openni2_driver/sim_depth_stream.hpp"

#include "openni2_driver/depth_mm.hpp"

#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace armsight::openni2_driver {
namespace {

template <typename T>
OniStatus Put(void* data, int* size, const T& value) {
  if (*size != static_cast<int>(sizeof(T))) return ONI_STATUS_BAD_PARAMETER;
  std::memcpy(data, &value, sizeof(T));
  return ONI_STATUS_OK;
}

}  // namespace

OniVideoMode SimDepthStream::ModeOf(const sources::SourceCamera& camera,
                                    const SimDriverConfig& config) {
  OniVideoMode m{};
  m.pixelFormat = config.shift_format   ? ONI_PIXEL_FORMAT_SHIFT_9_2
                  : config.format_100um ? ONI_PIXEL_FORMAT_DEPTH_100_UM
                                        : ONI_PIXEL_FORMAT_DEPTH_1_MM;
  m.resolutionX = camera.intrinsics.width;
  m.resolutionY = camera.intrinsics.height;
  m.fps = static_cast<int>(std::lround(camera.rate_hz));
  return m;
}

SimDepthStream::SimDepthStream(const sources::SourceCamera& camera, FeedFactory make_feed,
                               const SimDriverConfig& config, oni::driver::DriverServices& services,
                               double speed)
    : camera_(camera), make_feed_(std::move(make_feed)), config_(config), services_(services),
      mode_(ModeOf(camera, config)), speed_(speed) {}

SimDepthStream::~SimDepthStream() { stop(); }

OniStatus SimDepthStream::start() {
  try {
    std::lock_guard<std::mutex> lock(mu_);
    if (thread_.joinable()) return ONI_STATUS_OK;
    stopping_ = false;
    triggered_ = false;
    origin_ = std::chrono::steady_clock::now();
    origin_frame_ = next_;
    thread_ = std::thread([this] { Run(); });
    return ONI_STATUS_OK;
  } catch (const std::exception& e) {
    Log(std::string("cannot start the stream: ") + e.what());
    return ONI_STATUS_ERROR;
  }
}

void SimDepthStream::stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimDepthStream::SetSpeed(double speed) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    speed_ = speed;
    origin_ = std::chrono::steady_clock::now();
    origin_frame_ = next_;
  }
  cv_.notify_all();
}

void SimDepthStream::Trigger() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (speed_ >= 0) return;
    // A trigger before the delivery joins the pending request. One while the requested frame is
    // being made ready (its buffer filled, before raiseNewFrame) is for that frame too: the
    // reader asked before it could see it (taking it as a request for the next frame made the
    // stream deliver two frames for one wait, and the reader, which sees only the latest, lost
    // one: two cameras under load did).
    if (delivering_) return;
    triggered_ = true;
  }
  cv_.notify_all();
}

void SimDepthStream::Log(const std::string& message) {
  const std::string m = "ArmsightSim " + camera_.name + ": " + message;
  services_.errorLoggerAppend("%s", m.c_str());
  services_.log(3, __FILE__, __LINE__, "ArmsightSim", m.c_str());
}

bool SimDepthStream::WaitForDeliveryTime() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    if (stopping_) return false;
    if (speed_ < 0) {
      if (triggered_) {
        // Consumed before the delivery: a trigger that comes after the reader got this frame
        // asks for the next one (clearing it after the delivery could lose that request).
        triggered_ = false;
        delivering_ = true;
        return true;
      }
      cv_.wait(lock);
    } else if (speed_ == 0) {
      return true;
    } else {
      const auto due =
          origin_ +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>((next_ - origin_frame_) / camera_.rate_hz / speed_));
      if (std::chrono::steady_clock::now() >= due) return true;
      cv_.wait_until(lock, due);
    }
  }
}

void SimDepthStream::Run() {
  try {
    if (!feed_) feed_ = make_feed_();
    for (;;) {
      if (config_.fail_after >= 0 && next_ >= config_.fail_after) {
        Log("stopped delivering after " + std::to_string(next_) +
            " frames (ARMSIGHT_SIM_FAIL_AFTER)");
        return;
      }
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (stopping_) return;
      }
      const std::optional<tracker::DepthFrame> frame = feed_->Next();
      if (!frame) return;  // the scenario's last frame was delivered
      if (!WaitForDeliveryTime()) return;
      Deliver(*frame);
      std::lock_guard<std::mutex> lock(mu_);
      ++next_;
    }
  } catch (const std::exception& e) {
    Log(std::string("stopped delivering: ") + e.what());
  } catch (...) { Log("stopped delivering: unknown error"); }
}

void SimDepthStream::Deliver(const tracker::DepthFrame& f) {
  const int w = mode_.resolutionX, h = mode_.resolutionY;
  if (static_cast<long>(f.depth.size()) != static_cast<long>(w) * h) {
    throw std::runtime_error("frame " + std::to_string(next_) + " has " +
                             std::to_string(f.depth.size()) + " pixels, the mode " +
                             std::to_string(w) + "x" + std::to_string(h));
  }
  OniFrame* frame = getServices().acquireFrame();
  if (frame == nullptr) throw std::runtime_error("OpenNI2 gave no frame buffer");
  frame->sensorType = ONI_SENSOR_DEPTH;
  frame->frameIndex = static_cast<int>(next_);
  frame->timestamp = static_cast<uint64_t>(std::llround(f.time * 1e6));
  frame->videoMode = mode_;
  frame->width = w;
  frame->height = h;
  frame->cropOriginX = frame->cropOriginY = 0;
  frame->croppingEnabled = FALSE;
  frame->stride = w * static_cast<int>(sizeof(uint16_t));
  frame->dataSize = w * h * static_cast<int>(sizeof(uint16_t));
  auto* px = static_cast<uint16_t*>(frame->data);
  if (config_.format_100um) {
    for (size_t i = 0; i < f.depth.size(); ++i) px[i] = DepthTo100Um(f.depth[i]);
  } else {
    for (size_t i = 0; i < f.depth.size(); ++i) px[i] = DepthToMm(f.depth[i]);
  }
  {
    // From here on the reader can see the frame: a trigger now asks for the next one.
    std::lock_guard<std::mutex> lock(mu_);
    delivering_ = false;
  }
  raiseNewFrame(frame);
  getServices().releaseFrame(frame);
}

int SimDepthStream::getRequiredFrameSize() {
  return mode_.resolutionX * mode_.resolutionY * static_cast<int>(sizeof(uint16_t));
}

OniBool SimDepthStream::isPropertySupported(int id) {
  switch (id) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE:
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
    case ONI_STREAM_PROPERTY_MAX_VALUE:
    case ONI_STREAM_PROPERTY_MIN_VALUE:
    case ONI_STREAM_PROPERTY_STRIDE:
    case ONI_STREAM_PROPERTY_MIRRORING:
    case ONI_STREAM_PROPERTY_CROPPING:
      return TRUE;
    case ONI_STREAM_PROPERTY_NUMBER_OF_FRAMES:  // as a recording has: where the stream ends
      return camera_.frames >= 0;
    default:
      return FALSE;
  }
}

OniStatus SimDepthStream::getProperty(int id, void* data, int* size) {
  switch (id) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE:
      return Put(data, size, mode_);
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
      return Put(data, size, static_cast<float>(HorizontalFov(camera_.intrinsics)));
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
      return Put(data, size, static_cast<float>(VerticalFov(camera_.intrinsics)));
    case ONI_STREAM_PROPERTY_MAX_VALUE:
      return Put(data, size, 65535);
    case ONI_STREAM_PROPERTY_NUMBER_OF_FRAMES:
      if (camera_.frames < 0) return ONI_STATUS_NOT_SUPPORTED;
      return Put(data, size, static_cast<int>(camera_.frames));
    case ONI_STREAM_PROPERTY_MIN_VALUE:
      return Put(data, size, 0);
    case ONI_STREAM_PROPERTY_STRIDE:
      return Put(data, size, mode_.resolutionX * static_cast<int>(sizeof(uint16_t)));
    case ONI_STREAM_PROPERTY_MIRRORING:
      return Put(data, size, static_cast<OniBool>(FALSE));
    case ONI_STREAM_PROPERTY_CROPPING: {
      OniCropping c{};
      c.enabled = FALSE;
      c.width = mode_.resolutionX;
      c.height = mode_.resolutionY;
      return Put(data, size, c);
    }
    default:
      return ONI_STATUS_NOT_SUPPORTED;
  }
}

OniStatus SimDepthStream::setProperty(int id, const void* data, int size) {
  switch (id) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE: {
      if (size != static_cast<int>(sizeof(OniVideoMode))) return ONI_STATUS_BAD_PARAMETER;
      OniVideoMode m;
      std::memcpy(&m, data, sizeof(m));
      if (m.resolutionX == mode_.resolutionX && m.resolutionY == mode_.resolutionY &&
          m.fps == mode_.fps && m.pixelFormat == mode_.pixelFormat) {
        return ONI_STATUS_OK;
      }
      services_.errorLoggerAppend("ArmsightSim %s: the only video mode is %dx%d at %d fps",
                                  camera_.name.c_str(), mode_.resolutionX, mode_.resolutionY,
                                  mode_.fps);
      return ONI_STATUS_NOT_SUPPORTED;
    }
    case ONI_STREAM_PROPERTY_MIRRORING: {
      if (size != static_cast<int>(sizeof(OniBool))) return ONI_STATUS_BAD_PARAMETER;
      OniBool on;
      std::memcpy(&on, data, sizeof(on));
      return on ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_OK;
    }
    case ONI_STREAM_PROPERTY_CROPPING: {
      if (size != static_cast<int>(sizeof(OniCropping))) return ONI_STATUS_BAD_PARAMETER;
      OniCropping c;
      std::memcpy(&c, data, sizeof(c));
      return c.enabled ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_OK;
    }
    default:
      return ONI_STATUS_NOT_SUPPORTED;
  }
}

}  // namespace armsight::openni2_driver
