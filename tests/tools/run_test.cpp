// `armsight run` (tools/harness/jobs/run_job.hpp): a short piece of the paper scenario tracked and
// scored, byte-identical outputs in lockstep, dropped frames in realtime with a slowdown, both
// trackers by name, and the CLI's --set and errors; the TCP trajectories (TUM), the joints in
// radians and summary.json's provenance.
#include "harness/jobs/run_job.hpp"

#include "robots/kinematics.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace armsight::harness {
namespace {

using test::ReadText;
using test::TempDir;

std::string Paper() { return test::SourceDir() + "/scenarios/paper_2xr200.yaml"; }

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

/// summary.json without its `provenance` (where and how it ran), as written: the part the
/// determinism contract holds byte-identical.
std::string SummaryWithoutProvenance(const std::string& dir) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(ReadText(dir + "/summary.json"));
  EXPECT_TRUE(j.contains("provenance")) << dir;
  j.erase("provenance");
  return j.dump(2);
}

using test::ReadTum;

/// A CSV header's column indices by name.
std::map<std::string, size_t> Columns(const std::vector<std::string>& header) {
  std::map<std::string, size_t> c;
  for (size_t i = 0; i < header.size(); ++i) c[header[i]] = i;
  return c;
}

int CsvRows(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  int n = -1;  // the header
  while (std::getline(f, line)) ++n;
  return n;
}

TEST(Run, TheTrackerThreadsAreCappedByTheRunsShareOfTheCoresAndLeaveTheEstimatesAlone) {
  // LP_NUM_THREADS is what a sweep gives each of its --jobs runs (harness/pipeline/host_info.hpp).
  TempDir dir;
  const char* was = std::getenv("LP_NUM_THREADS");
  const std::string saved = was ? was : "";
  const Scenario one = LoadScenario(Paper(), {"duration_s=0.25"});
  const Scenario four = LoadScenario(Paper(), {"duration_s=0.25", "tracker.articulated.threads=4"});
  EXPECT_EQ(four.tracker.config.articulated.threads, 4);
  RunScenario(one, dir / "one", {});
  ::setenv("LP_NUM_THREADS", "2", 1);
  RunScenario(four, dir / "two", {});
  ::setenv("LP_NUM_THREADS", "1", 1);
  RunScenario(four, dir / "capped", {});
  if (was) {
    ::setenv("LP_NUM_THREADS", saved.c_str(), 1);
  } else {
    ::unsetenv("LP_NUM_THREADS");
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(Summary(dir / "one")["provenance"]["tracker_threads"], 1);
  EXPECT_EQ(Summary(dir / "two")["provenance"]["tracker_threads"], std::min(2, cores));
  EXPECT_EQ(Summary(dir / "capped")["provenance"]["tracker_threads"], 1);
  EXPECT_NE(ReadText(dir / "one/report.md").find(" ms per update on this machine (1 thread)."),
            std::string::npos);
  if (cores >= 2) {
    EXPECT_NE(ReadText(dir / "two/report.md").find(" ms per update on this machine (2 threads)."),
              std::string::npos);
  }
  for (const char* f : {"frames.csv", "joints_rad.csv", "tcp_est.tum"}) {
    EXPECT_EQ(ReadText(dir / (std::string("one/") + f)), ReadText(dir / (std::string("two/") + f)))
        << f;
    EXPECT_EQ(ReadText(dir / (std::string("one/") + f)),
              ReadText(dir / (std::string("capped/") + f)))
        << f;
  }
}

TEST(Run, LockstepIsScoredAndByteIdenticalForTheSameSeed) {
  TempDir dir;
  const Scenario s = LoadScenario(Paper(), {"duration_s=0.25"});
  RunOptions o;
  o.overlays = 1;
  const RunSummary a = RunScenario(s, dir / "a", o);
  RunScenario(s, dir / "b", o);
  const Scenario other = LoadScenario(Paper(), {"duration_s=0.25", "seed=2"});
  RunScenario(other, dir / "c", o);
  // 60 Hz cameras, t = 0 .. 0.25 s.
  EXPECT_EQ(a.frames, 16);
  EXPECT_EQ(a.frames_tracked, 16);
  EXPECT_EQ(a.frames_dropped, 0);
  EXPECT_EQ(CsvRows(dir / "a/frames.csv"), 16);
  EXPECT_EQ(ReadText(dir / "a/frames.csv"), ReadText(dir / "b/frames.csv"));
  EXPECT_EQ(SummaryWithoutProvenance(dir / "a"), SummaryWithoutProvenance(dir / "b"));
  for (const char* f : {"joints_rad.csv", "cramer_rao.csv", "tcp_true.tum", "tcp_est.tum"}) {
    EXPECT_EQ(ReadText(dir / (std::string("a/") + f)), ReadText(dir / (std::string("b/") + f)))
        << f;
  }
  EXPECT_NE(ReadText(dir / "a/frames.csv"), ReadText(dir / "c/frames.csv"));  // other noise
  const nlohmann::json j = Summary(dir / "a");
  for (const char* key :
       {"frames", "frames_tracked", "frames_dropped", "joint_rms_deg", "joint_max_deg",
        "tcp_rms_mm", "tcp_max_mm", "tracker_ms_median", "tracker_ms_p95", "lost_events"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["tracker_ms_median"].is_null());  // lockstep: no measured time in summary.json
  EXPECT_EQ(j["joint_rms_deg"].size(), 6u);
  // The Cramér–Rao bound, sampled on every frame set of so short a run: joints 1-5 seen (a
  // finite bound below a degree), the measured RMS above it; the bare flange's roll (joint 6,
  // not scored) has no ratio.
  const nlohmann::json& crb = j["cramer_rao"];
  EXPECT_EQ(crb["frame_sets_sampled"], 16);
  ASSERT_EQ(crb["per_frame_set_deg"].size(), 6u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_GT(crb["per_frame_set_deg"][k].get<double>(), 1e-4) << k;
    EXPECT_LT(crb["per_frame_set_deg"][k].get<double>(), 1.0) << k;
  }
  EXPECT_TRUE(crb["rms_over_bound"][5].is_null());
  // Over the pixels that returned a depth (fewer than the bound's expected share): larger.
  for (int k = 0; k < 5; ++k)
    EXPECT_GT(crb["returned_rms_deg"][k].get<double>(), crb["rms_deg"][k].get<double>()) << k;
  EXPECT_NE(ReadText(dir / "a/report.md")
                .find("| Cramér–Rao bound, one frame set [deg] | RMS / bound | the bound's RMS "
                      "over the run [deg] | RMS / that |"),
            std::string::npos);
  // cramer_rao.csv, the sampled frame sets one by one: its median and RMS per joint are the
  // summary's, and its errors frames.csv's at the same frames.
  const auto bound_rows = test::ReadCsv(dir / "a/cramer_rao.csv");
  ASSERT_EQ(bound_rows.size(), 17u);
  EXPECT_EQ(
      ReadText(dir / "a/cramer_rao.csv").substr(0, ReadText(dir / "a/cramer_rao.csv").find('\n')),
      "t,frame,pixels,bound_1,bound_2,bound_3,bound_4,bound_5,bound_6,err_1,err_2,err_3,err_4,err_"
      "5,err_6,"
      "returned_pixels,returned_bound_1,returned_bound_2,returned_bound_3,returned_bound_4,"
      "returned_bound_5,returned_bound_6");
  const auto frame_rows = test::ReadCsv(dir / "a/frames.csv");
  for (int k = 0; k < 6; ++k) {
    std::vector<double> b;
    double sum2 = 0;
    for (size_t i = 1; i < bound_rows.size(); ++i) {
      ASSERT_EQ(bound_rows[i].size(), 22u);
      EXPECT_GT(std::stol(bound_rows[i][2]), 1000);  // robot pixels in the two cameras
      // Those that returned a depth: fewer (the R200's dropouts).
      EXPECT_GT(std::stol(bound_rows[i][15]), 500);
      EXPECT_LT(std::stol(bound_rows[i][15]), std::stol(bound_rows[i][2]));
      b.push_back(std::stod(bound_rows[i][3 + k]));
      sum2 += b.back() * b.back();
      EXPECT_EQ(bound_rows[i][0], frame_rows[i][0]);                // t: one row per frame set here
      EXPECT_EQ(bound_rows[i][9 + k], frame_rows[i][13 + k]) << i;  // err_k
    }
    std::sort(b.begin(), b.end());
    EXPECT_NEAR(b[(b.size() - 1) / 2], crb["per_frame_set_deg"][k].get<double>(), 2e-6) << k;
    EXPECT_NEAR(std::sqrt(sum2 / b.size()), crb["rms_deg"][k].get<double>(), 1e-5 * (1 + b.back()))
        << k;
    if (k < 5) {
      EXPECT_NEAR(crb["rms_over_rms_bound"][k].get<double>(),
                  j["joint_rms_deg"][k].get<double>() / crb["rms_deg"][k].get<double>(), 1e-3)
          << k;
    } else {
      EXPECT_TRUE(crb["rms_over_rms_bound"][k].is_null());  // not scored
    }
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "a/plots/cramer_rao.png"));
  // The articulated tracker on R200 frames from the known start: joints 1-3 well inside 0.2 deg.
  for (int k = 0; k < 3; ++k) EXPECT_LT(a.joint_rms_deg[k], 0.2) << "joint " << k + 1;
  EXPECT_LT(a.tcp_rms_mm, 3.0);
  EXPECT_EQ(a.lost_events, 0);
  // The header is the contract's.
  const std::string csv = ReadText(dir / "a/frames.csv");
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "t,q_true_1,q_true_2,q_true_3,q_true_4,q_true_5,q_true_6,q_est_1,q_est_2,q_est_3,q_est_4,q_"
      "est_5,q_est_6,"
      "err_1,err_2,err_3,err_4,err_5,err_6,tcp_err_mm,tracker_ms,iterations,converged,dropped,lost,"
      "no_observation,"
      "unconfirmed,age_ms,err_stale_1,err_stale_2,err_stale_3,err_stale_4,err_stale_5,err_stale_6,"
      "std_1,std_2,std_3,std_4,std_5,std_6,residual_mm,inliers");
  // Lockstep without a latency: every estimate is used at its own frame's time, so the stale one
  // is the scored one.
  EXPECT_EQ(j["stale_estimate"]["age_ms_mean"], 0.0);
  EXPECT_EQ(j["stale_estimate"]["joint_rms_deg"], j["joint_rms_deg"]);
  for (const char* f :
       {"timing.csv", "report.md", "plots/joint_error.png", "plots/tcp_error.png",
        "overlays/overlay_000000_r200_front.png", "overlays/overlay_000000_r200_left.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("a/") + f))) << f;
  }
}

TEST(Run,
     TheTcpTrajectoriesAreForwardKinematicsOfTruthAndEstimateAndTheRadiansAreFramesCsvsDegrees) {
  TempDir dir;
  const Scenario s = LoadScenario(Paper(), {"duration_s=0.25"});
  RunOptions o;
  o.overlays = 0;
  RunScenario(s, dir / "r", o);
  const auto frames = test::ReadCsv(dir / "r/frames.csv");
  const auto rad = test::ReadCsv(dir / "r/joints_rad.csv");
  const auto truth = ReadTum(dir / "r/tcp_true.tum"), est = ReadTum(dir / "r/tcp_est.tum");
  ASSERT_EQ(frames.size(), 17u);
  ASSERT_EQ(rad.size(), 17u);
  ASSERT_EQ(truth.size(), 16u);  // one line per frame, no header
  ASSERT_EQ(est.size(), 16u);
  const auto fc = Columns(frames[0]);

  // joints_rad.csv: the URDF's joint names (ROS-Industrial joint_1..joint_6).
  std::vector<std::string> header{"t", "index"};
  for (const char* p : {"q_true_", "q_est_", "q_std_"}) {
    for (int j = 1; j <= 6; ++j) header.push_back(p + std::string("joint_") + std::to_string(j));
  }
  EXPECT_EQ(rad[0], header);
  for (size_t k = 1; k < rad.size(); ++k) {
    ASSERT_EQ(rad[k].size(), header.size());
    EXPECT_EQ(rad[k][0], frames[k][0]);
    EXPECT_EQ(std::stol(rad[k][1]), static_cast<long>(k - 1));
    for (int j = 0; j < 6; ++j) {
      const std::string n = std::to_string(j + 1);
      // frames.csv: degrees to 6 decimals (half a unit: 8.7e-9 rad); joints_rad.csv: radians to 9.
      EXPECT_NEAR(std::stod(rad[k][2 + j]), std::stod(frames[k][fc.at("q_true_" + n)]) * M_PI / 180,
                  1e-8)
          << k << " " << n;
      EXPECT_NEAR(std::stod(rad[k][8 + j]), std::stod(frames[k][fc.at("q_est_" + n)]) * M_PI / 180,
                  1e-8)
          << k << " " << n;
      const double std_deg = std::stod(frames[k][fc.at("std_" + n)]),
                   std_rad = std::stod(rad[k][14 + j]);
      EXPECT_GT(std_deg, 0) << "frame " << k - 1 << " joint " << n;
      if (std::isinf(std_deg))
        EXPECT_TRUE(std::isinf(std_rad));
      else
        EXPECT_NEAR(std_rad, std_deg * M_PI / 180, 1e-8) << k << " " << n;
    }
    // Every frame tracked: the update's residual and inliers are there.
    EXPECT_GT(std::stod(frames[k][fc.at("residual_mm")]), 0) << k;
    EXPECT_GT(std::stoi(frames[k][fc.at("inliers")]), 100) << k;
  }

  for (size_t k = 0; k < 16; ++k) {
    ASSERT_EQ(truth[k].size(), 8u) << k;
    ASSERT_EQ(est[k].size(), 8u) << k;
    EXPECT_EQ(truth[k][0], std::stod(frames[k + 1][0]));
    EXPECT_EQ(est[k][0], std::stod(frames[k + 1][0]));
    EXPECT_NEAR(Eigen::Vector4d(truth[k][4], truth[k][5], truth[k][6], truth[k][7]).norm(), 1.0,
                1e-8)
        << k;
    EXPECT_NEAR(Eigen::Vector4d(est[k][4], est[k][5], est[k][6], est[k][7]).norm(), 1.0, 1e-8) << k;
    // The distance between the two positions is frames.csv's TCP error (4 decimals of a mm).
    const Eigen::Vector3d d(truth[k][1] - est[k][1], truth[k][2] - est[k][2],
                            truth[k][3] - est[k][3]);
    EXPECT_NEAR(d.norm() * 1e3, std::stod(frames[k + 1][fc.at("tcp_err_mm")]), 1e-4) << k;
  }
  // Frame 0 by the robot model itself: the bare flange's TCP is tool0, the truth at t = 0 the
  // trajectory's start, the estimate the first q_est of joints_rad.csv.
  const auto pose_is = [](const std::vector<double>& line, const Eigen::Isometry3d& T,
                          const std::string& what) {
    EXPECT_NEAR((Eigen::Vector3d(line[1], line[2], line[3]) - T.translation()).norm(), 0, 2e-9)
        << what;
    const Eigen::Quaterniond q(line[7], line[4], line[5], line[6]);  // TUM: qx qy qz qw
    EXPECT_NEAR((q.toRotationMatrix() - T.rotation()).norm(), 0, 1e-8) << what;
  };
  const int tool0 = s.robot.LinkIndex("tool0");
  pose_is(truth[0], ForwardKinematics(s.robot, s.trajectory->Position(0))[tool0], "truth");
  Eigen::VectorXd q_est(6);
  for (int j = 0; j < 6; ++j) q_est[j] = std::stod(rad[1][8 + j]);
  pose_is(est[0], ForwardKinematics(s.robot, q_est)[tool0], "estimate");
  EXPECT_GT(std::abs(truth[15][1] - truth[0][1]) + std::abs(truth[15][2] - truth[0][2]),
            1e-3);  // the TCP moved
}

TEST(Run, ProvenanceSaysHowItRanAndIsAllThatDiffersBetweenTwoRunsIntoOtherFolders) {
  TempDir dir;
  const std::string scenario = test::PaperStaticScenario();  // extends: paper_2xr200.yaml
  const std::string args =
      " --set duration_s=0.1 --set seed=7 --set timing.predict=false --overlays 0 --quiet";
  const auto a =
      test::RunCommand(test::Armsight() + " run " + scenario + " --out " + dir / "a" + args);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = test::RunCommand(test::Armsight() + " run " + scenario + " --out '" + dir / "b c" +
                                  "'" + args);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(ReadText(dir / "a/summary.json"));
  ASSERT_TRUE(j.contains("provenance"));
  const nlohmann::ordered_json& p = j["provenance"];
  std::vector<std::string> keys;
  for (const auto& kv : p.items()) keys.push_back(kv.key());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"command_line", "armsight_version", "git_commit", "host",
                                      "cpu", "threads", "tracker_threads", "scenario_resolved"}));
  for (const char* moved : {"host", "cpu", "render_threads"})
    EXPECT_FALSE(j.contains(moved)) << moved;
  EXPECT_EQ(p["command_line"],
            test::Armsight() + " run " + scenario + " --out " + dir / "a" + args);
  // A path with a space is quoted as a shell reads it back.
  const nlohmann::ordered_json pb =
      nlohmann::ordered_json::parse(ReadText(dir / "b c/summary.json"))["provenance"];
  EXPECT_NE(pb["command_line"].get<std::string>().find(" --out '" + dir / "b c" + "' "),
            std::string::npos)
      << pb["command_line"];
  EXPECT_TRUE(std::regex_match(p["git_commit"].get<std::string>(),
                               std::regex("[0-9a-f]{40}(-dirty)?|unknown")))
      << p["git_commit"];
  EXPECT_EQ("armsight " + p["armsight_version"].get<std::string>() + "\n",
            test::RunCommand(test::Armsight() + " --version").out);
  EXPECT_FALSE(p["host"].get<std::string>().empty());
  EXPECT_FALSE(p["cpu"].get<std::string>().empty());
  EXPECT_FALSE(p["threads"].get<std::string>().empty());
  EXPECT_EQ(p["tracker_threads"], 1);  // the default
  // The scenario as run: the file over its base, then --set.
  const nlohmann::ordered_json& sc = p["scenario_resolved"];
  EXPECT_EQ(sc["name"], "paper_2xr200_static");
  EXPECT_TRUE(sc["seed"].is_number_integer());
  EXPECT_EQ(sc["seed"], 7);  // --set
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(sc["duration_s"], 0.1);
  EXPECT_TRUE(sc["timing"]["predict"].is_boolean());
  EXPECT_EQ(sc["timing"]["predict"], false);
  EXPECT_EQ(sc["timing"]["mode"], "lockstep");  // the base's, beside the --set key
  EXPECT_EQ(sc["robot"]["path"],
            test::SourceDir() + "/robots/irb120_cad");  // the base's, made absolute
  EXPECT_EQ(sc["scoring"]["joints"], nlohmann::ordered_json({1, 2, 3, 4, 5}));  // the base's
  EXPECT_EQ(sc["joints_deg"], nlohmann::ordered_json({0, 0, 0, 0, 0, 0}));      // the file's own
  EXPECT_FALSE(sc.contains("extends"));
  EXPECT_FALSE(sc.contains("trajectory"));  // `trajectory: ~` removed the base's
  // The determinism contract: byte-identical but for provenance (the --out path differs).
  EXPECT_NE(p["command_line"], pb["command_line"]);
  EXPECT_EQ(SummaryWithoutProvenance(dir / "a"), SummaryWithoutProvenance(dir / "b c"));
  EXPECT_EQ(ReadText(dir / "a/frames.csv"), ReadText(dir / "b c/frames.csv"));
}

/// The paper scenario for `duration_s`, in realtime mode with the tracker `slowdown` times
/// slower, and `more` overrides, into `out` (no overlays).
RunSummary RunRealtime(const std::filesystem::path& out, const std::string& duration_s,
                       const std::string& slowdown, std::vector<std::string> more = {}) {
  more.insert(more.begin(),
              {"duration_s=" + duration_s, "timing.mode=realtime", "timing.slowdown=" + slowdown});
  const Scenario s = LoadScenario(Paper(), more);
  RunOptions o;
  o.overlays = 0;
  return RunScenario(s, out, o);
}

TEST(Run, RealtimeWithASlowdownDropsFramesAndScoresTheStaleEstimate) {
  TempDir dir;
  // Slowed down 40x, each update (a few ms here) takes longer than a 60 Hz frame period.
  const RunSummary r = RunRealtime(dir / "rt", "0.5", "40");
  EXPECT_EQ(r.frames, 31);
  EXPECT_GT(r.frames_dropped, 0);
  EXPECT_EQ(r.frames_tracked + r.frames_dropped, r.frames);
  const nlohmann::json j = Summary(dir / "rt");
  EXPECT_TRUE(j["tracker_ms_median"].is_number());
  EXPECT_EQ(j["timing"], "realtime");
  // A dropped frame keeps the estimate of an earlier one while the robot moves on.
  EXPECT_GT(r.joint_rms_deg_mean, 0.0);
}

TEST(Run, RealtimeScoresTheEstimatePredictedToTheTimeItIsUsed) {
  TempDir dir;
  // 4x slower updates (some 100 ms here): each estimate is used several frames after its own,
  // scored predicted to that time; the stale one, as it finished, is further off while the
  // robot leaves home at 30 deg/s.
  const RunSummary r = RunRealtime(dir / "rt", "1", "4");
  const nlohmann::json j = Summary(dir / "rt");
  const nlohmann::json& stale = j["stale_estimate"];
  EXPECT_TRUE(stale["predicted"].get<bool>());
  EXPECT_GT(stale["age_ms_mean"].get<double>(), 1000.0 / 60);
  EXPECT_LT(r.joint_rms_deg_mean, stale["joint_rms_deg_mean"].get<double>());
  EXPECT_LT(r.tcp_rms_mm, stale["tcp_rms_mm"].get<double>());
  std::printf(
      "realtime, 4x slowdown: predicted %.3f deg / %.2f mm, stale %.3f deg / %.2f mm, mean age "
      "%.1f ms\n",
      r.joint_rms_deg_mean, r.tcp_rms_mm, stale["joint_rms_deg_mean"].get<double>(),
      stale["tcp_rms_mm"].get<double>(), stale["age_ms_mean"].get<double>());
  // timing.predict: false scores the estimate as it finished: the stale figures are the scores.
  RunRealtime(dir / "rt_off", "1", "4", {"timing.predict=false"});
  const nlohmann::json k = Summary(dir / "rt_off");
  EXPECT_FALSE(k["stale_estimate"]["predicted"].get<bool>());
  EXPECT_EQ(k["stale_estimate"]["joint_rms_deg"], k["joint_rms_deg"]);
}

TEST(Run, ThePaperTrackerBySetOnTheCommandLine) {
  TempDir dir;
  const auto r = test::RunCommand(test::Armsight() + " run " + Paper() + " --out " + dir / "p" +
                                  " --set duration_s=0.1 --set tracker.method=paper --overlays 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("paper_2xr200 (paper, lockstep): 7 frames, 7 tracked, 0 dropped"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(Summary(dir / "p")["tracker"], "paper");
  const auto bad = test::RunCommand(test::Armsight() + " run " + Paper() + " --out " + dir / "q" +
                                    " --set tracker.method=icp");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("tracker.method: expected articulated or paper, got 'icp'"),
            std::string::npos)
      << bad.err;
  const auto missing =
      test::RunCommand(test::Armsight() + " run " + dir / "none.yaml" + " --out " + dir / "q");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("armsight run: error: file not found: " + dir / "none.yaml"),
            std::string::npos)
      << missing.err;
}

// The still home pose, 1 s, with the defaults (scenarios/paper_2xr200_static.yaml) and with the
// still-scene settings (paper_2xr200_static_precise.yaml: 2 mm link models and fields, link-
// balanced thinning, the filter's still model): every joint within 0.2 deg, the wrist within 2x
// its Cramer-Rao bound, and the settings no worse than the defaults by more than noise. (With
// the procedural robot the defaults' joint 4 carried a bias the settings removed; on ABB's CAD,
// with model_to_observation_own_link, the defaults hold it too.)
TEST(Run, TheDefaultsAndTheStillSceneSettingsHoldTheStillHomePoseWithinTwiceItsBound) {
  TempDir dir;
  const std::string scenarios = test::SourceDir() + "/scenarios/";
  for (const char* name : {"paper_2xr200_static", "paper_2xr200_static_precise"}) {
    const auto r = test::RunCommand(test::Armsight() + " run " + scenarios + name + ".yaml --out " +
                                    dir / name + " --set duration_s=1 --overlays 0 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const nlohmann::json plain = Summary(dir / "paper_2xr200_static"),
                       precise = Summary(dir / "paper_2xr200_static_precise");
  const auto rms = [](const nlohmann::json& j, int joint) {
    return j["joint_rms_deg"][joint - 1].get<double>();
  };
  for (const nlohmann::json* j : {&plain, &precise}) {
    std::printf("still home pose, 1 s, %s: joint RMS", (*j)["scenario"].get<std::string>().c_str());
    for (int joint = 1; joint <= 5; ++joint) std::printf(" %.3f", rms(*j, joint));
    std::printf(" deg; joints 4, 5 at %.2fx, %.2fx their bound\n",
                (*j)["cramer_rao"]["rms_over_bound"][3].get<double>(),
                (*j)["cramer_rao"]["rms_over_bound"][4].get<double>());
    for (int joint = 1; joint <= 5; ++joint) EXPECT_LT(rms(*j, joint), 0.2) << "joint " << joint;
    EXPECT_LT((*j)["cramer_rao"]["rms_over_bound"][3].get<double>(), 2.0);
    EXPECT_LT((*j)["cramer_rao"]["rms_over_bound"][4].get<double>(), 2.0);
    EXPECT_EQ((*j)["frames_wrong_unflagged"].get<int>(), 0);
  }
  for (int joint = 1; joint <= 5; ++joint)
    EXPECT_LT(rms(precise, joint), rms(plain, joint) + 0.02) << "joint " << joint;
}

}  // namespace
}  // namespace armsight::harness
