find_package(GTest REQUIRED)
# tools/sanitize.sh sets 5: tests run several times slower under ASan + UBSan.
set(ARMSIGHT_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on the ctest timeouts of the slow tests")
math(EXPR ARMSIGHT_OPENNI2_TIMEOUT "120 * ${ARMSIGHT_TEST_TIMEOUT_SCALE}")
math(EXPR ARMSIGHT_SWEEP_TIMEOUT "900 * ${ARMSIGHT_TEST_TIMEOUT_SCALE}")
include(GoogleTest)

# armsight_test(NAME SOURCES... LIBS ...): one GoogleTest executable, its tests registered in ctest.
function(armsight_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ARMSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             ARMSIGHT_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                             ARMSIGHT_TEST_TIMEOUT_SCALE=${ARMSIGHT_TEST_TIMEOUT_SCALE})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${T_LIBS})
  armsight_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

armsight_test(robots_test
  SOURCES robots/dh_test.cpp robots/gravity_test.cpp robots/kinematics_test.cpp robots/link_cloud_test.cpp
          robots/mesh_io_test.cpp robots/mesh_test.cpp robots/primitives_test.cpp
          robots/resource_path_test.cpp robots/surface_cloud_test.cpp robots/tool_mount_test.cpp
          robots/urdf_loader_test.cpp robots/cad_robot_test.cpp
  LIBS robots ${PCL_LIBRARIES})
# The PCD reader cross-check uses PCL's reader (a second route to the same file).
target_include_directories(robots_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

# sim_test: every tests/sim/*_test.cpp
file(GLOB SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*_test.cpp)
if(SIM_TESTS)
  armsight_test(sim_test SOURCES ${SIM_TESTS} LIBS sim)
endif()

# tracker_test: every tests/tracker/*_test.cpp (the tests may use the simulator to make frames;
# the tracker library itself never links it)
file(GLOB TRACKER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tracker/*_test.cpp)
if(TRACKER_TESTS)
  armsight_test(tracker_test SOURCES ${TRACKER_TESTS} LIBS tracker sim ${PCL_LIBRARIES} opencv_core opencv_imgcodecs)
  target_include_directories(tracker_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
endif()

# sources_test: every tests/sources/*_test.cpp (dir:, TUM RGB-D, the URI parser; the OpenNI2
# sources are tested against the simulated device in openni2_test)
file(GLOB SOURCES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sources/*_test.cpp)
armsight_test(sources_test SOURCES ${SOURCES_TESTS} LIBS sources opencv_core opencv_imgcodecs)

# calibration_test: every tests/calibration/*_test.cpp (frames made by the simulator)
file(GLOB CALIBRATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/calibration/*_test.cpp)
armsight_test(calibration_test SOURCES ${CALIBRATION_TESTS} LIBS calibration sim)

# control_test: every tests/control/*_test.cpp (the tests may use the simulator to make frames;
# the control library itself never links it)
file(GLOB CONTROL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/control/*_test.cpp)
if(CONTROL_TESTS)
  armsight_test(control_test SOURCES ${CONTROL_TESTS} LIBS control sim)
endif()

armsight_test(tools_test
  SOURCES tools/cli_test.cpp tools/joint_args_test.cpp tools/meshgen_test.cpp tools/model_report_test.cpp
          tools/render_test.cpp tools/calibrate_test.cpp
          tools/plot_test.cpp tools/regression_test.cpp tools/sweep_test.cpp tools/sweep_faults_test.cpp
          tools/scenario_test.cpp tools/run_test.cpp tools/sweep_real_test.cpp
          tools/scoring_test.cpp tools/track_test.cpp tools/output_dir_test.cpp tools/soak_test.cpp
          tools/run_health_test.cpp tools/belief_test.cpp tools/robot_belief_test.cpp tools/sweep_formula_test.cpp
          tools/sweep_list_test.cpp tools/sim_threads_test.cpp tools/progress_test.cpp
          tools/plot_legend_test.cpp tools/bag_test.cpp tools/provenance_test.cpp tools/closed_loop_test.cpp
          tools/physical_run_test.cpp tools/model_error_run_test.cpp
  LIBS harness)
add_dependencies(tools_test armsight armsight-make-models)
# A stand-in for `armsight run` in the sweep engine's tests (tests/tools/stub_run.cpp).
add_executable(armsight-stub-run tools/stub_run.cpp)
armsight_warnings(armsight-stub-run)
add_dependencies(tools_test armsight-stub-run)
target_link_libraries(tools_test PRIVATE opencv_core opencv_imgcodecs)  # plot_test reads PNGs back

# openni2_test: every tests/openni2/*_test.cpp, against the simulated OpenNI2 device
# (tools/openni2_driver). LD_LIBRARY_PATH=build/openni2 makes OpenNI2 load it; ctest runs each
# test in its own process, so each sets its ARMSIGHT_SIM_* environment before OpenNI2 starts.
file(GLOB OPENNI2_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openni2/*_test.cpp)
add_executable(openni2_test ${OPENNI2_TESTS})
target_include_directories(openni2_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tools)
target_include_directories(openni2_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(openni2_test PRIVATE ARMSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                ARMSIGHT_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                ARMSIGHT_TEST_TIMEOUT_SCALE=${ARMSIGHT_TEST_TIMEOUT_SCALE})
target_link_libraries(openni2_test PRIVATE GTest::gtest_main harness PkgConfig::OPENNI2 ${PCL_LIBRARIES})
armsight_warnings(openni2_test)
add_dependencies(openni2_test ArmsightSim armsight)
# ARMSIGHT_OPENNI2_TEST_PRELOAD (tools/sanitize.sh): libraries preloaded into these tests and the
# armsight runs they start. It keeps OpenNI2's drivers mapped at exit, so that LeakSanitizer can
# name their frames and reach what their globals hold (docs/reliability.md).
set(ARMSIGHT_OPENNI2_TEST_PRELOAD "" CACHE STRING "LD_PRELOAD for the OpenNI2 tests (sanitizer builds)")
set(openni2_preload)
if(ARMSIGHT_OPENNI2_TEST_PRELOAD)
  set(openni2_preload ENVIRONMENT_MODIFICATION "LD_PRELOAD=set:${ARMSIGHT_OPENNI2_TEST_PRELOAD}")
endif()
gtest_discover_tests(openni2_test DISCOVERY_TIMEOUT 60 TEST_PREFIX "openni2."
  PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=${ARMSIGHT_OPENNI2_DIR}" TIMEOUT ${ARMSIGHT_OPENNI2_TIMEOUT}
             ${openni2_preload})

# Independent reference: PyKDL builds the chain from the URDF XML itself and computes FK; the
# script compares `armsight fk` with it for random configurations (bundled and third-party URDF).
add_test(NAME fk_matches_pykdl_reference
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/robots/fk_reference.py
                 ${CMAKE_BINARY_DIR}/bin/armsight
                 ${PROJECT_SOURCE_DIR}/robots/irb120/irb120.urdf
                 ${PROJECT_SOURCE_DIR}/tests/data/abb_irb120_support/urdf/irb120_3_58.urdf)

# Benchmarks (Google Benchmark; not part of ctest): build/bin/armsight_benchmarks
find_package(benchmark REQUIRED)
file(GLOB BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*.cpp)
add_executable(armsight_benchmarks ${BENCHMARK_SOURCES})
target_compile_definitions(armsight_benchmarks PRIVATE ARMSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(armsight_benchmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armsight_benchmarks PRIVATE harness sim tracker benchmark::benchmark)
armsight_warnings(armsight_benchmarks)

# The CI regression (scenarios/sweeps/ci_regression.yaml): a small lockstep sweep, both trackers
# x both sensor kinds x 2 seeds, compared run by run with scenarios/baselines/ci_regression.csv
# within the sweep file's tolerances; exit code 3 (a failure) when accuracy got worse or a run
# lost track where it did not. About 2 minutes on 2 cores.
add_test(NAME ci_regression_sweep
         COMMAND /bin/sh -c "rm -rf '${CMAKE_BINARY_DIR}/ci_regression' && '${CMAKE_BINARY_DIR}/bin/armsight' sweep '${PROJECT_SOURCE_DIR}/scenarios/sweeps/ci_regression.yaml' --out '${CMAKE_BINARY_DIR}/ci_regression' --jobs 2")
set_tests_properties(ci_regression_sweep PROPERTIES TIMEOUT ${ARMSIGHT_SWEEP_TIMEOUT})

# config_test: the configuration layer (config/) and the messages of every config section.
file(GLOB CONFIG_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/*_test.cpp)
armsight_test(config_test SOURCES ${CONFIG_TESTS} LIBS harness)

# Every input of fuzz/regressions/<target>/ (inputs the fuzzers found, fixed since) replayed
# through the same entry functions as the libFuzzer targets (fuzz/entries), in the gcc build.
armsight_test(fuzz_regressions_test SOURCES fuzz_regressions_test.cpp LIBS fuzz_entries)
