#include "sources/openni2_devices.hpp"

#include "sources/openni2_session.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace armsight::sources::openni2 {

DepthDevice::~DepthDevice() {
  if (depth) {
    depth->stop();
    // Debian's OniFile (2.2.0.33) player thread walks its stream list without the list's lock
    // (PlayerDevice::MainLoop), and in a tight loop while a stream is started at the end of the
    // recording; PlayerDevice::destroyStream unlinks and deletes the stream meanwhile: a
    // use-after-free, a crash in about one of a hundred closes. Once the thread has seen the stream
    // stopped it checks the list only every 10 ms, so the close waits for that first.
    if (device && device->isFile()) std::this_thread::sleep_for(std::chrono::milliseconds(30));
    depth->destroy();
  }
  if (device) device->close();
}

std::string LastError() {
  const char* e = openni::OpenNI::getExtendedError();
  return e && *e ? std::string(e) : std::string("no details from OpenNI2");
}

std::string PixelFormatName(openni::PixelFormat f) {
  switch (f) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM:
      return "DEPTH_1_MM";
    case openni::PIXEL_FORMAT_DEPTH_100_UM:
      return "DEPTH_100_UM";
    case openni::PIXEL_FORMAT_SHIFT_9_2:
      return "SHIFT_9_2";
    case openni::PIXEL_FORMAT_SHIFT_9_3:
      return "SHIFT_9_3";
    case openni::PIXEL_FORMAT_RGB888:
      return "RGB888";
    case openni::PIXEL_FORMAT_YUV422:
      return "YUV422";
    case openni::PIXEL_FORMAT_GRAY8:
      return "GRAY8";
    case openni::PIXEL_FORMAT_GRAY16:
      return "GRAY16";
    case openni::PIXEL_FORMAT_JPEG:
      return "JPEG";
    case openni::PIXEL_FORMAT_YUYV:
      return "YUYV";
    default:
      return "pixel format " + std::to_string(static_cast<int>(f));
  }
}

double MetresPerUnit(openni::PixelFormat f, const std::string& source, const std::string& camera) {
  if (f == openni::PIXEL_FORMAT_DEPTH_1_MM) return 1e-3;
  if (f == openni::PIXEL_FORMAT_DEPTH_100_UM) return 1e-4;
  throw std::runtime_error(source + ": camera '" + camera + "' delivers " + PixelFormatName(f) +
                           ", not a depth unit (expected DEPTH_1_MM or DEPTH_100_UM)");
}

std::vector<std::string> SelectDevices(const std::string& device, const std::string& source) {
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  std::vector<std::string> uris;
  for (int i = 0; i < list.getSize(); ++i) uris.push_back(list[i].getUri());
  if (uris.empty()) {
    throw std::runtime_error(
        source + ": no OpenNI2 device connected (drivers searched in " + OpenNI2DriversDir() +
        "; for the simulated device: source tools/openni2-env.sh BUILD_DIR SCENARIO)");
  }
  if (device.empty()) return {uris.front()};
  if (device == "any") return uris;
  for (const auto& u : uris) {
    if (u == device) return {u};
  }
  std::string listed;
  for (const auto& u : uris) listed += (listed.empty() ? "" : ", ") + u;
  throw std::runtime_error(source + ": no OpenNI2 device '" + device + "' (connected: " + listed +
                           ")");
}

namespace {

std::string ModeText(const openni::VideoMode& m) {
  std::ostringstream s;
  s << m.getResolutionX() << "x" << m.getResolutionY() << "@" << m.getFps() << " "
    << PixelFormatName(m.getPixelFormat());
  return s.str();
}

std::string CameraName(openni::Device& d, const std::string& uri) {
  if (d.isPropertySupported(openni::DEVICE_PROPERTY_SERIAL_NUMBER)) {
    char serial[ONI_MAX_STR] = {};
    int size = sizeof(serial);
    if (d.getProperty(openni::DEVICE_PROPERTY_SERIAL_NUMBER, serial, &size) == openni::STATUS_OK &&
        serial[0] != '\0') {
      return std::string(serial, strnlen(serial, sizeof(serial)));
    }
  }
  const std::string name = d.getDeviceInfo().getName();
  return name.empty() ? uri : name;
}

}  // namespace

std::unique_ptr<DepthDevice> OpenDepthDevice(const std::string& uri, const SourceOptions& options,
                                             const std::string& source) {
  auto d = std::make_unique<DepthDevice>();
  d->uri = uri;
  d->device = std::make_unique<openni::Device>();
  if (d->device->open(uri.c_str()) != openni::STATUS_OK) {
    throw std::runtime_error(source + ": cannot open OpenNI2 device '" + uri + "': " + LastError());
  }
  d->camera = CameraName(*d->device, uri);
  const openni::SensorInfo* info = d->device->getSensorInfo(openni::SENSOR_DEPTH);
  if (info == nullptr)
    throw std::runtime_error(source + ": device '" + uri + "' has no depth stream");
  d->depth = std::make_unique<openni::VideoStream>();
  if (d->depth->create(*d->device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
    throw std::runtime_error(source + ": device '" + uri +
                             "': cannot create its depth stream: " + LastError());
  }
  d->mode = d->depth->getVideoMode();
  if (options.width > 0 || options.height > 0 || options.fps > 0) {
    const auto& modes = info->getSupportedVideoModes();
    const openni::VideoMode* chosen = nullptr;
    for (int i = 0; i < modes.getSize() && chosen == nullptr; ++i) {
      const openni::VideoMode& m = modes[i];
      const bool depth_unit = m.getPixelFormat() == openni::PIXEL_FORMAT_DEPTH_1_MM ||
                              m.getPixelFormat() == openni::PIXEL_FORMAT_DEPTH_100_UM;
      if ((options.width <= 0 || m.getResolutionX() == options.width) &&
          (options.height <= 0 || m.getResolutionY() == options.height) &&
          (options.fps <= 0 || std::abs(m.getFps() - options.fps) < 0.5) && depth_unit) {
        chosen = &m;
      }
    }
    if (chosen == nullptr) {
      std::string listed;
      for (int i = 0; i < modes.getSize(); ++i) listed += (i ? ", " : "") + ModeText(modes[i]);
      throw std::runtime_error(
          source + ": device '" + uri + "' has no depth mode " + std::to_string(options.width) +
          "x" + std::to_string(options.height) + "@" +
          std::to_string(static_cast<int>(options.fps)) + " (its modes: " + listed + ")");
    }
    if (d->depth->setVideoMode(*chosen) != openni::STATUS_OK) {
      throw std::runtime_error(source + ": device '" + uri + "': cannot set depth mode " +
                               ModeText(*chosen) + ": " + LastError());
    }
    d->mode = *chosen;
  }
  return d;
}

bool SetPlaybackSpeed(openni::Device& device, double speed, const std::string& source) {
  if (!device.isPropertySupported(openni::DEVICE_PROPERTY_PLAYBACK_SPEED)) return false;
  const float s = speed == 0 ? -1.0f : static_cast<float>(speed);
  if (device.setProperty(openni::DEVICE_PROPERTY_PLAYBACK_SPEED, s) != openni::STATUS_OK) {
    throw std::runtime_error(source + ": cannot set playback speed " + std::to_string(speed) +
                             ": " + LastError());
  }
  return true;
}

}  // namespace armsight::sources::openni2
