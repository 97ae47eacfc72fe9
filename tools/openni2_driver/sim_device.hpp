#pragma once
/// @file One simulated OpenNI2 device: one camera, one depth sensor with one video mode (the
/// camera's resolution and rate), device properties SERIAL_NUMBER (the camera name) and
/// PLAYBACK_SPEED (float: 1 real time, default; 0 as fast as frames are made; -1 manual, one frame
/// per tryManualTrigger). No colour or IR sensor, no registration, no recording-style seeking.

#include "openni2_driver/sim_depth_stream.hpp"

#include <memory>
#include <mutex>

namespace armsight::openni2_driver {

class SimDevice : public oni::driver::DeviceBase {
 public:
  SimDevice(const sources::SourceCamera& camera, SimDepthStream::FeedFactory make_feed,
            const SimDriverConfig& config, oni::driver::DriverServices& services);
  ~SimDevice() override;

  OniStatus getSensorInfoList(OniSensorInfo** sensors, int* count) override;
  oni::driver::StreamBase* createStream(OniSensorType type) override;
  void destroyStream(oni::driver::StreamBase* stream) override;
  OniStatus getProperty(int propertyId, void* data, int* pDataSize) override;
  OniStatus setProperty(int propertyId, const void* data, int dataSize) override;
  OniBool isPropertySupported(int propertyId) override;
  OniStatus tryManualTrigger() override;

 private:
  sources::SourceCamera camera_;
  SimDepthStream::FeedFactory make_feed_;
  SimDriverConfig config_;
  oni::driver::DriverServices& services_;
  OniVideoMode mode_;
  OniSensorInfo sensor_;
  std::mutex mu_;
  double speed_ = 1.0;
  SimDepthStream* stream_ = nullptr;  ///< the one depth stream, when created
};

}  // namespace armsight::openni2_driver
