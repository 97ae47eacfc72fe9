// ROS 1 bags in and out (bags/, harness/outputs/bag_export.hpp, sources/bag_frame_source.hpp,
// harness/pipeline/bag_truth.hpp): a render's and a run's bag read by python3-rosbag (ROS's own
// client) and compared with the PNGs and the rig; a run's bag tracked through `bag:` against the
// run (32FC1: the same estimates; 16UC1: the render's, tracked through `dir:`); a bag written by
// hand with the rosbag Python API (unsynchronised cameras, a tf chain, encoders on their own clock)
// tracked and scored; and bad bags, each with its message.
#include "harness/pipeline/bag_truth.hpp"
#include "harness/jobs/render_job.hpp"
#include "harness/jobs/run_job.hpp"
#include "harness/jobs/track_job.hpp"
#include "robots/kinematics.hpp"
#include "sources/source_uri.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace armsight::harness {
namespace {

namespace fs = std::filesystem;
using test::ErrorOf;
using test::ReadText;
using test::RunCommand;
using test::TempDir;

std::string Python() { return "/usr/bin/python3 "; }
std::string Script(const std::string& name) { return test::SourceDir() + "/tests/tools/" + name; }

/// The paper scenario for 0.25 s (16 frames at 60 Hz, two R200), rendered with --bag once,
/// run with --bag (16UC1 and 32FC1) once.
class Bags : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    scenario_ = new Scenario(LoadScenario(test::PaperScenario(), {"duration_s=0.25"}));
    RenderOptions r;
    r.frames = 16;
    r.bag.path = *dir_ / "render.bag";
    RenderScenario(*scenario_, r, *dir_ / "render");
  }
  static const RunSummary& Run(bags::DepthEncoding e) {
    RunSummary*& run = e == bags::DepthEncoding::kMono16Mm ? run16_ : run32_;
    if (!run) {
      RunOptions o;
      o.overlays = 0;
      o.bag.path = RunBag(e);
      o.bag.encoding = e;
      run = new RunSummary(RunScenario(*scenario_, RunDir(e), o));
    }
    return *run;
  }
  static std::string RunBag(bags::DepthEncoding e) {
    return *dir_ / (std::string("run_") + bags::EncodingName(e) + ".bag");
  }
  static std::string RunDir(bags::DepthEncoding e) {
    return *dir_ / (std::string("run_") + bags::EncodingName(e));
  }
  static TrackSummary Track(const std::string& uri, const std::string& out, TrackOptions o = {}) {
    o.sources = {uri};
    o.overlays = 0;
    return TrackSources(o, *dir_ / out);
  }
  /// A bag written by hand (tests/tools/make_fixture_bag.py, the rosbag Python API) from the
  /// render.
  static std::string Fixture(const std::string& mode) {
    const std::string bag = *dir_ / ("fixture_" + mode + ".bag");
    const auto r = RunCommand(Python() + Script("make_fixture_bag.py") + " " + (*dir_ / "render") +
                              " " + bag + " " + mode);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return bag;
  }
  static void TearDownTestSuite() {
    delete run16_;
    delete run32_;
    delete scenario_;
    delete dir_;
  }
  static TempDir* dir_;
  static Scenario* scenario_;
  static RunSummary *run16_, *run32_;
};
TempDir* Bags::dir_ = nullptr;
Scenario* Bags::scenario_ = nullptr;
RunSummary* Bags::run16_ = nullptr;
RunSummary* Bags::run32_ = nullptr;

nlohmann::json PythonCheck(const std::string& bag, const std::string& raw_topic = "",
                           const std::string& raw_out = "") {
  const auto r = RunCommand(Python() + Script("bag_check.py") + " " + bag +
                            (raw_topic.empty() ? "" : " --raw-image " + raw_topic + " " + raw_out));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST_F(Bags, TheRendersBagOpensInPythonRosbagWithTheTopicsTheRigAndThePngs) {
  const std::string raw = *dir_ / "front_raw.bin";
  const nlohmann::json j = PythonCheck(*dir_ / "render.bag", "/r200_front/depth/image_raw", raw);
  const auto& t = j["topics"];
  for (const auto& c : scenario_->cameras) {
    EXPECT_EQ(t["/" + c.name + "/depth/image_raw"]["type"], "sensor_msgs/Image") << c.name;
    EXPECT_EQ(t["/" + c.name + "/depth/image_raw"]["count"], 16) << c.name;
    EXPECT_EQ(t["/" + c.name + "/depth/camera_info"]["type"], "sensor_msgs/CameraInfo");
    EXPECT_EQ(t["/" + c.name + "/depth/camera_info"]["count"], 16);
    EXPECT_EQ(j["frame_ids"]["/" + c.name + "/depth/image_raw"], c.name + "_depth_optical_frame");
    const auto& ci = j["camera_info"]["/" + c.name + "/depth/camera_info"];
    EXPECT_EQ(ci["width"], c.intrinsics.width);
    EXPECT_EQ(ci["K"][0].get<double>(), c.intrinsics.fx);
    EXPECT_EQ(ci["K"][2].get<double>(), c.intrinsics.cx);
    EXPECT_EQ(ci["K"][4].get<double>(), c.intrinsics.fy);
    EXPECT_EQ(ci["K"][5].get<double>(), c.intrinsics.cy);
    EXPECT_EQ(ci["model"], "plumb_bob");
  }
  EXPECT_EQ(t["/joint_states"]["type"], "sensor_msgs/JointState");
  EXPECT_EQ(t["/joint_states"]["count"], 16);  // both cameras capture at each instant: one message
  EXPECT_EQ(t["/armsight/cloud"]["type"], "sensor_msgs/PointCloud2");
  EXPECT_EQ(t["/armsight/cloud"]["count"], 16);
  EXPECT_EQ(t["/tf_static"]["type"], "tf2_msgs/TFMessage");
  EXPECT_EQ(t["/tf_static"]["count"], 1);
  EXPECT_EQ(t["/armsight/info"]["type"], "std_msgs/String");
  // The extrinsics: base_link -> CAMERA_depth_optical_frame as the rig has them.
  ASSERT_EQ(j["tf_static"].size(), scenario_->cameras.size());
  for (size_t i = 0; i < scenario_->cameras.size(); ++i) {
    const auto& tf = j["tf_static"][i];
    const sim::CameraConfig& c = scenario_->cameras[i];
    EXPECT_EQ(tf["parent"], "base_link");
    EXPECT_EQ(tf["child"], c.name + "_depth_optical_frame");
    const Eigen::Quaterniond q(tf["xyzw"][3].get<double>(), tf["xyzw"][0].get<double>(),
                               tf["xyzw"][1].get<double>(), tf["xyzw"][2].get<double>());
    EXPECT_NEAR((q.toRotationMatrix() - c.T_world_camera.linear()).norm(), 0, 1e-12);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(tf["xyz"][k].get<double>(), c.T_world_camera.translation()[k], 1e-15);
  }
  // The true joints, radians by ROS-I name, at frame 0 as truth.csv has them in degrees.
  const auto& js = j["joint_states"];
  const auto truth = test::ReadCsv(*dir_ / "render/truth.csv");
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(js["names"][i], "joint_" + std::to_string(i + 1));
    EXPECT_NEAR(js["position"][i].get<double>(), std::stod(truth[1][3 + i]) * M_PI / 180, 1e-12)
        << "joint " << i + 1;
  }
  // One depth image decoded by python3-rosbag, sample for sample the PNG.
  EXPECT_EQ(j["image"]["encoding"], "16UC1");
  const cv::Mat png =
      cv::imread(*dir_ / "render/r200_front/depth_000000.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.type(), CV_16UC1);
  const std::string bytes = ReadText(raw);
  ASSERT_EQ(bytes.size(), static_cast<size_t>(png.rows) * png.cols * 2);
  long differ = 0, valid = 0;
  for (int v = 0; v < png.rows; ++v) {
    for (int u = 0; u < png.cols; ++u) {
      const size_t k = (static_cast<size_t>(v) * png.cols + u) * 2;
      const std::uint16_t b =
          static_cast<std::uint8_t>(bytes[k]) |
          static_cast<std::uint16_t>(static_cast<std::uint8_t>(bytes[k + 1]) << 8);
      differ += b != png.at<std::uint16_t>(v, u);
      valid += b > 0;
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(valid, png.rows * png.cols / 10);
}

TEST_F(Bags, A32FC1RunBagTrackedThroughBagIsTheRunItself) {
  const RunSummary& run = Run(bags::DepthEncoding::kFloat32M);
  // The scenario's tracker settings, which a bag does not carry: paper_2xr200.yaml smooths the
  // R200's depth.
  TrackOptions o;
  o.set = {"tracker.articulated.smooth_depth=true"};
  const TrackSummary t = Track("bag:" + RunBag(bags::DepthEncoding::kFloat32M), "track32", o);
  ASSERT_TRUE(t.error.empty()) << t.error;
  EXPECT_TRUE(t.has_truth);
  EXPECT_EQ(t.truth_path, "bag:" + RunBag(bags::DepthEncoding::kFloat32M) + " /joint_states");
  EXPECT_EQ(t.start_from, "the truth at t = 0.000 s");
  EXPECT_EQ(t.scores.frames, 16);
  EXPECT_EQ(t.scores.frames_scored, 16);
  // The float depth, the true joints and the extrinsics (through a quaternion) as the run had
  // them; but the stamps to the nanosecond (ROS 1 times), k / 60 s is not a whole number of
  // them, and the tracker's discrete choices (a pair at a gate, an iteration more) notice
  // 3e-10 s: the next test shows that the stamps are the only difference.
  const auto a = test::ReadCsv(RunDir(bags::DepthEncoding::kFloat32M) + "/frames.csv"),
             b = test::ReadCsv(*dir_ / "track32/frames.csv");
  ASSERT_EQ(a.size(), 17u);
  ASSERT_EQ(b.size(), 17u);
  double worst = 0;
  for (size_t k = 1; k < a.size(); ++k) {
    EXPECT_EQ(a[k][0], b[k][0]) << "t";
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(a[k][1 + j], b[k][1 + j]) << "truth";
      worst = std::max(worst, std::abs(std::stod(a[k][7 + j]) - std::stod(b[k][7 + j])));
    }
  }
  std::printf(
      "32FC1 bag vs run: worst per-frame estimate difference %.2g deg; joint RMS deg (bag/run):",
      worst);
  for (int j = 0; j < 6; ++j)
    std::printf(" %.4f/%.4f", t.scores.joint_rms_deg[j], run.joint_rms_deg[j]);
  std::printf("; TCP RMS mm %.3f/%.3f\n", t.scores.tcp_rms_mm, run.tcp_rms_mm);
  EXPECT_LT(worst, 0.1);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(t.scores.joint_rms_deg[j], run.joint_rms_deg[j], 0.005) << "joint " << j + 1;
  for (int j = 3; j < 6; ++j)
    EXPECT_NEAR(t.scores.joint_rms_deg[j], run.joint_rms_deg[j], 0.02) << "joint " << j + 1;
  EXPECT_NEAR(t.scores.tcp_rms_mm, run.tcp_rms_mm, 0.02);
  // The bag's /armsight/info carries the scenario's scored joints: the same mean.
  const nlohmann::json j = nlohmann::json::parse(ReadText(*dir_ / "track32/summary.json"));
  EXPECT_EQ(j["scored_joints"],
            nlohmann::json::parse(ReadText(RunDir(bags::DepthEncoding::kFloat32M) +
                                           "/summary.json"))["scored_joints"]);
  EXPECT_NEAR(t.scores.joint_rms_deg_mean, run.joint_rms_deg_mean, 0.01);
}

TEST_F(Bags, A16UC1RunBagTrackedThroughBagIsTheRenderTrackedThroughDir) {
  const RunSummary& run = Run(bags::DepthEncoding::kMono16Mm);
  // The scenario's tracker settings (paper_2xr200.yaml smooths the R200's depth), as the run had
  // them, so that the millimetre rounding is the only difference from the run.
  TrackOptions smoothed;
  smoothed.set = {"tracker.articulated.smooth_depth=true"};
  const TrackSummary bag =
      Track("bag:" + RunBag(bags::DepthEncoding::kMono16Mm), "track16", smoothed);
  // Two routes to the same millimetre frames: the run's bag and the render's PNGs, whose
  // timestamps.csv is rounded to the nanosecond as a ROS 1 time holds it.
  fs::copy(*dir_ / "render", *dir_ / "render_ns", fs::copy_options::recursive);
  for (const auto& c : scenario_->cameras) {
    const std::string file = *dir_ / ("render_ns/" + c.name + "/timestamps.csv");
    const auto rows = test::ReadCsv(file);
    std::ofstream f(file);
    f << "frame,t\n";
    char t[64];
    for (size_t k = 1; k < rows.size(); ++k) {
      std::snprintf(t, sizeof t, "%.9f", std::llround(std::stod(rows[k][1]) * 1e9) * 1e-9);
      f << rows[k][0] << "," << t << "\n";
    }
  }
  const TrackSummary dir = Track("dir:" + (*dir_ / "render_ns"), "track_dir", smoothed);
  ASSERT_TRUE(bag.error.empty()) << bag.error;
  ASSERT_TRUE(dir.error.empty()) << dir.error;
  const auto a = test::ReadCsv(*dir_ / "track16/estimates.csv"),
             b = test::ReadCsv(*dir_ / "track_dir/estimates.csv");
  ASSERT_EQ(a.size(), 17u);
  ASSERT_EQ(b.size(), 17u);
  for (size_t k = 1; k < a.size(); ++k) {
    for (int j = 0; j < 14; ++j)
      EXPECT_EQ(a[k][j], b[k][j]) << "frame " << k - 1 << ", column "
                                  << a[0][j];  // t, index, q_est, q_std
  }
  for (int j = 0; j < 6; ++j)
    EXPECT_NEAR(bag.scores.joint_rms_deg[j], dir.scores.joint_rms_deg[j], 1e-9)
        << "joint " << j + 1;
  // Against the run's float depth: the 1 mm rounding (as `dir:`, tests/tools/track_test.cpp).
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(bag.scores.joint_rms_deg[j], run.joint_rms_deg[j], 0.05) << "joint " << j + 1;
  for (int j = 3; j < 5; ++j)
    EXPECT_NEAR(bag.scores.joint_rms_deg[j], run.joint_rms_deg[j], 0.25) << "joint " << j + 1;
  std::printf("16UC1 bag vs run, joint RMS deg:");
  for (int j = 0; j < 6; ++j)
    std::printf(" %.4f/%.4f", bag.scores.joint_rms_deg[j], run.joint_rms_deg[j]);
  std::printf("\n");
  // The estimate topic carries what the run estimated: the bag's copy of frames.csv's q_est.
  const nlohmann::json j = PythonCheck(RunBag(bags::DepthEncoding::kMono16Mm));
  EXPECT_EQ(j["topics"]["/armsight/estimate/joint_states"]["count"], 16);
  EXPECT_EQ(j["topics"]["/joint_states"]["count"], 16);
  EXPECT_FALSE(j["topics"].contains("/armsight/cloud"));
}

TEST_F(Bags, AHandWrittenBagWithUnsynchronisedCamerasAndItsOwnEncoderClockIsTrackedAndScored) {
  const std::string bag = Fixture("ok");
  const TrackSummary t = Track("bag:" + bag, "track_fixture");
  const TrackSummary dir = Track("dir:" + (*dir_ / "render"), "track_dir2");
  ASSERT_TRUE(t.error.empty()) << t.error;
  EXPECT_TRUE(t.has_truth);
  EXPECT_EQ(t.scores.frames, 16);
  EXPECT_EQ(t.scores.frames_scored, 16);
  EXPECT_EQ(t.scores.lost_events, 0);
  // The cameras by their topics, the colour topics ignored, extrinsics through the tf chain.
  const nlohmann::json j = nlohmann::json::parse(ReadText(*dir_ / "track_fixture/summary.json"));
  ASSERT_EQ(j["source_notes"].size(), 1u);
  EXPECT_EQ(j["source_notes"][0],
            "16 frame sets around camera front's images, every other camera's nearest image within "
            "8.3 ms");
  // The same depth as the render, the joints interpolated from 2 ms away, other stamps: the
  // render's scores to the tracker's sensitivity to its stamps (the tests above).
  std::printf("hand-made bag vs the render, joint RMS deg:");
  for (int k = 0; k < 6; ++k)
    std::printf(" %.4f/%.4f", t.scores.joint_rms_deg[k], dir.scores.joint_rms_deg[k]);
  std::printf("\n");
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(t.scores.joint_rms_deg[k], dir.scores.joint_rms_deg[k], 0.01) << "joint " << k + 1;
  for (int k = 3; k < 6; ++k)
    EXPECT_NEAR(t.scores.joint_rms_deg[k], dir.scores.joint_rms_deg[k], 0.05) << "joint " << k + 1;
  EXPECT_NEAR(t.scores.tcp_rms_mm, dir.scores.tcp_rms_mm, 0.1);
  // A tolerance below the 4 ms between the cameras: no set can be made.
  TrackOptions tight;
  tight.source.sync_tolerance_s = 0.003;
  EXPECT_EQ(ErrorOf([&] { Track("bag:" + bag, "track_tight", tight); }),
            "bag:" + bag +
                ": no frame set: no image of front has an image of every other camera within 3.0 "
                "ms (--sync-tolerance)");
}

TEST_F(Bags, BadBagsAreClearErrorsNamingTheTopicOrJoint) {
  const auto make = [](const std::string& mode) { return Fixture(mode); };
  const std::string nodepth = make("nodepth");
  EXPECT_EQ(ErrorOf([&] { sources::OpenFrameSource("bag:" + nodepth); }),
            "bag:" + nodepth +
                ": no depth topic (no sensor_msgs/Image topic in 16UC1 or 32FC1; its image topics: "
                "/front/color/image_raw (rgb8), /side/color/image_raw (rgb8))");
  const std::string noinfo = make("noinfo");
  EXPECT_EQ(
      ErrorOf([&] { sources::OpenFrameSource("bag:" + noinfo); }),
      "bag:" + noinfo +
          ": depth topic /front/depth/image_rect_raw has no CameraInfo (no sensor_msgs/CameraInfo "
          "on /front/depth/camera_info); give its intrinsics with --camera-info front=FILE");
  const std::string rgb = make("rgb");
  sources::SourceOptions pick;
  pick.depth_topics = {"/front/depth/image_rect_raw"};
  EXPECT_EQ(ErrorOf([&] { sources::OpenFrameSource("bag:" + rgb, pick); }),
            "bag:" + rgb +
                ": topic /front/depth/image_rect_raw: depth encoding 'rgb8' cannot be read "
                "(expected 16UC1 in millimetres or 32FC1 in metres)");
  pick.depth_topics = {"/front/depth/points"};
  EXPECT_EQ(ErrorOf([&] { sources::OpenFrameSource("bag:" + rgb, pick); }),
            "bag:" + rgb +
                ": no topic /front/depth/points (its image topics: /front/color/image_raw, "
                "/front/depth/image_rect_raw, /side/color/image_raw, /side/depth/image_rect_raw)");
  const std::string hidden = make("hidden");
  EXPECT_EQ(ErrorOf([&] { sources::OpenFrameSource("bag:" + hidden); }),
            "bag:" + hidden +
                ": depth topics /front/depth/image_raw, /front/depth/image_rect_raw are all camera "
                "'front': choose the ones to track with --depth-topic TOPIC");
  const std::string badnames = make("badnames");
  EXPECT_EQ(ErrorOf([&] { Track("bag:" + badnames, "track_badnames"); }),
            "bag " + badnames +
                ": /joint_states message 0 has no joint 'joint_1' of the robot (its joints: "
                "gripper_finger, j6, j5, j4, j3, j2, j1)");
  // A truncated bag (a copy cut in half, as a recording that was killed): no index.
  const std::string cut = *dir_ / "cut.bag";
  fs::copy_file(*dir_ / "render.bag", cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  const std::string e = ErrorOf([&] { sources::OpenFrameSource("bag:" + cut); });
  EXPECT_EQ(e.rfind("bag " + cut +
                        ": truncated, corrupt or not a ROS 1 bag (a record's data longer than the "
                        "file at byte ",
                    0),
            0u)
      << e;
  EXPECT_NE(e.find("); a recording that was cut short may be repaired with `rosbag reindex`"),
            std::string::npos)
      << e;
  test::WriteText(*dir_ / "text.bag", "not a bag\n");
  EXPECT_EQ(
      ErrorOf([&] {
        sources::OpenFrameSource("bag:" + (*dir_ / "text.bag"));
      }).rfind("bag " + (*dir_ / "text.bag") + ": truncated, corrupt or not a ROS 1 bag (", 0),
      0u);
  EXPECT_EQ(ErrorOf([&] { sources::OpenFrameSource("bag:" + (*dir_ / "none.bag")); }),
            "bag " + (*dir_ / "none.bag") + ": no such file");
}

TEST_F(Bags, TheCommandLineRefusesAnExistingBagAndKeepsWhatAFailedTrackWrote) {
  // --bag onto an existing file needs --force, said before any work.
  test::WriteText(*dir_ / "exists.bag", "x");
  const auto r = RunCommand(test::Armsight() + " run " + test::PaperScenario() +
                            " --set duration_s=0.05 --out " + (*dir_ / "cli_run") + " --bag " +
                            (*dir_ / "exists.bag"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--bag '" + (*dir_ / "exists.bag") + "' exists; pass --force to replace it"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(*dir_ / "cli_run"));
  EXPECT_EQ(ReadText(*dir_ / "exists.bag"), "x");
  // A bag whose joints do not match the robot: exit 1 naming the joint, an earlier --out kept.
  test::WriteText(*dir_ / "cli_track/keep.txt", "earlier result");
  const std::string bad = Fixture("badnames");
  const auto t = RunCommand(test::Armsight() + " track --source bag:" + bad + " --out " +
                            (*dir_ / "cli_track") + " --force --quiet");
  EXPECT_EQ(t.exit_code, 1);
  EXPECT_NE(t.err.find("has no joint 'joint_1' of the robot"), std::string::npos) << t.err;
  EXPECT_EQ(ReadText(*dir_ / "cli_track/keep.txt"), "earlier result");
  // Without scoring (--joint-topic ''), the same bag tracks.
  const auto ok = RunCommand(test::Armsight() + " track --source bag:" + bad +
                             " --joint-topic '' --start-q 0,0,0,0,0,0 --overlays 0 --out " +
                             (*dir_ / "cli_track2") + " --quiet");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(*dir_ / "cli_track2/estimates.csv"));
}

}  // namespace
}  // namespace armsight::harness
