#include "openni2_driver/sim_device.hpp"

#include <cstring>
#include <exception>

namespace armsight::openni2_driver {

SimDevice::SimDevice(const sources::SourceCamera& camera, SimDepthStream::FeedFactory make_feed,
                     const SimDriverConfig& config, oni::driver::DriverServices& services)
    : camera_(camera), make_feed_(std::move(make_feed)), config_(config), services_(services),
      mode_(SimDepthStream::ModeOf(camera, config)) {
  sensor_.sensorType = ONI_SENSOR_DEPTH;
  sensor_.numSupportedVideoModes = 1;
  sensor_.pSupportedVideoModes = &mode_;
}

SimDevice::~SimDevice() { delete stream_; }

OniStatus SimDevice::getSensorInfoList(OniSensorInfo** sensors, int* count) {
  *sensors = &sensor_;
  *count = 1;
  return ONI_STATUS_OK;
}

oni::driver::StreamBase* SimDevice::createStream(OniSensorType type) {
  try {
    std::lock_guard<std::mutex> lock(mu_);
    if (type != ONI_SENSOR_DEPTH) {
      services_.errorLoggerAppend("ArmsightSim %s: only a depth sensor", camera_.name.c_str());
      return nullptr;
    }
    if (stream_ != nullptr) {
      services_.errorLoggerAppend("ArmsightSim %s: the depth stream is already open",
                                  camera_.name.c_str());
      return nullptr;
    }
    stream_ = new SimDepthStream(camera_, make_feed_, config_, services_, speed_);
    return stream_;
  } catch (const std::exception& e) {
    services_.errorLoggerAppend("ArmsightSim %s: %s", camera_.name.c_str(), e.what());
    return nullptr;
  }
}

void SimDevice::destroyStream(oni::driver::StreamBase* stream) {
  std::lock_guard<std::mutex> lock(mu_);
  if (stream == stream_) stream_ = nullptr;
  delete stream;
}

OniBool SimDevice::isPropertySupported(int id) {
  return id == ONI_DEVICE_PROPERTY_SERIAL_NUMBER || id == ONI_DEVICE_PROPERTY_PLAYBACK_SPEED
             ? TRUE
             : FALSE;
}

OniStatus SimDevice::getProperty(int id, void* data, int* size) {
  if (id == ONI_DEVICE_PROPERTY_SERIAL_NUMBER) {
    if (*size < static_cast<int>(camera_.name.size()) + 1) return ONI_STATUS_BAD_PARAMETER;
    std::memcpy(data, camera_.name.c_str(), camera_.name.size() + 1);
    *size = static_cast<int>(camera_.name.size()) + 1;
    return ONI_STATUS_OK;
  }
  if (id == ONI_DEVICE_PROPERTY_PLAYBACK_SPEED) {
    if (*size != static_cast<int>(sizeof(float))) return ONI_STATUS_BAD_PARAMETER;
    std::lock_guard<std::mutex> lock(mu_);
    const float s = static_cast<float>(speed_);
    std::memcpy(data, &s, sizeof(s));
    return ONI_STATUS_OK;
  }
  return ONI_STATUS_NOT_SUPPORTED;
}

OniStatus SimDevice::setProperty(int id, const void* data, int size) {
  if (id != ONI_DEVICE_PROPERTY_PLAYBACK_SPEED) return ONI_STATUS_NOT_SUPPORTED;
  if (size != static_cast<int>(sizeof(float))) return ONI_STATUS_BAD_PARAMETER;
  float s;
  std::memcpy(&s, data, sizeof(s));
  std::lock_guard<std::mutex> lock(mu_);
  speed_ = s < 0 ? -1.0 : s;
  if (stream_ != nullptr) stream_->SetSpeed(speed_);
  return ONI_STATUS_OK;
}

OniStatus SimDevice::tryManualTrigger() {
  std::lock_guard<std::mutex> lock(mu_);
  if (stream_ != nullptr) stream_->Trigger();
  return ONI_STATUS_OK;
}

}  // namespace armsight::openni2_driver
