// tracker's openni2: source on the simulated device: the frames, the errors.
#include "frame_check.hpp"
#include "sim_env.hpp"

#include "harness/outputs/camera_frame_files.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "sources/openni2_frame_source.hpp"
#include "sources/source_uri.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace armsight {
namespace {

using test::ErrorOf;

// Every frame of both devices, exactly once, equal to what `armsight run` tracks (SimFrameSource).
TEST(OpenNI2Source, AnyGivesEveryFrameOfEveryCameraAsTheSimulatorRendersIt) {
  test::UseSimDevice();
  const harness::Scenario s = test::LoadSimScenario();
  harness::SimFrameSource sim(s);
  ASSERT_EQ(sim.frames(), test::kSimFrames);
  sources::SourceOptions o;
  o.speed = 0;
  auto source = sources::OpenFrameSource("openni2:any", o);
  EXPECT_EQ(source->Describe(), "openni2:any");
  ASSERT_EQ(source->Cameras().size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const auto& c = source->Cameras()[i];
    EXPECT_EQ(c.name, s.cameras[i].name);
    EXPECT_EQ(c.rate_hz, 60);
    EXPECT_FALSE(c.has_extrinsics);
    // Intrinsics from the field of view: the scenario's (centred principal point, float FOV).
    EXPECT_NEAR(c.intrinsics.fx, s.cameras[i].intrinsics.fx, 1e-3 * s.cameras[i].intrinsics.fx);
    EXPECT_NEAR(c.intrinsics.fy, s.cameras[i].intrinsics.fy, 1e-3 * s.cameras[i].intrinsics.fy);
    EXPECT_DOUBLE_EQ(c.intrinsics.cx, (c.intrinsics.width - 1) / 2.0);
  }
  for (long k = 0; k < test::kSimFrames; ++k) {
    const std::optional<tracker::FrameSet> got = source->Next();
    const std::optional<tracker::FrameSet> want = sim.Next();
    ASSERT_TRUE(got && want) << "frame " << k;
    EXPECT_EQ(got->index, k);
    EXPECT_NEAR(got->time, want->time, 1e-6);
    ASSERT_EQ(got->frames.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(got->frames[i].camera, want->frames[i].camera);
      EXPECT_NEAR(got->frames[i].time, want->frames[i].time, 1e-6);
      test::ExpectSameDepthWithinQuantisation(got->frames[i], want->frames[i]);
    }
  }
}

TEST(OpenNI2Source, DeviceThatStopsDeliveringFailsNamingTheSource) {
  test::UseSimDevice("3");
  sources::SourceOptions o;
  o.speed = 0;
  o.timeout_s = test::Allowance(1);
  auto source = sources::OpenFrameSource("openni2:any", o);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(source->Next().has_value());
  const std::string e = ErrorOf([&] { source->Next(); });
  EXPECT_NE(e.find("openni2:any: no frame for " + test::AllowanceArg(1) + " s after frame 2"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("(the device stopped delivering)"), std::string::npos) << e;
}

TEST(OpenNI2Source, NoDeviceNamesTheDriversFolderAndTheEnvScript) {
  test::UseNoSimDevice();
  const std::string e = ErrorOf([] { sources::OpenFrameSource("openni2:"); });
  EXPECT_NE(e.find("openni2:: no OpenNI2 device connected"), std::string::npos) << e;
  EXPECT_NE(e.find("OpenNI2/Drivers"), std::string::npos) << e;
  EXPECT_NE(e.find("tools/openni2-env.sh"), std::string::npos) << e;
}

TEST(OpenNI2Source, UnknownDeviceUriListsTheConnectedOnes) {
  test::UseSimDevice();
  const std::string e =
      ErrorOf([] { sources::OpenFrameSource("openni2:armsight-sim://nothing#here"); });
  EXPECT_NE(e.find("no OpenNI2 device 'armsight-sim://nothing#here'"), std::string::npos) << e;
  EXPECT_NE(e.find(test::SimUri("r200_front")), std::string::npos) << e;
  EXPECT_NE(e.find(test::SimUri("r200_left")), std::string::npos) << e;
}

TEST(OpenNI2Source, OneDeviceByUriAndAModeItDoesNotHave) {
  test::UseSimDevice();
  sources::SourceOptions o;
  o.speed = 0;
  auto source = sources::OpenFrameSource("openni2:" + test::SimUri("r200_left"), o);
  ASSERT_EQ(source->Cameras().size(), 1u);
  EXPECT_EQ(source->Cameras()[0].name, "r200_left");
  const auto set = source->Next();
  ASSERT_TRUE(set);
  EXPECT_EQ(set->index, 0);
  source.reset();
  o.width = 1920;
  o.height = 1080;
  const std::string e =
      ErrorOf([&] { sources::OpenFrameSource("openni2:" + test::SimUri("r200_left"), o); });
  EXPECT_NE(e.find("has no depth mode 1920x1080"), std::string::npos) << e;
  EXPECT_NE(e.find("its modes: "), std::string::npos) << e;
  EXPECT_NE(e.find("@60 DEPTH_1_MM"), std::string::npos) << e;
}

TEST(OpenNI2Source, UnknownDepthUnitIsAnError) {
  test::UseSimDevice(nullptr, "shift");
  const std::string e = ErrorOf([] { sources::OpenFrameSource("openni2:"); });
  EXPECT_NE(e.find("openni2:: camera 'r200_front' delivers SHIFT_9_2, not a depth unit"),
            std::string::npos)
      << e;
}

// A device reporting depth in 100 um units: read in metres, ten times finer than millimetres.
TEST(OpenNI2Source, DepthIn100MicrometreUnitsIsHonoured) {
  test::UseSimDevice(nullptr, "depth_100_um");
  const harness::Scenario s = test::LoadSimScenario();
  harness::SimFrameSource sim(s, {0});
  sources::SourceOptions o;
  o.speed = 0;
  auto source = sources::OpenFrameSource("openni2:", o);
  const tracker::FrameSet got = *source->Next();
  const tracker::FrameSet want = *sim.Next();
  ASSERT_EQ(got.frames[0].depth.size(), want.frames[0].depth.size());
  double worst = 0;
  long valid = 0;
  for (size_t i = 0; i < want.frames[0].depth.size(); ++i) {
    const float w = want.frames[0].depth[i], g = got.frames[0].depth[i];
    if (!(w > 0) || w > 6.5) continue;
    ++valid;
    worst = std::max(worst, std::abs(static_cast<double>(g) - w));
  }
  EXPECT_GT(valid, 10000);
  EXPECT_LE(worst, 0.05e-3 + 1e-7);  // half a 100 um step
  EXPECT_GT(worst, 1e-6);            // but quantised
}

TEST(OpenNI2Source, CameraInfoReplacesTheFieldOfViewIntrinsics) {
  test::UseSimDevice();
  test::TempDir tmp;
  const harness::Scenario s = test::LoadSimScenario();
  CameraIntrinsics K = s.cameras[0].intrinsics;
  K.fx *= 1.1;
  K.cx += 3.25;
  K.distortion.k1 = 0.01;
  harness::WriteCameraInfo(tmp / "front.yaml", "r200_front", K);
  sources::SourceOptions o;
  o.camera_info["r200_front"] = tmp / "front.yaml";
  auto source = sources::OpenFrameSource("openni2:any", o);
  EXPECT_DOUBLE_EQ(source->Cameras()[0].intrinsics.fx, K.fx);
  EXPECT_DOUBLE_EQ(source->Cameras()[0].intrinsics.cx, K.cx);
  EXPECT_DOUBLE_EQ(source->Cameras()[0].intrinsics.distortion.k1, 0.01);
  EXPECT_DOUBLE_EQ(source->Cameras()[1].intrinsics.cx, (K.width - 1) / 2.0);  // not overridden
}

TEST(SourceUri, UnknownSchemeListsTheValidOnes) {
  const std::string e = ErrorOf([] { sources::OpenFrameSource("usb:0"); });
  EXPECT_NE(e.find("source 'usb:0': unknown kind; expected openni2:[URI|any], oni:FILE, dir:PATH "
                   "or bag:FILE"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace armsight
