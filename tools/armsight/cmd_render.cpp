#include "armsight/commands.hpp"
#include "armsight/bag_options.hpp"
#include "armsight/cli_checks.hpp"
#include "armsight/progress_line.hpp"

#include "harness/jobs/render_job.hpp"
#include "harness/scenario/scenario.hpp"

#include <cstdio>
#include <filesystem>

namespace armsight::cli {

void AddRender(CLI::App& app) {
  struct Args {
    std::string scenario;
    std::string out;
    int frames = 1;
    bool force = false;
    std::vector<std::string> set;
    BagArgs bag;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a scenario's cameras: per camera and frame a 16-bit depth PNG (mm), a label PNG, "
      "a colourised preview and camera_info YAML (physical sensors: also a 16-bit infrared PNG, "
      "ir_NNNNNN.png, and ir_preview.png); per frame a fused world-frame PCD.");
  cmd->add_option("scenario", args->scenario, "scenario YAML (e.g. scenarios/paper_2xr200.yaml)")
      ->required()
      ->check(InputFile());
  cmd->add_option("--out", args->out, "output folder")->required();
  AddSetOption(cmd, args->set);
  cmd->add_option("--frames", args->frames, "frames per camera, at each camera's rate from t = 0")
      ->capture_default_str()
      ->check(IntegerBetween(1, 100000));
  AddBagOptions(
      cmd, args->bag,
      "every camera frame, the true joints (/joint_states) and the fused cloud (/armsight/cloud)");
  AddForce(cmd, args->force);
  cmd->callback([args] {
    const harness::Scenario s = harness::LoadScenario(args->scenario, args->set);
    harness::RenderOptions options;
    options.frames = args->frames;
    options.bag = BagOptions(args->bag, args->force);
    harness::OutputDir dir(args->out, args->force);
    ProgressLine line;
    const std::string what = "render " + s.name;
    const harness::RenderSummary r = InOutputDir(dir, [&](const std::string& folder) {
      return harness::RenderScenario(s, options, folder, [&](int done, int total) {
        line.Show(CountProgress(what, "camera frame", done, total, line.ElapsedSeconds()),
                  done == total);
      });
    });
    std::printf(
        "rendered %d frame(s) x %d camera(s) of %s into %s (%.1f %% of pixels valid)\npreview: "
        "%s\n",
        r.frames, r.cameras, s.name.c_str(), args->out.c_str(), 100.0 * r.valid_fraction,
        (std::filesystem::path(args->out) / "preview.png").c_str());
    if (!args->bag.path.empty()) std::printf("bag: %s\n", args->bag.path.c_str());
  });
}

}  // namespace armsight::cli
