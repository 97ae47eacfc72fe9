// Closed-loop runs (tools/harness/pipeline/closed_loop.hpp; docs/servo.md, docs/safety.md):
// servoing removes a hidden encoder offset to within the tracker's accuracy while the open-loop
// robot keeps it; a lost track stops the robot; the person scenario stops before contact with
// safety on and makes contact with it off; no false stop on paper_2xr200; lockstep is
// byte-identical; bad servo:/safety: input names its key.
#include "harness/pipeline/closed_loop.hpp"
#include "harness/jobs/run_job.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace armsight::harness {
namespace {

using test::ReadText;
using test::TempDir;

std::string Servo() { return test::SourceDir() + "/scenarios/servo_encoder_offsets.yaml"; }
std::string Human() { return test::SourceDir() + "/scenarios/human_enters_workspace.yaml"; }
nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

RunSummary RunIn(const Scenario& s, const std::string& dir) {
  RunOptions o;
  o.overlays = 0;
  return RunScenario(s, dir, o);
}

TEST(Servo, RemovesAHiddenEncoderOffsetToTheTrackersAccuracyWhereOpenLoopKeepsIt) {
  TempDir dir;
  const Scenario s = LoadScenario(Servo());
  const RunSummary sum = RunIn(s, dir / "servo");
  const nlohmann::json servo = Summary(dir / "servo")["servo"];
  const Eigen::VectorXd& offset = s.belief.robot.encoder_offset;
  ASSERT_EQ(offset.size(), 6);
  for (int k = 0; k < 5; ++k) {
    const double servoed = servo["servoed"]["final_joint_error_deg"][k].get<double>();
    const double open = servo["open_loop"]["final_joint_error_deg"][k].get<double>();
    // Servoed: within the tracker's own accuracy on that joint (its RMS over the run; at least 0.1
    // deg).
    EXPECT_LT(std::abs(servoed), std::max(0.1, sum.joint_rms_deg[k])) << "joint " << k + 1;
    // Open loop: the true joint is the target minus the offset, plus the sag (under 0.3 deg here).
    EXPECT_NEAR(open, -offset[k] * 180 / M_PI, 0.3) << "joint " << k + 1;
  }
  EXPECT_LT(servo["servoed"]["final_tcp_error_mm"].get<double>(), 1.0);
  EXPECT_GT(servo["open_loop"]["final_tcp_error_mm"].get<double>(), 10.0);
  EXPECT_LT(servo["servoed"]["settling_time_s"].get<double>(), 4.0);
  EXPECT_TRUE(servo["open_loop"]["settling_time_s"].is_null());  // never within 2 mm
  for (const char* f : {"servo.csv", "plots/servo_tcp_error.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("servo/") + f))) << f;
  EXPECT_NE(ReadText(dir / "servo/report.md").find("## Visual servoing"), std::string::npos);
}

TEST(Servo, LockstepClosedLoopIsByteIdentical) {
  TempDir dir;
  const Scenario s = LoadScenario(Servo(), {"duration_s=0.5"});
  RunIn(s, dir / "a");
  RunIn(s, dir / "b");
  for (const char* f : {"servo.csv", "frames.csv", "tcp_true.tum"}) {
    EXPECT_EQ(ReadText(dir / (std::string("a/") + f)), ReadText(dir / (std::string("b/") + f)))
        << f;
  }
  nlohmann::json a = Summary(dir / "a"), b = Summary(dir / "b");
  a.erase("provenance");
  b.erase("provenance");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(Servo, ALostTrackStopsTheRobotShortOfItsTarget) {
  // At 0.5 s two walls appear between the cameras and the robot: the tracker sees nothing, so
  // the controller brakes to rest and holds, short of the target.
  TempDir dir;
  const std::string walls =
      "environment.occluders=[{name: wall_front, shape: box, size: [0.05, 2.5, 2.5], path: [{t: 0, "
      "xyz: [1.0, 0, -5]}, "
      "{t: 0.49, xyz: [1.0, 0, -5]}, {t: 0.5, xyz: [1.0, 0, 0.8]}]}, {name: wall_left, shape: box, "
      "size: [2.5, 0.05, 2.5], "
      "path: [{t: 0, xyz: [0, 1.0, -5]}, {t: 0.49, xyz: [0, 1.0, -5]}, {t: 0.5, xyz: [0, 1.0, "
      "0.8]}]}]";
  const Scenario s = LoadScenario(Servo(), {"duration_s=2", walls});
  RunIn(s, dir / "blind");
  const auto rows = test::ReadCsv(dir / "blind/servo.csv");
  ASSERT_GT(rows.size(), 100u);
  const std::vector<std::string>& h = rows[0];
  const auto col = [&](const std::string& name) {
    return std::find(h.begin(), h.end(), name) - h.begin();
  };
  bool moved_before = false;
  std::vector<double> ref_after;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double t = std::stod(rows[i][0]);
    const std::string& state = rows[i][static_cast<size_t>(col("state"))];
    if (t < 0.45) moved_before = moved_before || state == "moving";
    if (t >= 0.75) {  // braking takes at most 30 / 120 s, and a few frames to call it
      EXPECT_TRUE(state == "stopping_lost" || state == "stopping_unobservable")
          << "t " << t << ": " << state;
      std::vector<double> ref;
      for (int k = 1; k <= 6; ++k)
        ref.push_back(std::stod(rows[i][static_cast<size_t>(col("q_ref_" + std::to_string(k)))]));
      if (ref_after.empty()) ref_after = ref;
      EXPECT_EQ(ref, ref_after) << "t " << t << ": the reference moved while the track was lost";
    }
  }
  EXPECT_TRUE(moved_before);
  EXPECT_GT(Summary(dir / "blind")["servo"]["servoed"]["final_tcp_error_mm"].get<double>(),
            20.0);  // stopped short
}

TEST(Safety, StopsBeforeThePersonWithSafetyOnAndStrikesThemWithItOff) {
  TempDir dir;
  RunIn(LoadScenario(Human()), dir / "on");
  RunIn(LoadScenario(Human(), {"safety.enabled=false"}), dir / "off");
  const nlohmann::json on = Summary(dir / "on")["safety"], off = Summary(dir / "off")["safety"];
  EXPECT_EQ(on["contacts_with_people"], 0);
  EXPECT_GE(on["protective_stops"].get<int>(), 1);
  EXPECT_GT(on["min_separation_m"]["true"].get<double>(), 0.1);
  EXPECT_LT(on["robot_at_rest_s"].get<double>(), 1.5);  // before the forearm is in the path (1.2 s)
  EXPECT_LT(on["reaction_time_s"].get<double>(), 0.5);
  EXPECT_GE(off["contacts_with_people"].get<int>(), 1);
  EXPECT_LT(off["min_separation_m"]["true"].get<double>(), 0.0);
  EXPECT_EQ(off["contacts"][0]["with"], "person_forearm");
  // The measured separation follows the true one (the side the cameras see) while the person is in
  // view.
  const auto rows = test::ReadCsv(dir / "on/safety.csv");
  int compared = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double measured = std::stod(rows[i][3]), truth = std::stod(rows[i][5]);
    if (!std::isfinite(measured) || truth > 1.0) continue;
    EXPECT_NEAR(measured, truth, 0.06) << "t " << rows[i][0];
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

TEST(Safety, NoFalseStopOnThePaperScenario) {
  TempDir dir;
  RunIn(LoadScenario(test::PaperScenario(), {"safety.enabled=true"}), dir / "paper");
  const nlohmann::json j = Summary(dir / "paper");
  EXPECT_FALSE(j["safety"]["people"].get<bool>());
  EXPECT_EQ(j["safety"]["protective_stops"], 0);
  EXPECT_EQ(j["safety"]["false_stops"], 0);
  EXPECT_EQ(j["safety"]["slow_cycles"], 0);
}

TEST(ClosedLoopInput, BadServoAndSafetySectionsNameTheirKeys) {
  const auto error = [](const std::string& path, const std::vector<std::string>& overrides) {
    return test::ErrorOf([&] { LoadScenario(path, overrides); });
  };
  EXPECT_EQ(error(Servo(), {"servo.target_deg=[1, 2, 3]"}),
            "--set servo.target_deg=[1, 2, 3]: servo.target_deg: expected 6 values, got 3");
  EXPECT_EQ(error(Servo(), {"servo.gain=0"}),
            "--set servo.gain=0: servo.gain: expected in [0.01, 100], got 0");
  EXPECT_EQ(error(Servo(), {"servo.target_deg=[200, 0, 0, 0, 0, 0]"}),
            "--set servo.target_deg=[200, 0, 0, 0, 0, 0]: servo.target_deg: joint 1 (joint_1): "
            "200.000000 deg is outside its limits "
            "[-165.000000, 165.000000]");
  EXPECT_EQ(error(Human(), {"safety.voxel_m=0"}),
            "--set safety.voxel_m=0: safety.voxel_m: expected in [0.001, 1], got 0");
  EXPECT_EQ(error(Human(), {"safety.workspace_max=[-2, 1, 1]"}),
            "--set safety.workspace_max=[-2, 1, 1]: safety.workspace_max: expected finite and > "
            "safety.workspace_min on every axis, got an empty box");
  EXPECT_EQ(error(Servo(), {"belief.robot.encoder_offset_deg=[1, 2]"}),
            "--set belief.robot.encoder_offset_deg=[1, 2]: belief.robot.encoder_offset_deg: "
            "expected 6 values, got 2");
}

}  // namespace
}  // namespace armsight::harness
