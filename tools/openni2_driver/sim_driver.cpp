// The OpenNI2 driver entry: libArmsightSim.so.0 (sim_driver_config.hpp: the environment;
// docs/openni2.md). One device per camera of ARMSIGHT_SIM_SCENARIO (or ARMSIGHT_SIM_DIR), listed
// when OpenNI2 initialises. Nothing is thrown across OpenNI2's C API: errors go to its error log.
#include "harness/scenario/scenario.hpp"
#include "openni2_driver/dir_feed.hpp"
#include "openni2_driver/oni_driver_api.hpp"
#include "openni2_driver/scenario_feed.hpp"
#include "openni2_driver/sim_device.hpp"
#include "openni2_driver/sim_driver_config.hpp"

#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace armsight::openni2_driver {
namespace {

struct Camera {
  OniDeviceInfo info{};
  sources::SourceCamera camera;
  SimDepthStream::FeedFactory make_feed;
};

class SimDriver : public oni::driver::DriverBase {
 public:
  explicit SimDriver(OniDriverServices* services) : DriverBase(services) {}

  OniStatus initialize(oni::driver::DeviceConnectedCallback connected,
                       oni::driver::DeviceDisconnectedCallback disconnected,
                       oni::driver::DeviceStateChangedCallback changed, void* cookie) override {
    DriverBase::initialize(connected, disconnected, changed, cookie);
    try {
      config_ = ConfigFromEnvironment();
      if (!config_.scenario.empty()) {
        auto scenario = std::make_shared<const harness::Scenario>(
            harness::LoadScenario(config_.scenario, config_.overrides));
        for (size_t i = 0; i < scenario->cameras.size(); ++i) {
          const int index = static_cast<int>(i);
          sources::SourceCamera c;
          c.name = scenario->cameras[i].name;
          c.intrinsics = scenario->cameras[i].intrinsics;
          c.rate_hz = scenario->cameras[i].rate_hz;
          c.frames = harness::SimFrameSource::FrameCount(*scenario);
          Add(c, ScenarioFeed::UriOf(*scenario, index),
              [scenario, index] { return std::make_unique<ScenarioFeed>(scenario, index); });
        }
      } else if (!config_.dir.empty()) {
        const std::string dir = config_.dir;
        for (const auto& c : ReadRenderFolderCameras(dir)) {
          Add(c, DirFeed(dir, c).Uri(), [dir, c] { return std::make_unique<DirFeed>(dir, c); });
        }
      }
    } catch (const std::exception& e) {
      const std::string m = std::string("ArmsightSim: no simulated device: ") + e.what();
      getServices().errorLoggerAppend("%s", m.c_str());
      getServices().log(3, __FILE__, __LINE__, "ArmsightSim", m.c_str());
      cameras_.clear();
      return ONI_STATUS_OK;  // the other drivers' devices stay usable
    }
    for (const auto& c : cameras_) deviceConnected(&c->info);
    return ONI_STATUS_OK;
  }

  oni::driver::DeviceBase* deviceOpen(const char* uri, const char* /*mode*/) override {
    try {
      for (const auto& c : cameras_) {
        if (std::string(c->info.uri) == uri)
          return new SimDevice(c->camera, c->make_feed, config_, getServices());
      }
      getServices().errorLoggerAppend("ArmsightSim: no device %s", uri);
    } catch (const std::exception& e) {
      getServices().errorLoggerAppend("ArmsightSim: cannot open %s: %s", uri, e.what());
    }
    return nullptr;
  }

  void deviceClose(oni::driver::DeviceBase* device) override { delete device; }

  OniStatus tryDevice(const char* uri) override {
    for (const auto& c : cameras_) {
      if (std::string(c->info.uri) == uri) return ONI_STATUS_OK;
    }
    return ONI_STATUS_ERROR;
  }

  void shutdown() override { cameras_.clear(); }

 private:
  void Add(const sources::SourceCamera& camera, const std::string& uri,
           SimDepthStream::FeedFactory make_feed) {
    auto c = std::make_unique<Camera>();
    std::snprintf(c->info.uri, sizeof(c->info.uri), "%s", uri.c_str());
    std::snprintf(c->info.name, sizeof(c->info.name), "%s", camera.name.c_str());
    std::snprintf(c->info.vendor, sizeof(c->info.vendor), "armsight");
    c->camera = camera;
    c->make_feed = std::move(make_feed);
    cameras_.push_back(std::move(c));
  }

  SimDriverConfig config_;
  std::vector<std::unique_ptr<Camera>> cameras_;  // stable addresses: OpenNI2 keeps the infos
};

}  // namespace
}  // namespace armsight::openni2_driver

ONI_EXPORT_DRIVER(armsight::openni2_driver::SimDriver)
