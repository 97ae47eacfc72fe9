add_subdirectory(harness)

# The command-line program: build/bin/armsight
add_executable(armsight
  armsight/main.cpp
  armsight/cmd_calibrate.cpp
  armsight/cmd_dh.cpp
  armsight/cmd_fk.cpp
  armsight/cmd_model.cpp
  armsight/cmd_record.cpp
  armsight/cmd_render.cpp
  armsight/cmd_run.cpp
  armsight/cmd_sensor.cpp
  armsight/cmd_sweep.cpp
  armsight/cmd_track.cpp
)
target_include_directories(armsight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armsight PRIVATE harness CLI11::CLI11)
armsight_warnings(armsight)

# Generator of the bundled meshes and URDFs: build/bin/armsight-make-models REPO_ROOT
add_library(meshgen STATIC meshgen/solid.cpp meshgen/irb120_parts.cpp)
target_include_directories(meshgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshgen PUBLIC robots)
armsight_warnings(meshgen)
add_executable(armsight-make-models meshgen/make_models.cpp)
target_link_libraries(armsight-make-models PRIVATE meshgen)
armsight_warnings(armsight-make-models)

# The simulated OpenNI2 device (driver plugin) and build/openni2 (LD_LIBRARY_PATH for it).
add_subdirectory(openni2_driver)
