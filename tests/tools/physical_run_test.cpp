// `armsight run` and `render` on the physical sensor path (sensor.physics: true,
// docs/physical_sensors.md): byte-identical per seed, the infrared images written and shown, and
// the Cramér–Rao bound from the error covariance as produced: on the parametric path it is the
// independent-pixel bound (its noise is the model's, drawn per pixel: two routes, one result),
// on the physical path the matcher's correlated error makes it many times larger.
#include "harness/jobs/render_job.hpp"
#include "harness/jobs/run_job.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace armsight::harness {
namespace {

using test::ReadText;
using test::TempDir;

std::string Paper() { return test::SourceDir() + "/scenarios/paper_2xr200.yaml"; }

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

TEST(PhysicalRun, TheBoundFromTheErrorAsProducedIsTheModelsOnTheParametricPath) {
  TempDir dir;
  const Scenario parametric = LoadScenario(Paper(), {"duration_s=0.25"});
  RunScenario(parametric, dir / "p", {});
  const nlohmann::json p = Summary(dir / "p")["cramer_rao"];
  EXPECT_NEAR(p["measured_noise"]["variance_ratio"].get<double>(), 1.0, 0.05);
  EXPECT_NEAR(p["measured_noise"]["correlation_area_px"].get<double>(), 1.0, 0.1);
  EXPECT_LT(std::abs(p["measured_noise"]["correlation_1px"].get<double>()), 0.03);
  for (int j = 0; j < 5; ++j)
    EXPECT_NEAR(p["measured_rms_deg"][j].get<double>() / p["rms_deg"][j].get<double>(), 1.0, 0.05)
        << j;

  const Scenario physical = LoadScenario(Paper(), {"duration_s=0.25", "sensor.physics=true"});
  RunScenario(physical, dir / "a", {});
  RunScenario(physical, dir / "b", {});
  const nlohmann::json s = Summary(dir / "a");
  const nlohmann::json q = s["cramer_rao"];
  // The same independent-pixel bound (the geometry and the model's sigma), a far larger one from
  // the errors as the matcher made them.
  EXPECT_EQ(q["rms_deg"], p["rms_deg"]);
  EXPECT_GT(q["measured_noise"]["correlation_area_px"].get<double>(), 10);
  EXPECT_GT(q["measured_noise"]["correlation_1px"].get<double>(), 0.5);
  for (int j = 0; j < 5; ++j)
    EXPECT_GT(q["measured_rms_deg"][j].get<double>(), 5 * q["rms_deg"][j].get<double>()) << j;
  EXPECT_GT(s["robot_fill"].get<double>(), 0.8);
  EXPECT_GT(s["robot_depth_rms_mm"].get<double>(), 0);
  // Deterministic, and the infrared images are there and in the report.
  EXPECT_EQ(ReadText(dir / "a/frames.csv"), ReadText(dir / "b/frames.csv"));
  EXPECT_EQ(ReadText(dir / "a/ir/r200_front.png"), ReadText(dir / "b/ir/r200_front.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "a/ir/r200_left_preview.png"));
  EXPECT_NE(ReadText(dir / "a/report.md").find("![r200_front infrared](ir/r200_front_preview.png)"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "p/ir"));
}

TEST(PhysicalRun, RenderWritesTheInfraredImageBesideTheDepth) {
  TempDir dir;
  const Scenario s = LoadScenario(Paper(), {"sensor.physics=true"});
  RenderOptions o;
  o.frames = 2;
  RenderScenario(s, o, dir / "r", {});
  for (const char* f : {"ir_000000.png", "ir_000001.png", "ir_preview.png", "depth_000001.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("r/r200_front/") + f))) << f;
  const Scenario parametric = LoadScenario(Paper(), {});
  RenderScenario(parametric, o, dir / "q", {});
  EXPECT_FALSE(std::filesystem::exists(dir / "q/r200_front/ir_000000.png"));
}

// camera_preset: every camera of a rig becomes one device, where it stands.
TEST(PhysicalRun, CameraPresetTurnsEveryCameraIntoThatDevice) {
  const Scenario s = LoadScenario(Paper(), {"camera_preset=kinect_v1"});
  ASSERT_EQ(s.cameras.size(), 2u);
  for (const auto& c : s.cameras) {
    EXPECT_EQ(c.preset, "kinect_v1");
    EXPECT_EQ(c.intrinsics.width, 640);
    EXPECT_EQ(c.sensor.preset, "kinect_v1");
    EXPECT_EQ(c.rate_hz, 30.0);
  }
  const Scenario paper = LoadScenario(Paper(), {});
  EXPECT_TRUE(s.cameras[1].T_world_camera.isApprox(paper.cameras[1].T_world_camera));
  try {
    LoadScenario(Paper(), {"camera_preset=kinect_v3"});
    ADD_FAILURE() << "no exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("camera_preset: camera preset: expected one of"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace armsight::harness
