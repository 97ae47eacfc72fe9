# fuzz/: the fuzz entries (plain libraries: the regression test in tests/ calls them too) and,
# with -DARMSIGHT_FUZZ=ON (clang), one libFuzzer target per entry: build*/bin/fuzz_<name>.
# tools/fuzz.sh builds and runs them; docs/reliability.md "Fuzzing". One entry library per
# project library, so that a fuzzer links (and waits for) only what it reads with.
add_library(fuzz_common STATIC entries/fuzz_input.cpp entries/scratch_dir.cpp)
target_include_directories(fuzz_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/entries)
target_compile_definitions(fuzz_common PRIVATE ARMSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
armsight_warnings(fuzz_common)

# armsight_fuzz_entries(LIB SOURCE PROJECT_LIB): the entries of one project library.
function(armsight_fuzz_entries lib source project_lib)
  add_library(${lib} STATIC ${source})
  target_link_libraries(${lib} PUBLIC fuzz_common ${project_lib})
  armsight_warnings(${lib})
endfunction()
armsight_fuzz_entries(fuzz_robots entries/robot_entries.cpp robots)
armsight_fuzz_entries(fuzz_sim entries/sim_entries.cpp sim)
armsight_fuzz_entries(fuzz_sources entries/sources_entries.cpp sources)
armsight_fuzz_entries(fuzz_harness entries/harness_entries.cpp harness)

# Every entry by name (fuzz::Targets), for tests/fuzz_regressions_test.cpp.
add_library(fuzz_entries STATIC entries/targets.cpp)
target_link_libraries(fuzz_entries PUBLIC fuzz_robots fuzz_sim fuzz_sources fuzz_harness)
armsight_warnings(fuzz_entries)

if(ARMSIGHT_FUZZ)
  # name, entry function, entry library
  set(targets
      urdf Urdf fuzz_robots  mesh_stl MeshStl fuzz_robots  mesh_obj MeshObj fuzz_robots
      mesh_dae MeshDae fuzz_robots  dh DhTable fuzz_robots  pcd Pcd fuzz_robots
      depth_dir DepthDir fuzz_sources  bag Bag fuzz_sources  rig Rig fuzz_sim
      scenario Scenario fuzz_harness  sweep Sweep fuzz_harness)
  while(targets)
    list(POP_FRONT targets name entry lib)
    add_executable(fuzz_${name} fuzzer_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE ARMSIGHT_FUZZ_ENTRY=${entry})
    target_link_libraries(fuzz_${name} PRIVATE ${lib})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    armsight_warnings(fuzz_${name})
  endwhile()
endif()
