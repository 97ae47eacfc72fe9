#include "harness/outputs/camera_frame_files.hpp"
#include "test_util.hpp"
#include "sources/camera_info.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {

// Errors: tests/tracker/frame_source_test.cpp.
TEST(CameraInfo, ReadsWhatRenderWrites) {
  test::TempDir tmp;
  CameraIntrinsics K;
  K.width = 628;
  K.height = 468;
  K.fx = 612.25;
  K.fy = 611.5;
  K.cx = 313.75;
  K.cy = 233.125;
  K.distortion = {0.1, -0.02, 0.001, -0.002, 0.003};
  harness::WriteCameraInfo(tmp / "c.yaml", "cam_a", K);
  std::string name;
  const CameraIntrinsics R = sources::ReadCameraInfo(tmp / "c.yaml", &name);
  EXPECT_EQ(name, "cam_a");
  EXPECT_EQ(R.width, 628);
  EXPECT_EQ(R.height, 468);
  EXPECT_DOUBLE_EQ(R.fx, 612.25);
  EXPECT_DOUBLE_EQ(R.fy, 611.5);
  EXPECT_DOUBLE_EQ(R.cx, 313.75);
  EXPECT_DOUBLE_EQ(R.cy, 233.125);
  EXPECT_DOUBLE_EQ(R.distortion.k1, 0.1);
  EXPECT_DOUBLE_EQ(R.distortion.k2, -0.02);
  EXPECT_DOUBLE_EQ(R.distortion.p1, 0.001);
  EXPECT_DOUBLE_EQ(R.distortion.p2, -0.002);
  EXPECT_DOUBLE_EQ(R.distortion.k3, 0.003);
}

}  // namespace
}  // namespace armsight
