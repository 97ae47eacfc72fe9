// `dir:` on a TUM RGB-D benchmark folder (sources/tum_rgbd_source.hpp): depth.txt's frames in
// order with its time stamps, 5000 per metre read exactly, intrinsics from camera_info.yaml or
// --camera-info, and every kind of bad input named with file and line.
#include "sources/dir_frame_source.hpp"
#include "sources/source_uri.hpp"
#include "sources/tum_rgbd_source.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace armsight::sources {
namespace {
namespace fs = std::filesystem;
using test::TempDir;
using test::WriteText;

using test::ExpectThrow;

constexpr int kW = 32, kH = 24;

void WriteInfo(const std::string& path, int w = kW, int h = kH) {
  std::ostringstream s;
  s << "image_width: " << w << "\nimage_height: " << h
    << "\ncamera_name: cam\ncamera_matrix:\n  rows: 3\n  cols: 3\n"
    << "  data: [525, 0, 15.5, 0, 525, 11.5, 0, 0, 1]\ndistortion_model: plumb_bob\n"
    << "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n";
  WriteText(path, s.str());
}

/// The depth of pixel (u, v) in frame k, m: 0.8 m + 0.2 mm steps (pixel (0, 0) invalid).
double Metres(int u, int v, int k) {
  return u == 0 && v == 0 ? 0.0 : 0.8 + 0.0002 * (u + 7 * v + 13 * k);
}

/// The PNG of frame k: Metres() at 5000 per metre (exact integers: 4000 + u + 7 v + 13 k).
void WriteTumDepth(const std::string& path, int k) {
  cv::Mat img(kH, kW, CV_16UC1);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u)
      img.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::lround(Metres(u, v, k) * 5000));
  }
  ASSERT_TRUE(cv::imwrite(path, img));
}

const char* const kStamps[] = {"1305031102.160407", "1305031102.194330", "1305031102.226738"};

/// A TUM-layout folder: depth.txt with the benchmark's three comment lines, three PNGs, rgb.txt
/// and groundtruth.txt (not read), and camera_info.yaml when `info`.
fs::path WriteTum(const TempDir& dir, const std::string& name = "rgbd_dataset_freiburg1_xyz",
                  bool info = true) {
  const fs::path root = dir.path() / name;
  std::string list =
      "# depth maps\n# file: 'rgbd_dataset_freiburg1_xyz.bag'\n# timestamp filename\n";
  for (int k = 0; k < 3; ++k) {
    const std::string file = std::string("depth/") + kStamps[k] + ".png";
    fs::create_directories(root / "depth");
    WriteTumDepth((root / file).string(), k);
    list += std::string(kStamps[k]) + " " + file + "\n";
  }
  WriteText((root / "depth.txt").string(), list);
  WriteText((root / "rgb.txt").string(),
            "# color images\n1305031102.175304 rgb/1305031102.175304.png\n");
  WriteText((root / "groundtruth.txt").string(),
            "# ground truth trajectory\n1305031098.6659 1.3563 0.6305 1.6380 0.6132 0.5962 -0.3311 "
            "-0.3986\n");
  if (info) WriteInfo((root / "camera_info.yaml").string());
  return root;
}

TEST(TumRgbd, FramesInDepthTxtOrderWithItsTimeStampsAndExactMetres) {
  TempDir dir;
  const fs::path root = WriteTum(dir);
  std::unique_ptr<FrameSource> s = OpenFrameSource("dir:" + root.string());
  EXPECT_EQ(s->Describe(), "dir:" + root.string());
  ASSERT_EQ(s->Cameras().size(), 1u);
  const SourceCamera& c = s->Cameras().front();
  EXPECT_EQ(c.name, "rgbd_dataset_freiburg1_xyz");
  EXPECT_EQ(c.frames, 3);
  EXPECT_FALSE(c.has_extrinsics);  // a real camera: its pose comes from --rig
  EXPECT_EQ(c.intrinsics.width, kW);
  EXPECT_EQ(c.intrinsics.fx, 525);
  EXPECT_NEAR(c.rate_hz, 2 / (1305031102.226738 - 1305031102.160407), 1e-6);
  const double times[] = {1305031102.160407, 1305031102.194330, 1305031102.226738};
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(s->PeekTime());
    EXPECT_EQ(*s->PeekTime(), times[k]);
    const std::optional<FrameSet> set = s->Next();
    ASSERT_TRUE(set);
    EXPECT_EQ(set->index, k);
    EXPECT_EQ(set->time, times[k]);  // absolute, as depth.txt has it
    ASSERT_EQ(set->frames.size(), 1u);
    const DepthFrame& f = set->frames[0];
    EXPECT_EQ(f.camera, "rgbd_dataset_freiburg1_xyz");
    EXPECT_EQ(f.time, times[k]);
    ASSERT_EQ(f.depth.size(), static_cast<size_t>(kW * kH));
    for (int v = 0; v < kH; ++v) {
      for (int u = 0; u < kW; ++u) {
        const float z = f.depth[static_cast<size_t>(v * kW + u)];
        const long sample = std::lround(Metres(u, v, k) * 5000);
        EXPECT_EQ(z, static_cast<float>(sample / 5000.0))
            << u << "," << v;  // exactly the sample / 5000
        EXPECT_NEAR(z, Metres(u, v, k), 1e-6);
      }
    }
  }
  EXPECT_FALSE(s->PeekTime());
  EXPECT_FALSE(s->Next());
  // start_frame skips lines of frames (the comments do not count).
  SourceOptions o;
  o.start_frame = 2;
  s = OpenDirSource(root.string(), o);
  EXPECT_EQ(s->Cameras().front().frames, 1);
  EXPECT_EQ(s->Next()->index, 2);
}

TEST(TumRgbd, IntrinsicsFromCameraInfoYamlOrCameraInfoOptionElseAClearError) {
  TempDir dir;
  const fs::path root = WriteTum(dir, "fr1 xyz (copy)", false);
  // The folder's name, made a safe camera name.
  const std::string name = "fr1_xyz__copy_";
  EXPECT_EQ(ExpectThrow([&] { OpenDirSource(root.string()); }),
            "dir:" + root.string() +
                ": a TUM RGB-D sequence (depth.txt) without intrinsics: put a camera_info.yaml "
                "(ROS format) "
                "into the folder or pass --camera-info " +
                name + "=FILE (the sequences' intrinsics differ: freiburg1, 2, 3)");
  WriteInfo(dir / "fr1.yaml");
  SourceOptions o;
  o.camera_info[name] = dir / "fr1.yaml";
  std::unique_ptr<FrameSource> s = OpenDirSource(root.string(), o);
  EXPECT_EQ(s->Cameras().front().name, name);
  EXPECT_EQ(s->Cameras().front().intrinsics.fx, 525);
  EXPECT_EQ(s->Next()->frames[0].intrinsics.cx, 15.5);
}

TEST(TumRgbd, BadInputNamesFileAndLine) {
  TempDir dir;
  const fs::path root = WriteTum(dir);
  const std::string list = (root / "depth.txt").string();
  const std::string head = "# depth maps\n# timestamp filename\n";
  const auto error = [&](const std::string& text) {
    WriteText(list, text);
    return ExpectThrow([&] { OpenDirSource(root.string()); });
  };
  EXPECT_EQ(error(head + "1305031102.160407 depth/1305031102.160407.png\n1305031102.194330\n"),
            list + ":4: expected 'timestamp filename', got '1305031102.194330'");
  EXPECT_EQ(error(head + "1305031102.160407 depth/1305031102.160407.png extra\n"),
            list +
                ":3: expected 'timestamp filename', got '1305031102.160407 "
                "depth/1305031102.160407.png extra'");
  EXPECT_EQ(error(head + "1305031102.16x depth/1305031102.160407.png\n"),
            list + ":3: time stamp '1305031102.16x' is not a number");
  EXPECT_EQ(error(head + "nan depth/1305031102.160407.png\n"),
            list + ":3: time stamp 'nan' is not a number");
  EXPECT_EQ(error(head + "1305031102.194330 depth/1305031102.194330.png\n\n1305031102.160407 "
                         "depth/1305031102.160407.png\n"),
            list + ":5: time stamp 1305031102.160407 is not after the one on line 3");
  EXPECT_EQ(
      error(head + "1305031102.160407 depth/1305031102.160407.png\n1305031102.2 depth/gone.png\n"),
      list + ":4: " + (root / "depth/gone.png").string() + ": no such file");
  EXPECT_EQ(error(head), list + ": no frames (every line is empty or a # comment)");
  // Frame 1 8-bit, frame 2 the wrong size: named when read, with depth.txt's line.
  WriteText(list, head +
                      "1305031102.160407 depth/1305031102.160407.png\n1305031102.194330 "
                      "depth/1305031102.194330.png\n"
                      "1305031102.226738 depth/1305031102.226738.png\n");
  ASSERT_TRUE(cv::imwrite((root / "depth/1305031102.194330.png").string(),
                          cv::Mat(kH, kW, CV_8UC1, cv::Scalar(9))));
  ASSERT_TRUE(cv::imwrite((root / "depth/1305031102.226738.png").string(),
                          cv::Mat(10, 12, CV_16UC1, cv::Scalar(5000))));
  std::unique_ptr<FrameSource> s = OpenDirSource(root.string());
  EXPECT_TRUE(s->Next());
  EXPECT_EQ(ExpectThrow([&] { s->Next(); }),
            list + ":4: " + (root / "depth/1305031102.194330.png").string() +
                ": expected a 16-bit single-channel depth PNG (5000 per metre), got 8-bit with 1 "
                "channel(s)");
  EXPECT_EQ(ExpectThrow([&] { s->Next(); }),
            list + ":5: " + (root / "depth/1305031102.226738.png").string() +
                ": image is 12x10, the camera's camera_info says 32x24");
}

}  // namespace
}  // namespace armsight::sources
