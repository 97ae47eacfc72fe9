#pragma once
/// @file `armsight render`: a scenario's camera frames written to files.

#include "harness/outputs/bag_export.hpp"
#include "harness/scenario/scenario.hpp"

#include <functional>
#include <string>

namespace armsight::harness {

struct RenderOptions {
  int frames = 1;  ///< frames per camera, at each camera's own rate from t = 0
  /// `--bag FILE.bag`: the frames, the truth and the fused clouds as a ROS 1 bag
  /// (harness/outputs/bag_export.hpp); committed when the render completes.
  BagExportOptions bag;
};

struct RenderSummary {
  int frames = 0;
  int cameras = 0;
  double valid_fraction = 0;  ///< of all pixels, over all frames and cameras
  std::string preview_path;
};

/// Writes into `out_dir`:
///   cameras.yaml, labels.yaml, truth.csv (time and true joint angles of every frame),
///   contacts.csv (robot contacts found by the Bullet world)
///   CAMERA/camera_info.yaml; CAMERA/depth_NNNNNN.png (16-bit mm), label_NNNNNN.png,
///   preview_NNNNNN.png; cloud_NNNNNN.pcd (all cameras fused, world frame, with labels);
///   preview.png (frame 0 of every camera, stacked); with options.bag also the bag.
/// `progress(done, total)` is called after each camera frame.
RenderSummary RenderScenario(const Scenario& scenario, const RenderOptions& options,
                             const std::string& out_dir,
                             const std::function<void(int, int)>& progress = {});

}  // namespace armsight::harness
