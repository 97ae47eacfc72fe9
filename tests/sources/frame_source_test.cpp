// Frame sources without the simulator: `dir:` folders (depth PNGs, camera_info.yaml,
// cameras.yaml, timestamps.csv) read back exactly, their bad input named, extrinsics applied
// from a rig by camera name, several sources combined, and URIs.
#include "sources/camera_info.hpp"
#include "sources/dir_frame_source.hpp"
#include "sources/frame_source.hpp"
#include "sources/source_uri.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>

namespace armsight::sources {
namespace {

using test::TempDir;
using test::WriteText;

using test::ExpectThrow;

void WriteInfo(const std::string& path, int w, int h, double fx = 300, double cx = 159.5) {
  std::ostringstream s;
  s << "image_width: " << w << "\nimage_height: " << h
    << "\ncamera_name: cam\ncamera_matrix:\n  rows: 3\n  cols: 3\n"
    << "  data: [" << fx << ", 0, " << cx
    << ", 0, 310, 119.5, 0, 0, 1]\ndistortion_model: plumb_bob\n"
    << "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0.1, -0.02, 0.001, 0.002, "
       "0.003]\n";
  WriteText(path, s.str());
}

/// A 16-bit mm PNG whose pixel (u, v) is 1000 + u + 7 v + 13 k mm, pixel (0, 0) invalid.
void WriteDepth(const std::string& path, int w, int h, int k) {
  cv::Mat img(h, w, CV_16UC1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u)
      img.at<std::uint16_t>(v, u) =
          static_cast<std::uint16_t>(u == 0 && v == 0 ? 0 : 1000 + u + 7 * v + 13 * k);
  }
  ASSERT_TRUE(cv::imwrite(path, img));
}

/// Two cameras, `frames` frames: b's folder name sorts before a's, cameras.yaml lists a first.
void WriteRecording(const std::filesystem::path& root, int frames, bool rig = true) {
  const auto dir = [&root](const std::string& rel) { return (root / rel).string(); };
  for (const char* cam : {"a", "b"}) {
    WriteInfo(dir(std::string(cam) + "/camera_info.yaml"), 32, 24);
    for (int k = 0; k < frames; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "/depth_%06d.png", k);
      WriteDepth(dir(std::string(cam) + name), 32, 24, k);
    }
  }
  WriteText(dir("a/timestamps.csv"),
            "frame,t\n0,0.5\n1,0.53333333333333333\n2,0.56666666666666665\n");
  if (rig) {
    WriteText(dir("cameras.yaml"),
              "cameras:\n  - name: b\n    rate_hz: 60\n    T_world_camera: {xyz: [1, 2, 3], "
              "quaternion_wxyz: [0, 0, 0, 1]}\n"
              "  - name: a\n    rate_hz: 30\n");
  }
}

TEST(CameraInfo, ReadsTheRosFormat) {
  TempDir dir;
  WriteInfo(dir / "ci.yaml", 640, 480, 525.5, 319.25);
  std::string name;
  const CameraIntrinsics K = ReadCameraInfo(dir / "ci.yaml", &name);
  EXPECT_EQ(name, "cam");
  EXPECT_EQ(K.width, 640);
  EXPECT_EQ(K.height, 480);
  EXPECT_DOUBLE_EQ(K.fx, 525.5);
  EXPECT_DOUBLE_EQ(K.fy, 310);
  EXPECT_DOUBLE_EQ(K.cx, 319.25);
  EXPECT_DOUBLE_EQ(K.cy, 119.5);
  EXPECT_DOUBLE_EQ(K.distortion.k1, 0.1);
  EXPECT_DOUBLE_EQ(K.distortion.p2, 0.002);
  EXPECT_DOUBLE_EQ(K.distortion.k3, 0.003);
}

TEST(CameraInfo, BadFilesAreNamed) {
  TempDir dir;
  EXPECT_EQ(ExpectThrow([&] { ReadCameraInfo(dir / "none.yaml"); }),
            "file not found: " + dir / "none.yaml");
  WriteText(dir / "short.yaml",
            "image_width: 640\nimage_height: 480\ncamera_matrix:\n  data: [1, 0, 2]\n");
  EXPECT_EQ(ExpectThrow([&] { ReadCameraInfo(dir / "short.yaml"); }),
            dir / "short.yaml" + ":4: camera_matrix.data: expected 9 numbers, got 3");
  WriteText(dir / "neg.yaml", "image_width: -640\nimage_height: 480\n");
  EXPECT_EQ(ExpectThrow([&] { ReadCameraInfo(dir / "neg.yaml"); }),
            dir / "neg.yaml" + ":1: image_width: expected an integer in (0, 2147483647], got -640");
  // Through the config layer: duplicate keys and values as every armsight config reports them.
  WriteText(dir / "dup.yaml", "image_width: 640\nimage_height: 480\nimage_width: 320\n");
  EXPECT_EQ(ExpectThrow([&] { ReadCameraInfo(dir / "dup.yaml"); }),
            dir / "dup.yaml" + ":3: image_width: duplicate key (first at line 1)");
  WriteText(dir / "nan.yaml",
            "image_width: 640\nimage_height: 480\ncamera_matrix:\n  data: [1, 0, .nan, 0, 1, 0, 0, "
            "0, 1]\n");
  EXPECT_EQ(ExpectThrow([&] { ReadCameraInfo(dir / "nan.yaml"); }),
            dir / "nan.yaml" + ":4: camera_matrix.data: expected a finite number, got '.nan'");
}

TEST(DirSource, ReadsFramesBackExactlyInTheRigsOrder) {
  TempDir dir;
  WriteRecording(dir.path(), 3);
  std::unique_ptr<FrameSource> s = OpenFrameSource("dir:" + dir.path().string());
  ASSERT_EQ(s->Cameras().size(), 2u);
  EXPECT_EQ(s->Cameras()[0].name, "b");  // cameras.yaml's order, not the folders'
  EXPECT_EQ(s->Cameras()[1].name, "a");
  EXPECT_TRUE(s->Cameras()[0].has_extrinsics);
  EXPECT_FALSE(s->Cameras()[1].has_extrinsics);
  EXPECT_NEAR(s->Cameras()[0].T_world_camera.translation().y(), 2.0, 1e-15);
  EXPECT_NEAR((s->Cameras()[0].T_world_camera.linear() -
               Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix())
                  .norm(),
              0, 1e-15);
  EXPECT_DOUBLE_EQ(s->Cameras()[1].intrinsics.fx, 300);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(s->PeekTime().value(), k / 60.0);  // camera b has no timestamps.csv: k / rate_hz
    const std::optional<FrameSet> set = s->Next();
    ASSERT_TRUE(set);
    EXPECT_EQ(set->index, k);
    ASSERT_EQ(set->frames.size(), 2u);
    EXPECT_EQ(set->frames[1].camera, "a");
    const std::vector<double> stamps{0.5, 0.53333333333333333, 0.56666666666666665};
    EXPECT_DOUBLE_EQ(set->frames[1].time, stamps[k]);
    for (const DepthFrame& f : set->frames) {
      ASSERT_EQ(f.depth.size(), 32u * 24u);
      EXPECT_EQ(f.depth[0], 0.0f);
      EXPECT_EQ(f.depth[5 + 32 * 3], static_cast<float>((1000 + 5 + 21 + 13 * k) * 1e-3));
    }
  }
  EXPECT_FALSE(s->PeekTime());
  EXPECT_FALSE(s->Next());
}

TEST(DirSource, WithoutARigTheFoldersAreTheCamerasAndStartFrameSeeks) {
  TempDir dir;
  WriteRecording(dir.path(), 3, false);
  SourceOptions o;
  o.start_frame = 2;
  std::unique_ptr<FrameSource> s = OpenDirSource(dir.path().string(), o);
  ASSERT_EQ(s->Cameras().size(), 2u);
  EXPECT_EQ(s->Cameras()[0].name, "a");
  EXPECT_TRUE(s->Skip());  // frame 2 passed over
  EXPECT_FALSE(s->Next());
  // One camera's folder alone.
  std::unique_ptr<FrameSource> one = OpenDirSource(dir / "b");
  ASSERT_EQ(one->Cameras().size(), 1u);
  EXPECT_EQ(one->Cameras()[0].name, "b");
  EXPECT_FLOAT_EQ(one->Next()->frames.front().depth[1], 1.001f);
}

TEST(DirSource, BadInputIsNamed) {
  TempDir dir;
  EXPECT_EQ(ExpectThrow([&] { OpenFrameSource("dir:" + (dir / "nope")); }),
            "dir:" + (dir / "nope") + ": no such folder");
  EXPECT_EQ(ExpectThrow([&] { OpenFrameSource("dir:" + dir.path().string()); }),
            "dir:" + dir.path().string() +
                ": no camera (expected cameras.yaml or sub-folders holding camera_info.yaml)");
  EXPECT_EQ(ExpectThrow([&] { OpenFrameSource("kinect:0"); }),
            "source 'kinect:0': unknown kind; expected openni2:[URI|any], oni:FILE, dir:PATH or "
            "bag:FILE");
  WriteRecording(dir.path(), 3);
  // cameras.yaml through the config layer: a duplicate key and a bad value name key and line.
  const std::string rig = dir / "cameras.yaml";
  WriteText(rig, "cameras:\n  - name: b\n    rate_hz: 60\n    rate_hz: 30\n");
  EXPECT_EQ(ExpectThrow([&] { OpenDirSource(dir.path().string()); }),
            rig + ":4: cameras[0].rate_hz: duplicate key (first at line 3)");
  WriteText(
      rig,
      "cameras:\n  - name: b\n    T_world_camera: {xyz: [1, 2], quaternion_wxyz: [1, 0, 0, 0]}\n");
  EXPECT_EQ(ExpectThrow([&] { OpenDirSource(dir.path().string()); }),
            rig + ":3: cameras[0].T_world_camera.xyz: expected 3 values, got 2");
  WriteRecording(dir.path(), 3);
  SourceOptions o;
  o.start_frame = 3;
  EXPECT_EQ(ExpectThrow([&] { OpenDirSource(dir.path().string(), o); }),
            "dir:" + dir.path().string() + ": start frame 3 is out of range 0..2");
  // Frame 1 of camera a: an 8-bit colour PNG; frame 2 of b: the wrong size.
  ASSERT_TRUE(
      cv::imwrite(dir / "a/depth_000001.png", cv::Mat(24, 32, CV_8UC3, cv::Scalar(1, 2, 3))));
  cv::Mat small(10, 12, CV_16UC1, cv::Scalar(1000));
  ASSERT_TRUE(cv::imwrite(dir / "b/depth_000002.png", small));
  std::unique_ptr<FrameSource> s = OpenDirSource(dir.path().string());
  EXPECT_TRUE(s->Next());
  EXPECT_EQ(ExpectThrow([&] { s->Next(); }), dir / "a/depth_000001.png" +
                                                 ": expected a 16-bit single-channel depth PNG "
                                                 "(millimetres), got 8-bit with 3 channel(s)");
  EXPECT_EQ(ExpectThrow([&] { s->Next(); }),
            dir / "b/depth_000002.png" + ": image is 12x10, the camera's camera_info says 32x24");
  WriteText(dir / "a/timestamps.csv", "frame,t\n0,0.5\n7,0.6\n");
  EXPECT_EQ(ExpectThrow([&] { OpenDirSource(dir.path().string()); }),
            dir / "a/timestamps.csv" + ":3: expected 'frame,t' for frame 1");
}

TEST(FrameSources, ExtrinsicsComeFromARigByNameAndAMissingCameraNamesBothSides) {
  TempDir dir;
  WriteRecording(dir.path(), 2);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.5, 0, 1);
  std::unique_ptr<FrameSource> s = ApplyExtrinsics(OpenDirSource(dir.path().string()),
                                                   {{"a", T}, {"b", T.inverse()}}, "rig r.yaml");
  EXPECT_TRUE(s->Cameras()[1].has_extrinsics);
  const FrameSet set = *s->Next();
  EXPECT_EQ(set.frames[1].T_world_camera.translation(), T.translation());
  EXPECT_EQ(set.frames[0].T_world_camera.translation(), T.inverse().translation());
  EXPECT_EQ(
      ExpectThrow([&] {
        ApplyExtrinsics(OpenDirSource(dir.path().string()), {{"a", T}, {"c", T}}, "rig r.yaml");
      }),
      "rig r.yaml has no camera 'b' of the source dir:" + dir.path().string() +
          " (the source's cameras: b, a; the rig's: a, c)");
}

TEST(FrameSources, CombinedSourcesJoinTheirCamerasAndEndTogether) {
  TempDir dir;
  const std::string one = dir / "one", two = dir / "two";
  WriteRecording(one, 3, false);
  WriteRecording(two, 2, false);
  std::vector<std::unique_ptr<FrameSource>> v;
  v.push_back(OpenDirSource(one + "/a"));
  v.push_back(OpenDirSource(two + "/b"));
  std::unique_ptr<FrameSource> s = CombineSources(std::move(v));
  ASSERT_EQ(s->Cameras().size(), 2u);
  EXPECT_EQ(s->Describe(), "dir:" + one + "/a + dir:" + two + "/b");
  EXPECT_EQ(s->Next()->frames.size(), 2u);
  EXPECT_TRUE(s->Next());
  EXPECT_FALSE(s->Next());  // the second source has 2 frames
  std::vector<std::unique_ptr<FrameSource>> dup;
  dup.push_back(OpenDirSource(one + "/a"));
  dup.push_back(OpenDirSource(two + "/a"));
  EXPECT_NE(ExpectThrow([&] {
              CombineSources(std::move(dup));
            }).find("two sources have a camera named 'a'"),
            std::string::npos);
}

}  // namespace
}  // namespace armsight::sources
