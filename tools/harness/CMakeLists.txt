# The commit and version the binary is built from (summary.json provenance): cmake/GitCommit.cmake
# writes build_info.cpp when CMake configures and again before every build, rewriting it only when
# the commit (or its -dirty) changed: a commit recompiles that one file, nothing else.
set(ARMSIGHT_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
set(ARMSIGHT_BUILD_INFO_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
    -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/outputs/build_info.cpp.in -DOUTPUT=${ARMSIGHT_BUILD_INFO}
    -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake)
execute_process(COMMAND ${ARMSIGHT_BUILD_INFO_COMMAND} COMMAND_ERROR_IS_FATAL ANY)
add_custom_target(armsight_build_info COMMAND ${ARMSIGHT_BUILD_INFO_COMMAND} BYPRODUCTS ${ARMSIGHT_BUILD_INFO} VERBATIM)

# harness: the application layer, where sim and tracker meet; the CLI, the simulated OpenNI2
# device and the tests use it. One library per stage folder, each linking only the stages
# before it (an arrow is "links and includes"; cmake/CheckDependencyGraph.cmake enforces it):
#
#   scenario/  the scenario file, `extends`, `--set`, the belief (what the tracker is told)
#   pipeline/  a frame set's way from source to record: the simulated source, parallel capture,
#              the tracking loop, scoring, run health, the closed loop, calibration in the loop
#   outputs/   what a run writes: records, CSV files, plots, overlays, reports, provenance, bags
#   jobs/      one subcommand each: run, track, render, calibrate, model
#   sweep/     sweep files, the runner, sweep.csv, collect, merge, report, the CI regression
#
#   scenario <- pipeline <- outputs <- jobs
#                                    <- sweep
# `harness` is all of them, for the programs that use the whole layer.
function(armsight_harness_stage stage)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  add_library(harness_${stage} STATIC ${srcs} ${ARGN})
  target_include_directories(harness_${stage} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(harness_${stage} PRIVATE ARMSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  armsight_warnings(harness_${stage})
endfunction()

armsight_harness_stage(scenario)
target_link_libraries(harness_scenario PUBLIC robots sim tracker control config nlohmann_json::nlohmann_json)

armsight_harness_stage(pipeline)
target_link_libraries(harness_pipeline PUBLIC harness_scenario sources calibration PRIVATE bags)

armsight_harness_stage(outputs ${ARMSIGHT_BUILD_INFO})
target_link_libraries(harness_outputs PUBLIC harness_pipeline PRIVATE bags opencv_core opencv_imgproc opencv_imgcodecs)
add_dependencies(harness_outputs armsight_build_info)

armsight_harness_stage(jobs)
target_link_libraries(harness_jobs PUBLIC harness_outputs PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)

armsight_harness_stage(sweep)
target_link_libraries(harness_sweep PUBLIC harness_outputs)

add_library(harness INTERFACE)
target_link_libraries(harness INTERFACE harness_jobs harness_sweep)
