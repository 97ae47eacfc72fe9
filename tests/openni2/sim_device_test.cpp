// The simulated OpenNI2 device as any OpenNI2 program sees it.
#include "sim_env.hpp"

#include "robots/camera.hpp"

#include <OpenNI.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace armsight {
namespace {

TEST(SimDevice, ListsOneDevicePerCameraWithItsModeAndFieldOfView) {
  test::UseSimDevice();
  const harness::Scenario s = test::LoadSimScenario();
  ASSERT_EQ(openni::OpenNI::initialize(), openni::STATUS_OK) << openni::OpenNI::getExtendedError();
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  ASSERT_EQ(list.getSize(), static_cast<int>(s.cameras.size()));
  for (int i = 0; i < list.getSize(); ++i) {
    const auto& c = s.cameras[static_cast<size_t>(i)];
    EXPECT_EQ(std::string(list[i].getUri()), test::SimUri(c.name));
    EXPECT_EQ(std::string(list[i].getName()), c.name);
    EXPECT_EQ(std::string(list[i].getVendor()), "armsight");
    openni::Device d;
    ASSERT_EQ(d.open(list[i].getUri()), openni::STATUS_OK) << openni::OpenNI::getExtendedError();
    char serial[ONI_MAX_STR] = {};
    int size = sizeof(serial);
    ASSERT_EQ(d.getProperty(openni::DEVICE_PROPERTY_SERIAL_NUMBER, serial, &size),
              openni::STATUS_OK);
    EXPECT_EQ(std::string(serial), c.name);
    EXPECT_FALSE(d.hasSensor(openni::SENSOR_COLOR));
    const openni::SensorInfo* info = d.getSensorInfo(openni::SENSOR_DEPTH);
    ASSERT_NE(info, nullptr);
    ASSERT_EQ(info->getSupportedVideoModes().getSize(), 1);
    const openni::VideoMode& m = info->getSupportedVideoModes()[0];
    EXPECT_EQ(m.getResolutionX(), c.intrinsics.width);
    EXPECT_EQ(m.getResolutionY(), c.intrinsics.height);
    EXPECT_EQ(m.getFps(), 60);
    EXPECT_EQ(m.getPixelFormat(), openni::PIXEL_FORMAT_DEPTH_1_MM);
    openni::VideoStream depth;
    ASSERT_EQ(depth.create(d, openni::SENSOR_DEPTH), openni::STATUS_OK);
    EXPECT_NEAR(depth.getHorizontalFieldOfView(), HorizontalFov(c.intrinsics), 1e-6);
    EXPECT_NEAR(depth.getVerticalFieldOfView(), VerticalFov(c.intrinsics), 1e-6);
    EXPECT_EQ(depth.getMaxPixelValue(), 65535);
    EXPECT_EQ(depth.setMirroringEnabled(false), openni::STATUS_OK);
    depth.destroy();
    d.close();
  }
  openni::OpenNI::shutdown();
}

// Real time (speed 1): frames at the camera's rate in wall time, indices and sim times in order.
TEST(SimDevice, RealTimeDeliversAtTheCameraRate) {
  test::UseSimDevice();
  ASSERT_EQ(openni::OpenNI::initialize(), openni::STATUS_OK);
  openni::Device d;
  ASSERT_EQ(d.open(test::SimUri("r200_front").c_str()), openni::STATUS_OK);
  openni::VideoStream depth;
  ASSERT_EQ(depth.create(d, openni::SENSOR_DEPTH), openni::STATUS_OK);
  ASSERT_EQ(depth.start(), openni::STATUS_OK);
  const auto t0 = std::chrono::steady_clock::now();
  int last = -1;
  for (int k = 0; k < 3; ++k) {
    openni::VideoFrameRef f;
    ASSERT_EQ(depth.readFrame(&f), openni::STATUS_OK);
    EXPECT_GT(f.getFrameIndex(), last);
    last = f.getFrameIndex();
    EXPECT_EQ(f.getTimestamp(),
              static_cast<uint64_t>(std::llround(f.getFrameIndex() / 60.0 * 1e6)));
  }
  // Frame 2 is not due before 2/60 s.
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
            2 / 60.0 - 0.005);
  depth.destroy();
  d.close();
  openni::OpenNI::shutdown();
}

}  // namespace
}  // namespace armsight
