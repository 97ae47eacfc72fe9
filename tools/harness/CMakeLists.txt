# The commit and version the binary is built from (summary.json provenance): cmake/GitCommit.cmake
# writes build_info.cpp when CMake configures and again before every build, rewriting it only when
# the commit (or its -dirty) changed: a commit recompiles that one file, nothing else.
set(ARMSIGHT_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
set(ARMSIGHT_BUILD_INFO_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
    -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/build_info.cpp.in -DOUTPUT=${ARMSIGHT_BUILD_INFO}
    -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake)
execute_process(COMMAND ${ARMSIGHT_BUILD_INFO_COMMAND} COMMAND_ERROR_IS_FATAL ANY)
add_custom_target(armsight_build_info COMMAND ${ARMSIGHT_BUILD_INFO_COMMAND} BYPRODUCTS ${ARMSIGHT_BUILD_INFO} VERBATIM)

# harness: where sim and tracker meet (runner, scoring, reports); the CLI and tests use it.
add_library(harness STATIC
  bag_export.cpp
  bag_truth.cpp
  ${ARMSIGHT_BUILD_INFO}
  belief.cpp
  belief_calibration.cpp
  host_info.cpp
  robot_belief.cpp
  calibrate_job.cpp
  closed_loop.cpp
  closed_loop_outputs.cpp
  closed_loop_yaml.cpp
  sim_robot.cpp
  bound_outputs.cpp
  cloud_preview.cpp
  frame_writer.cpp
  fk_json.cpp
  joint_args.cpp
  model_report.cpp
  output_dir.cpp
  overlay.cpp
  plot.cpp
  plot_legend.cpp
  provenance.cpp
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
  PUBLIC robots sim tracker bags control nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
add_dependencies(harness armsight_build_info)
armsight_warnings(harness)
