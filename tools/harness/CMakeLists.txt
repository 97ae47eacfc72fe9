# harness: where sim and tracker meet (runner, scoring, reports); the CLI and tests use it.
add_library(harness STATIC
  bag_export.cpp
  bag_truth.cpp
  belief.cpp
  belief_calibration.cpp
  host_info.cpp
  robot_belief.cpp
  calibrate_job.cpp
  cloud_preview.cpp
  frame_writer.cpp
  fk_json.cpp
  joint_args.cpp
  model_report.cpp
  output_dir.cpp
  overlay.cpp
  plot.cpp
  plot_legend.cpp
  regression.cpp
  render_job.cpp
  robot_args.cpp
  resource_log.cpp
  run_health.cpp
  run_job.cpp
  run_outputs.cpp
  scoring.cpp
  parallel_capture.cpp
  sim_frame_source.cpp
  scenario.cpp
  scenario_tree.cpp
  sim_frames.cpp
  sweep_report.cpp
  sweep_merge.cpp
  sweep_collect.cpp
  sweep_formula.cpp
  sweep_runner.cpp
  sweep_spec.cpp
  sweep_table.cpp
  track_job.cpp
  tracker_yaml.cpp
  tracking_loop.cpp
  truth_table.cpp
)
target_include_directories(harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(harness PRIVATE ARMSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(harness
  PUBLIC robots sim tracker bags nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
armsight_warnings(harness)
