// The true robot is ABB's CAD (robots/irb120_cad) and the tracker holds the procedural model
// (robots/irb120), whose surface is 5-45 mm off in places (docs/model_error.md): with its exact-
// model settings the tracker gives up (the residual gate fails on every frame); told the model is
// good to 2 cm (tracker.articulated.model_accuracy_m), it refines the model from the data and
// tracks within a degree, with a std that covers its error and no frame confidently wrong.
#include "harness/jobs/run_job.hpp"

#include "test_util.hpp"
#include "tracker/articulated_config.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace armsight::harness {
namespace {

using test::ReadText;
using test::TempDir;

/// The paper's rig, the CAD robot as the truth, the procedural one as the tracker's model, a
/// sine of joints 1-5 at 45 deg/s from a working pose.
std::string WriteScenario(const TempDir& dir) {
  const std::string src = test::SourceDir();
  const std::string path = dir / "cad_truth.yaml";
  std::ofstream(path) << "extends: " << src << "/scenarios/paper_2xr200.yaml\n"
                      << "name: cad_truth_procedural_belief\n"
                      << "robot: {path: " << src << "/robots/irb120_cad}\n"
                      << "belief: {robot: {model: " << src << "/robots/irb120}}\n"
                      << "trajectory:\n"
                      << "  start_deg: [20, 25, -15, 0, 40, 0]\n"
                      << "  segments:\n"
                      << "    - {type: sine, amplitude_deg: [7, 7, 7, 7, 7, 0], "
                         "peak_speed_deg_s: [45, 45, 45, 45, 45, 0], duration_s: 1}\n"
                      << "duration_s: 1\n";
  return path;
}

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

TEST(ModelErrorRun, TheProceduralModelOfTheCadRobotTracksWithinADegreeWhenItsAccuracyIsStated) {
  TempDir dir;
  const std::string path = WriteScenario(dir);
  // As if exact: the 10 mm residual gate fails at once, and the track is lost throughout.
  RunScenario(LoadScenario(path), dir / "exact", {});
  const nlohmann::json e = Summary(dir / "exact");
  EXPECT_GT(e["frames_lost"].get<int>(), 0.9 * e["frames"].get<int>());

  const Scenario stated = LoadScenario(path, {"tracker.articulated.model_accuracy_m=0.02"});
  RunScenario(stated, dir / "stated", {});
  RunScenario(stated, dir / "again", {});
  const nlohmann::json s = Summary(dir / "stated");
  EXPECT_EQ(s["frames_lost"].get<int>(), 0);
  EXPECT_EQ(s["frames_wrong_unflagged"].get<int>(), 0);
  EXPECT_LT(s["joint_rms_deg_mean"].get<double>(), 1.0);
  EXPECT_LT(s["tcp_rms_mm"].get<double>(), 5.0);
  for (int j = 0; j < 5; ++j) {
    EXPECT_LT(s["joint_rms_deg"][j].get<double>(), 2.0) << "joint " << j + 1;
    // The std covers the error: the model's inaccuracy is in it.
    EXPECT_LT(s["joint_std_z_rms"][j].get<double>(), 1.5) << "joint " << j + 1;
  }
  // Refinement is deterministic: the same frames, byte for byte.
  EXPECT_EQ(ReadText(dir / "stated/frames.csv"), ReadText(dir / "again/frames.csv"));

  // Without the refinement the stated accuracy alone widens the gate and the std, but the model's
  // missing parts still pull the wrist off.
  RunScenario(LoadScenario(path, {"tracker.articulated.model_accuracy_m=0.02",
                                  "tracker.articulated.refine_model=false"}),
              dir / "unrefined", {});
  EXPECT_GT(Summary(dir / "unrefined")["joint_rms_deg_mean"].get<double>(),
            3 * s["joint_rms_deg_mean"].get<double>());
}

TEST(ModelErrorRun, RefinementSettingsAreChecked) {
  tracker::ArticulatedConfig c;
  c.refine.voxel_m = -1;
  try {
    c.ValidateOrThrow();
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "articulated.refine_voxel_m: expected > 0, got -1");
  }
  c = {};
  c.model_accuracy_m = -0.01;
  EXPECT_THROW(c.ValidateOrThrow(), std::exception);
  // The gate in residual stds: 2 x 5 mm for an exact model, the model's accuracy in quadrature.
  c = {};
  EXPECT_DOUBLE_EQ(c.MaxResidual(), 0.010);
  c.model_accuracy_m = 0.012;
  EXPECT_NEAR(c.MaxResidual(), 2 * 0.013, 1e-12);
  c.max_residual_m = 0.05;
  EXPECT_DOUBLE_EQ(c.MaxResidual(), 0.05);
  EXPECT_FALSE(tracker::ArticulatedConfig{}.Refines());
}

}  // namespace
}  // namespace armsight::harness
