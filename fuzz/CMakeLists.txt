# fuzz/: the fuzz entries (a plain library: the regression test in tests/ calls them too) and,
# with -DARMSIGHT_FUZZ=ON (clang), one libFuzzer target per entry: build*/bin/fuzz_<name>.
# tools/fuzz.sh builds and runs them; docs/reliability.md "Fuzzing".
add_library(fuzz_entries STATIC
  entries/config_entries.cpp
  entries/data_entries.cpp
  entries/robot_entries.cpp
  entries/scratch_dir.cpp
  entries/targets.cpp
)
target_include_directories(fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/entries)
target_compile_definitions(fuzz_entries PRIVATE ARMSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_entries PUBLIC harness)
armsight_warnings(fuzz_entries)

if(ARMSIGHT_FUZZ)
  set(ARMSIGHT_FUZZ_TARGETS scenario sweep rig urdf mesh_stl mesh_obj mesh_dae dh pcd depth_dir)
  foreach(name ${ARMSIGHT_FUZZ_TARGETS})
    add_executable(fuzz_${name} fuzzer_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE ARMSIGHT_FUZZ_TARGET="${name}")
    target_link_libraries(fuzz_${name} PRIVATE fuzz_entries)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    armsight_warnings(fuzz_${name})
  endforeach()
  list(TRANSFORM ARMSIGHT_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE fuzz_bins)
  add_custom_target(fuzzers DEPENDS ${fuzz_bins})
endif()
