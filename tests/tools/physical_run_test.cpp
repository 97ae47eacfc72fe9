// `armsight run` and `render` on the physical sensor path (sensor.physics: true,
// docs/physical_sensors.md): byte-identical per seed, the infrared images written and shown, and
// the Cramér–Rao bound from the error covariance as produced: on the parametric path it is the
// independent-pixel bound (its noise is the model's, drawn per pixel: two routes, one result),
// on the physical path the matcher's correlated error makes it many times larger.
#include "harness/jobs/render_job.hpp"
#include "harness/jobs/run_job.hpp"

#include "sim/sensors/sensor_model_yaml.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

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

namespace armsight::harness {
namespace {

// A physical-path setting that cannot work is refused before anything runs, naming the key as
// the user wrote it; nothing is written.
TEST(PhysicalRun, TheCommandLineRefusesSettingsThatCannotWork) {
  TempDir dir;
  struct Case {
    std::string args, err;
  };
  const std::string paper = Paper(), tof = test::SourceDir() + "/scenarios/tof_2x.yaml";
  const std::vector<Case> cases = {
      {"run " + paper + " --out " + dir / "a" +
           " --set sensor.physics=true --set sensor.physical.dots=0",
       "armsight run: error: --set sensor.physical.dots=0: sensor.physical.dots: expected an "
       "integer in [1, 10000000], got 0"},
      {"render " + paper + " --out " + dir / "b" +
           " --set sensor.physics=true --set sensor.physical.disparities=256 --set "
           "sensor.physical.min_disparity_px=230",
       "armsight render: error: --set sensor.physical.disparities=256: "
       "sensor.physical.disparities: expected a search (min_disparity_px .. + disparities - 1, "
       "plus the 7 px window) narrower than the image (480 px), got 256"},
      {"run " + tof + " --out " + dir / "c" +
           " --set sensor.physics=true --set sensor.tof.phase_capture_s=0",
       "armsight run: error: --set sensor.tof.phase_capture_s=0: sensor.tof.phase_capture_s: "
       "expected > 0 with sensor.physics: true (the captures integrate light over it), got 0"},
      {"calibrate " + paper +
           " --set sensor.physics=true --set "
           "'sensor.physical.emitter_position_m=[0, 0.3, 0]'",
       "armsight calibrate: error: --set sensor.physical.emitter_position_m=[0, 0.3, 0]: "
       "sensor.physical.emitter_position_m[1]: expected in [-0.25, 0.25] (inside the camera "
       "body), got 0.3"},
      {"sensor ideal --out " + dir / "d",
       "armsight sensor: error: sensor preset 'ideal': ideal has no noise to measure; expected a "
       "real device's"},
  };
  for (const auto& c : cases) {
    const auto r = test::RunCommand(test::Armsight() + " " + c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args;
    EXPECT_EQ(r.err, c.err + "\n") << c.args;
  }
  for (const char* d : {"a", "b", "c", "d"}) EXPECT_FALSE(std::filesystem::exists(dir / d)) << d;
}

}  // namespace
}  // namespace armsight::harness

namespace armsight::harness {
namespace {

// `armsight sensor`: both paths on planes beside the published curve, and the fast path fitted
// to the physical one; the same bytes twice (every plane is seeded).
TEST(PhysicalRun, TheSensorCommandMeasuresBothPathsAndFitsTheFastOne) {
  TempDir dir;
  for (const char* d : {"a", "b"}) {
    const auto r =
        test::RunCommand(test::Armsight() + " sensor realsense_r200 --frames 1 --out " + dir / d);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* f : {"sensor_figures.csv", "fit.yaml", "report.md", "plots/rms_vs_distance.png",
                        "plots/fill_vs_angle.png"})
    EXPECT_EQ(ReadText(dir / (std::string("a/") + f)), ReadText(dir / (std::string("b/") + f)))
        << f;
  const std::string report = ReadText(dir / "a/report.md");
  EXPECT_NE(report.find("Intel's depth-RMS relation"), std::string::npos);
  EXPECT_NE(report.find("| 1.50 | 6.06 |"), std::string::npos);  // z^2 0.08 / (424 x 0.07)
  const std::string fit = ReadText(dir / "a/fit.yaml");
  EXPECT_NE(fit.find("disparity_sigma_px:"), std::string::npos);
  EXPECT_NE(fit.find("preset: realsense_r200"), std::string::npos);
  // It is a scenario's `sensor:` block as it stands.
  const config::YamlReader reader(dir / "a/fit.yaml");
  const sim::SensorModel m = sim::SensorModelFromYaml(YAML::LoadFile(dir / "a/fit.yaml")["sensor"],
                                                      reader, "sensor", sim::SensorModel{});
  EXPECT_EQ(m.preset, "realsense_r200");
  EXPECT_GT(m.structured_light.disparity_sigma_px, 0.08);  // the census matcher's, above Intel's
  EXPECT_LT(m.structured_light.disparity_sigma_px, 0.16);
}

}  // namespace
}  // namespace armsight::harness
