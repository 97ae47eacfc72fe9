#pragma once
/// @file The simulated device's depth stream: a thread that takes frames from a CameraFeed
/// (rendering happens on that thread: the OSMesa context is per thread) and delivers them to
/// OpenNI2 in PIXEL_FORMAT_DEPTH_1_MM (depth_mm.hpp), paced by the device's playback speed:
///
///   speed > 0   frame k not before start + k / rate / speed (wall clock); a frame that takes
///               longer to make comes late, none is skipped
///   speed = 0   each frame as soon as it is made
///   speed < 0   manual: one frame per trigger (DeviceBase::tryManualTrigger, which OpenNI2's
///               waitForAnyStream calls while no frame is ready); triggers that arrive before
///               the requested frame is delivered collapse into that one request, so a reader
///               waiting on the stream gets every frame exactly once
///
/// Frame k: frameIndex = k, timestamp = the frame's sim time in µs. After the feed's last
/// frame, or after ARMSIGHT_SIM_FAIL_AFTER frames, or after an error (logged through OpenNI2's
/// error log; nothing is thrown across the C API), the stream delivers no more frames.

#include "openni2_driver/camera_feed.hpp"
#include "openni2_driver/oni_driver_api.hpp"
#include "openni2_driver/sim_driver_config.hpp"

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace armsight::openni2_driver {

class SimDepthStream : public oni::driver::StreamBase {
 public:
  using FeedFactory = std::function<std::unique_ptr<CameraFeed>()>;
  /// `camera`: what the feed will serve (for the video mode and field of view before the first
  /// frame); `make_feed` is called on the stream's thread when it first starts.
  SimDepthStream(const sources::SourceCamera& camera, FeedFactory make_feed,
                 const SimDriverConfig& config, oni::driver::DriverServices& services,
                 double speed);
  ~SimDepthStream() override;

  OniStatus start() override;
  void stop() override;
  OniStatus getProperty(int propertyId, void* data, int* pDataSize) override;
  OniStatus setProperty(int propertyId, const void* data, int dataSize) override;
  OniBool isPropertySupported(int propertyId) override;
  int getRequiredFrameSize() override;

  /// The device's playback speed changed (see the file comment).
  void SetSpeed(double speed);
  /// Manual mode: deliver the next frame.
  void Trigger();

  /// The one video mode: the camera's resolution and rate, depth in mm (or SHIFT_9_2 when the
  /// configuration asks for it).
  static OniVideoMode ModeOf(const sources::SourceCamera& camera, const SimDriverConfig& config);

 private:
  void Run();
  bool WaitForDeliveryTime();  // false: stopping
  void Deliver(const tracker::DepthFrame& frame);
  void Log(const std::string& message);

  sources::SourceCamera camera_;
  FeedFactory make_feed_;
  SimDriverConfig config_;
  oni::driver::DriverServices& services_;
  OniVideoMode mode_;
  std::unique_ptr<CameraFeed> feed_;
  std::thread thread_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stopping_ = false, triggered_ = false;
  bool delivering_ = false;  ///< manual mode: the requested frame is being filled, not yet raised
  double speed_ = 1;
  long next_ = 0;  ///< the next frame's index
  /// Pacing: frame k is due at origin_ + (k - origin_frame_) / rate / speed.
  std::chrono::steady_clock::time_point origin_;
  long origin_frame_ = 0;
};

}  // namespace armsight::openni2_driver
