// `armsight track` (harness/jobs/track_job.hpp) on a `dir:` render of a scenario: the rig round
// trip (cameras.yaml read back as a rig), the estimates matching `armsight run` of the same
// scenario to the depth quantisation, scoring against the render's truth.csv, and bad input: a rig
// without a camera, a corrupt frame part-way (everything before it written), Ctrl-C.
#include "harness/outputs/camera_frame_files.hpp"
#include "harness/jobs/render_job.hpp"
#include "harness/jobs/run_job.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "harness/jobs/track_job.hpp"
#include "harness/pipeline/tracking_loop.hpp"
#include "sources/source_uri.hpp"
#include "tracker/tracker_factory.hpp"
#include "robots/kinematics.hpp"
#include "sim/cameras/camera_rig.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

namespace armsight::harness {
namespace {

using test::ReadText;
using test::TempDir;

std::string Paper() { return test::SourceDir() + "/scenarios/paper_2xr200.yaml"; }

/// The paper scenario for 0.25 s (16 frames at 60 Hz), rendered once and run once for all tests.
class TrackDir : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    scenario_ = new Scenario(LoadScenario(Paper(), {"duration_s=0.25"}));
    RenderOptions r;
    r.frames = 16;
    RenderScenario(*scenario_, r, *dir_ / "render");
  }
  /// `armsight run` of the same scenario (run on first use).
  static const RunSummary& Run() {
    if (!run_) {
      RunOptions o;
      o.overlays = 0;
      run_ = new RunSummary(RunScenario(*scenario_, *dir_ / "run", o));
    }
    return *run_;
  }
  static void TearDownTestSuite() {
    delete run_;
    delete scenario_;
    delete dir_;
  }
  static TempDir* dir_;
  static Scenario* scenario_;
  static RunSummary* run_;
};
TempDir* TrackDir::dir_ = nullptr;
Scenario* TrackDir::scenario_ = nullptr;
RunSummary* TrackDir::run_ = nullptr;

TEST_F(TrackDir, TheRendersCamerasYamlIsARigThatReadsBackExactly) {
  const std::vector<sim::CameraConfig> rig = sim::LoadRig(*dir_ / "render/cameras.yaml");
  ASSERT_EQ(rig.size(), scenario_->cameras.size());
  for (size_t i = 0; i < rig.size(); ++i) {
    const sim::CameraConfig& a = rig[i];
    const sim::CameraConfig& b = scenario_->cameras[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.preset, b.preset);
    EXPECT_EQ(a.sensor.preset, b.sensor.preset);
    EXPECT_EQ(a.rate_hz, b.rate_hz);
    EXPECT_EQ(a.intrinsics.width, b.intrinsics.width);
    EXPECT_EQ(a.intrinsics.fx, b.intrinsics.fx);
    EXPECT_EQ(a.intrinsics.cy, b.intrinsics.cy);
    EXPECT_NEAR((a.T_world_camera.matrix() - b.T_world_camera.matrix()).norm(), 0, 1e-15);
  }
}

TEST_F(TrackDir, MatchesTheRunOfTheSameScenarioToTheDepthQuantisation) {
  TrackOptions o;
  o.sources = {"dir:" + (*dir_ / "render")};
  o.overlays = 1;
  // The scenario's tracker settings, which a render folder does not carry (paper_2xr200.yaml
  // smooths the R200's depth): the millimetre rounding is then the only difference.
  o.set = {"tracker.articulated.smooth_depth=true"};
  const TrackSummary t = TrackSources(o, *dir_ / "track");
  EXPECT_TRUE(t.error.empty()) << t.error;
  EXPECT_TRUE(t.has_truth);
  EXPECT_EQ(t.scores.frames, 16);
  EXPECT_EQ(t.scores.frames_scored, 16);
  EXPECT_EQ(t.scores.lost_events, 0);
  // Frame by frame against the run: the same estimates but for the 1 mm quantisation of the
  // 16-bit PNGs (R200 noise at 1.5 m is about 6 mm, its own depth steps about 2.6 mm).
  Run();
  const auto run = test::ReadCsv(*dir_ / "run/frames.csv"),
             track = test::ReadCsv(*dir_ / "track/frames.csv");
  ASSERT_EQ(run.size(), 17u);
  ASSERT_EQ(track.size(), 17u);
  EXPECT_EQ(run[0], track[0]);  // the same columns
  double worst_wrist = 0, worst_arm = 0;
  for (size_t k = 1; k < run.size(); ++k) {
    EXPECT_EQ(run[k][0], track[k][0]) << "time stamps";
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(run[k][1 + j], track[k][1 + j]) << "truth, frame " << k - 1 << " joint " << j + 1;
      const double d = std::abs(std::stod(run[k][7 + j]) - std::stod(track[k][7 + j]));
      (j < 3 ? worst_arm : worst_wrist) =
          std::max(j < 3 ? worst_arm : worst_wrist, j < 5 ? d : 0.0);
    }
  }
  std::printf(
      "track dir: vs run, worst per-frame difference: joints 1-3 %.4f deg, joints 4-5 %.4f deg\n",
      worst_arm, worst_wrist);
  // The 1 mm rounding moves single estimates by a fraction of the tracker's own per-frame std
  // (joints 1-3 about 0.05 deg, the wrist 0.3-0.5 deg); that the rounding is the only
  // difference is shown exactly by the next test.
  EXPECT_LT(worst_arm, 0.15);
  EXPECT_LT(worst_wrist, 1.0);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(t.scores.joint_rms_deg[j], Run().joint_rms_deg[j], 0.05) << "joint " << j + 1;
  for (int j = 3; j < 5; ++j)
    EXPECT_NEAR(t.scores.joint_rms_deg[j], Run().joint_rms_deg[j], 0.25) << "joint " << j + 1;
  EXPECT_NEAR(t.scores.tcp_rms_mm, Run().tcp_rms_mm, 0.5);
  // estimates.csv: every frame, the tracker's std per joint, the outputs a person looks at.
  const auto est = test::ReadCsv(*dir_ / "track/estimates.csv");
  ASSERT_EQ(est.size(), 17u);
  EXPECT_EQ(est[0][0], "t");
  EXPECT_EQ(est[0][2], "q_est_1");
  EXPECT_EQ(est[0][8], "q_std_1");
  EXPECT_LT(std::stod(est[5][8]), 0.2);  // joint 1 std, deg
  // ... and each update's residual and inliers (by name, as frames.csv has them too).
  const auto column = [&](const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<size_t>(it - header.begin());
  };
  const auto frames = test::ReadCsv(*dir_ / "track/frames.csv");
  for (size_t k = 1; k < est.size(); ++k) {
    EXPECT_GT(std::stod(est[k][column(est[0], "residual_mm")]), 0) << k;
    EXPECT_GT(std::stoi(est[k][column(est[0], "inliers")]), 100) << k;
    // frames.csv's std_1 / residual_mm / inliers are estimates.csv's q_std_1 / residual_mm /
    // inliers.
    EXPECT_EQ(frames[k][column(frames[0], "std_1")], est[k][column(est[0], "q_std_1")]) << k;
    EXPECT_EQ(frames[k][column(frames[0], "residual_mm")], est[k][column(est[0], "residual_mm")])
        << k;
    EXPECT_EQ(frames[k][column(frames[0], "inliers")], est[k][column(est[0], "inliers")]) << k;
  }
  for (const char* f : {"summary.json", "report.md", "plots/joint_estimates.png",
                        "plots/joint_std.png", "plots/tracker_ms.png", "plots/joint_error.png",
                        "plots/tcp_error.png", "overlays/overlay_000000_r200_front.png"}) {
    EXPECT_TRUE(std::filesystem::exists(*dir_ / ("track/" + std::string(f)))) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(ReadText(*dir_ / "track/summary.json"));
  EXPECT_EQ(j["ended"], "end of source");
  EXPECT_EQ(j["frames"], 16);
  EXPECT_EQ(j["joint_rms_deg"].size(), 6u);
}

using test::ReadTum;

TEST_F(TrackDir,
       WritesTheTcpTrajectoriesJointsInRadiansAndItsSettingsAsProvenanceWithAndWithoutTruth) {
  // Without truth: a copy of the render without its truth.csv.
  std::filesystem::copy(*dir_ / "render", *dir_ / "no_truth",
                        std::filesystem::copy_options::recursive);
  std::filesystem::remove(*dir_ / "no_truth/truth.csv");
  for (const bool with_truth : {true, false}) {
    SCOPED_TRACE(with_truth ? "with truth" : "without truth");
    const std::string source = "dir:" + (*dir_ / (with_truth ? "render" : "no_truth"));
    const std::string out = *dir_ / (with_truth ? "tum_truth" : "tum_none");
    TrackOptions o;
    o.sources = {source};
    o.overlays = 0;
    o.set = {"scoring.joints=[1,2,3]"};
    const TrackSummary t = TrackSources(o, out);
    ASSERT_TRUE(t.error.empty()) << t.error;
    ASSERT_EQ(t.has_truth, with_truth);
    const auto est = ReadTum(out + "/tcp_est.tum");
    const auto rad = test::ReadCsv(out + "/joints_rad.csv");
    ASSERT_EQ(est.size(), 16u);
    ASSERT_EQ(rad.size(), 17u);
    EXPECT_EQ(std::filesystem::exists(out + "/tcp_true.tum"), with_truth);
    EXPECT_EQ(rad[0][2], with_truth ? "q_true_joint_1" : "q_est_joint_1");
    EXPECT_EQ(rad[0].size(), with_truth ? 20u : 14u);
    const size_t q_est = with_truth ? 8 : 2;
    for (size_t k = 0; k < est.size(); ++k) {
      ASSERT_EQ(est[k].size(), 8u);
      EXPECT_EQ(est[k][0], std::stod(rad[k + 1][0]));
      EXPECT_NEAR(Eigen::Vector4d(est[k][4], est[k][5], est[k][6], est[k][7]).norm(), 1.0, 1e-8);
    }
    // The last estimate's TCP by the robot model from joints_rad.csv's radians (tool0: no tool).
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) q[j] = std::stod(rad[16][q_est + j]);
    const Eigen::Isometry3d T =
        ForwardKinematics(scenario_->robot, q)[scenario_->robot.LinkIndex("tool0")];
    EXPECT_NEAR((Eigen::Vector3d(est[15][1], est[15][2], est[15][3]) - T.translation()).norm(), 0,
                2e-9);
    const Eigen::Quaterniond qt(est[15][7], est[15][4], est[15][5], est[15][6]);
    EXPECT_NEAR((qt.toRotationMatrix() - T.rotation()).norm(), 0, 1e-8);
    if (with_truth) {
      // The truth's TCP from the render's truth.csv is the run's from the simulator.
      Run();
      const auto a = ReadTum(out + "/tcp_true.tum"), b = ReadTum(*dir_ / "run/tcp_true.tum");
      ASSERT_EQ(a.size(), 16u);
      ASSERT_EQ(b.size(), 16u);
      for (size_t k = 0; k < a.size(); ++k) {
        for (size_t c = 0; c < 8; ++c)
          EXPECT_NEAR(a[k][c], b[k][c], 1e-7) << "line " << k << " column " << c;
      }
    }
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(ReadText(out + "/summary.json"));
    for (const char* moved : {"host", "cpu", "render_threads"})
      EXPECT_FALSE(j.contains(moved)) << moved;
    const nlohmann::ordered_json& p = j.at("provenance");
    std::vector<std::string> keys;
    for (const auto& kv : p.items()) keys.push_back(kv.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"command_line", "armsight_version", "git_commit",
                                              "host", "cpu", "threads", "tracker_threads",
                                              "settings_resolved", "sources"}));
    EXPECT_EQ(p["settings_resolved"]["tracker"]["method"], "articulated");
    EXPECT_EQ(p["settings_resolved"]["scoring"]["joints"],
              nlohmann::ordered_json({1, 2, 3}));  // --set
    EXPECT_EQ(p["sources"], nlohmann::ordered_json({source}));
  }
}

/// The simulator's frames with the depth rounded to whole millimetres, as a 16-bit PNG holds it.
class MillimetreSource : public sources::FrameSource {
 public:
  explicit MillimetreSource(const Scenario& s) : sim_(s) {}
  std::string Describe() const override { return "mm:" + sim_.Describe(); }
  const std::vector<sources::SourceCamera>& Cameras() const override { return sim_.Cameras(); }
  std::optional<tracker::FrameSet> Next() override {
    std::optional<tracker::FrameSet> set = sim_.Next();
    if (!set) return set;
    for (auto& f : set->frames) {
      for (float& d : f.depth) {
        const double mm =
            std::isfinite(d) && d > 0 ? std::round(d * 1000.0) : 0.0;  // as WriteDepthPng
        d = mm > 65535 ? 0.0f : tracker::DepthSampleToMetres(static_cast<std::uint16_t>(mm), 1e-3);
      }
    }
    return set;
  }
  const SimFrameSource& sim() const { return sim_; }

 private:
  SimFrameSource sim_;
};

TEST_F(TrackDir, TheRenderTrackedIsTheRunsFramesRoundedToMillimetres) {
  // Two routes to one result: the dir: source reading the render, and the simulator's own frames
  // rounded to mm in memory, tracked by the same tracker from the same start.
  auto track = [&](sources::FrameSource& source) {
    std::unique_ptr<tracker::Tracker> t =
        tracker::MakeTracker(scenario_->robot, scenario_->tracker.config);
    const Eigen::VectorXd q0 = scenario_->trajectory->Position(0);
    t->Reset(q0);
    return RunTrackingLoop(source, *t, q0, {});
  };
  MillimetreSource mm(*scenario_);
  std::unique_ptr<sources::FrameSource> dir = sources::OpenFrameSource("dir:" + (*dir_ / "render"));
  const LoopResult a = track(mm), b = track(*dir);
  ASSERT_EQ(a.records.size(), 16u);
  ASSERT_EQ(b.records.size(), 16u);
  double worst = 0;
  for (size_t k = 0; k < a.records.size(); ++k) {
    EXPECT_EQ(a.records[k].t, b.records[k].t);
    EXPECT_EQ(a.records[k].iterations, b.records[k].iterations);
    worst = std::max(worst, (a.records[k].q_est - b.records[k].q_est).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst * 180 / M_PI, 1e-6);  // the extrinsics' 17-digit round trip through a quaternion
}

TEST_F(TrackDir, AScenarioRigGivesTheSameExtrinsicsAsCamerasYaml) {
  TrackOptions o;
  o.sources = {"dir:" + (*dir_ / "render")};
  o.rig_path = test::SourceDir() + "/scenarios/rigs/paper_2xr200.yaml";
  o.overlays = 0;
  o.source.start_frame = 10;
  const TrackSummary t = TrackSources(o, *dir_ / "track_rig");
  EXPECT_TRUE(t.error.empty()) << t.error;
  EXPECT_EQ(t.scores.frames, 6);
  EXPECT_EQ(t.start_from, "the truth at frame 10");
  EXPECT_LT(t.scores.joint_rms_deg[0], 0.2);
}

/// r200_front's frames of the render as a TUM RGB-D sequence in `root`/r200_front (named so that
/// the render's cameras.yaml is its rig): millimetres x 5 = 5000 per metre (exact), depth.txt
/// with comment lines and the time stamps `offset` + the render's t (written as `digits`
/// decimals). Returns the stamps as written.
std::vector<std::string> WriteTumConversion(const std::filesystem::path& render,
                                            const std::filesystem::path& root, double offset,
                                            int digits) {
  namespace fs = std::filesystem;
  const fs::path front = render / "r200_front", tum = root / "r200_front";
  fs::create_directories(tum / "depth");
  fs::copy_file(front / "camera_info.yaml", tum / "camera_info.yaml",
                fs::copy_options::overwrite_existing);
  const auto times = test::ReadCsv((front / "timestamps.csv").string());
  std::string list =
      "# depth maps\n# file: 'converted from armsight render'\n# timestamp filename\n";
  std::vector<std::string> stamps;
  for (size_t k = 0; k + 1 < times.size(); ++k) {
    char name[32], stamp[64];
    std::snprintf(name, sizeof name, "depth_%06zu.png", k);
    std::snprintf(stamp, sizeof stamp, "%.*f", digits, offset + std::stod(times[k + 1][1]));
    const cv::Mat mm = cv::imread((front / name).string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(mm.type(), CV_16UC1);
    double max_mm = 0;
    cv::minMaxLoc(mm, nullptr, &max_mm);
    EXPECT_LE(max_mm * 5, 65535);
    const cv::Mat tum_depth = mm * 5;
    EXPECT_TRUE(
        cv::imwrite((tum / "depth" / ("d" + std::to_string(k) + ".png")).string(), tum_depth));
    list += std::string(stamp) + " depth/d" + std::to_string(k) + ".png\n";
    stamps.push_back(stamp);
  }
  test::WriteText((tum / "depth.txt").string(), list);
  return stamps;
}

TEST_F(TrackDir, ATumRgbdConversionOfOneCameraTracksAsItsRenderFolderDoes) {
  namespace fs = std::filesystem;
  const fs::path render = *dir_ / "render";
  WriteTumConversion(render, *dir_ / "tum_same", 0, 17);  // the render's own times
  const std::vector<std::string> stamps =
      WriteTumConversion(render, *dir_ / "tum_abs", 1305031102.0, 6);  // as TUM's
  ASSERT_EQ(stamps.size(), 16u);
  const std::string common = " --rig " + (render / "cameras.yaml").string() + " --truth " +
                             (render / "truth.csv").string() +
                             " --overlays 0 --quiet --force --out ";
  for (const auto& [source, out] :
       {std::pair<std::string, std::string>{(render / "r200_front").string(), "front_mm"},
        {(*dir_ / "tum_same/r200_front"), "front_tum_same"},
        {(*dir_ / "tum_abs/r200_front"), "front_tum_abs"}}) {
    const auto r = test::RunCommand(test::Armsight() + " track --source dir:" + source + common +
                                    (*dir_ / out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto mm = test::ReadCsv(*dir_ / "front_mm/estimates.csv");
  const auto same = test::ReadCsv(*dir_ / "front_tum_same/estimates.csv");
  const auto abs = test::ReadCsv(*dir_ / "front_tum_abs/estimates.csv");
  ASSERT_EQ(mm.size(), 17u);
  ASSERT_EQ(same.size(), mm.size());
  ASSERT_EQ(abs.size(), mm.size());
  // The same metres (mm x 1e-3 and 5 mm x 2e-4 are the same floats) at the same times: the same
  // estimates, to the last digit written (tracker_ms, the last column, is measured).
  double worst = 0;
  for (size_t k = 0; k < mm.size(); ++k) {
    EXPECT_EQ(std::vector<std::string>(same[k].begin(), same[k].end() - 1),
              std::vector<std::string>(mm[k].begin(), mm[k].end() - 1))
        << k;
    if (k == 0) continue;
    EXPECT_EQ(abs[k][0], stamps[k - 1]);  // the TUM time stamps, absolute, as depth.txt has them
    EXPECT_EQ(abs[k][1], mm[k][1]);       // index
    for (size_t c = 2; c < 8; ++c)
      worst = std::max(worst, std::abs(std::stod(abs[k][c]) - std::stod(mm[k][c])));  // q_est, deg
  }
  // Absolute stamps: the time steps differ from the render's by the stamps' rounding (1 us, a
  // few 1e-5 of a step). That alone moves these estimates by up to about 0.1 deg (measured: the
  // render's times rounded to 1 us without the offset, 0.12 deg; with the offset at full double
  // precision, 0.06 deg): the tracker's discrete decisions are that sensitive to the time step,
  // not the large t. The track is as good.
  const auto summary = [&](const std::string& out) {
    return nlohmann::json::parse(ReadText(*dir_ / (out + "/summary.json")));
  };
  const double rms_mm = summary("front_mm")["joint_rms_deg_mean"].get<double>(),
               rms_abs = summary("front_tum_abs")["joint_rms_deg_mean"].get<double>();
  std::printf(
      "TUM conversion, absolute stamps, vs the render folder: largest estimate difference %.3g "
      "deg; joint RMS %.3f vs %.3f deg\n",
      worst, rms_abs, rms_mm);
  EXPECT_EQ(summary("front_tum_abs")["status"], "ok");
  EXPECT_LT(worst, 0.3);
  EXPECT_LT(rms_abs, rms_mm + 0.05);
}

TEST_F(TrackDir, ARigWithoutOneOfTheCamerasIsAnErrorNamingBothSides) {
  test::WriteText(*dir_ / "one_camera.yaml",
                  "cameras:\n  - name: r200_front\n    preset: realsense_r200\n    xyz: [1.3, 0, "
                  "1.28]\n    rpy_deg: [0, 30, 180]\n");
  const auto r =
      test::RunCommand(test::Armsight() + " track --source dir:" + (*dir_ / "render") + " --rig " +
                       (*dir_ / "one_camera.yaml") + " --out " + (*dir_ / "x"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight track: error: rig " + (*dir_ / "one_camera.yaml") +
                       " has no camera 'r200_left' of the source dir:" + (*dir_ / "render") +
                       " (the source's cameras: r200_front, r200_left; the rig's: r200_front)\n");
}

TEST_F(TrackDir, CameraInfoOverridesAndMustNameACameraOfTheSource) {
  // Another camera_info for one camera replaces its intrinsics (and so moves the estimate).
  CameraIntrinsics K = scenario_->cameras[0].intrinsics;
  K.fx *= 1.02;
  WriteCameraInfo(*dir_ / "front_info.yaml", "r200_front", K);
  sources::SourceOptions so;
  so.camera_info["r200_front"] = *dir_ / "front_info.yaml";
  std::unique_ptr<sources::FrameSource> s =
      sources::OpenFrameSource("dir:" + (*dir_ / "render"), so);
  EXPECT_DOUBLE_EQ(s->Next()->frames[0].intrinsics.fx, K.fx);
  EXPECT_DOUBLE_EQ(s->Cameras()[1].intrinsics.fx, scenario_->cameras[1].intrinsics.fx);
  const auto r = test::RunCommand(test::Armsight() + " track --source dir:" + (*dir_ / "render") +
                                  " --camera-info r200_back=" + (*dir_ / "front_info.yaml") +
                                  " --out " + (*dir_ / "ci"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight track: error: --camera-info r200_back=" + (*dir_ / "front_info.yaml") +
                       ": the source dir:" + (*dir_ / "render") +
                       " has no camera 'r200_back' (its cameras: r200_front, r200_left)\n");
}

TEST_F(TrackDir, ACorruptFramePartWayKeepsEveryRowBeforeAsAFailedRunBesideTheEarlierOne) {
  std::filesystem::copy(*dir_ / "render", *dir_ / "corrupt",
                        std::filesystem::copy_options::recursive);
  ASSERT_TRUE(cv::imwrite(*dir_ / "corrupt/r200_left/depth_000005.png",
                          cv::Mat(4, 4, CV_8UC1, cv::Scalar(9))));
  test::WriteText(*dir_ / "c/summary.json", "{\"status\": \"ok\"}\n");  // an earlier run's result
  const auto r = test::RunCommand(test::Armsight() + " track --source dir:" + (*dir_ / "corrupt") +
                                  " --out " + (*dir_ / "c") + " --quiet --force");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "armsight track: error: " + (*dir_ / "corrupt/r200_left/depth_000005.png") +
                       ": expected a 16-bit single-channel depth PNG (millimetres), got 8-bit with "
                       "1 channel(s) (the 5 frame(s) before are written to " +
                       (*dir_ / "c.failed") + ")\n");
  EXPECT_EQ(ReadText(*dir_ / "c/summary.json"),
            "{\"status\": \"ok\"}\n");  // left as it was: the failure does not replace it
  const auto est = test::ReadCsv(*dir_ / "c.failed/estimates.csv");
  ASSERT_EQ(est.size(), 6u);
  for (const auto& row : est) EXPECT_EQ(row.size(), est[0].size());
  const nlohmann::json j = nlohmann::json::parse(ReadText(*dir_ / "c.failed/summary.json"));
  EXPECT_EQ(j["ended"], "error");
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["frames"], 5);
  EXPECT_TRUE(std::filesystem::exists(*dir_ / "c.failed/report.md"));
  EXPECT_EQ(ReadText(*dir_ / "c.failed/FAILED")
                .rfind(*dir_ / "corrupt/r200_left/depth_000005.png: expected a 16-bit", 0),
            0u);
}

TEST_F(TrackDir, CtrlCStopsCleanlyWithEveryFinishedRowWritten) {
  const std::string out = *dir_ / "stopped";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string src = "dir:" + (*dir_ / "render");
    execl(test::Armsight().c_str(), "armsight", "track", "--source", src.c_str(), "--tracker",
          "paper", "--out", out.c_str(), "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  // The paper tracker takes ~0.2 s a frame: stop after the second row (streamed, row by row,
  // into the run's partial folder; renamed onto --out when it ends).
  const std::string partial = out + ".partial-" + std::to_string(pid);
  const auto t0 = std::chrono::steady_clock::now();
  while (test::ReadCsv(partial + "/estimates.csv").size() < 3 &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto est = test::ReadCsv(out + "/estimates.csv");
  EXPECT_GE(est.size(), 3u);
  EXPECT_LT(est.size(), 17u);
  for (const auto& row : est) EXPECT_EQ(row.size(), est[0].size());
  const nlohmann::json j = nlohmann::json::parse(ReadText(out + "/summary.json"));
  EXPECT_EQ(j["ended"], "stopped");
  EXPECT_EQ(j["status"], "interrupted");  // complete up to the stop: committed onto --out
  EXPECT_FALSE(std::filesystem::exists(partial));
  EXPECT_EQ(j["frames"].get<size_t>(), est.size() - 1);
}

}  // namespace
}  // namespace armsight::harness
