# The simulated OpenNI2 device: a driver plugin, libArmsightSim.so.0 (docs/openni2.md). It links
# the harness (simulator included), so it lives here, never in tracker/.
#
# OpenNI2 loads drivers from <folder of libOpenNI2.so.0 as loaded>/OpenNI2/Drivers. The build
# lays out ${CMAKE_BINARY_DIR}/openni2 so that LD_LIBRARY_PATH=build/openni2 gives every OpenNI2
# program Debian's drivers plus this one:
#   openni2/libOpenNI2.so.0            -> the system's libOpenNI2.so.0
#   openni2/OpenNI2/Drivers/lib*.so.0  -> the system's drivers (OniFile, PS1080, PSLink, ...)
#   openni2/OpenNI2/Drivers/libArmsightSim.so.0   (built there)
find_library(ARMSIGHT_OPENNI2_LIBRARY NAMES OpenNI2 REQUIRED)
get_filename_component(_oni_real "${ARMSIGHT_OPENNI2_LIBRARY}" REALPATH)
get_filename_component(_oni_dir "${_oni_real}" DIRECTORY)
set(ARMSIGHT_OPENNI2_SYSTEM_DRIVERS "${_oni_dir}/OpenNI2/Drivers")
file(GLOB _oni_drivers "${ARMSIGHT_OPENNI2_SYSTEM_DRIVERS}/lib*.so.0")
set(ARMSIGHT_OPENNI2_DIR "${CMAKE_BINARY_DIR}/openni2" CACHE INTERNAL "LD_LIBRARY_PATH for the simulated OpenNI2 device")
set(_layout_cmds
  COMMAND ${CMAKE_COMMAND} -E make_directory "${ARMSIGHT_OPENNI2_DIR}/OpenNI2/Drivers"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${_oni_dir}/libOpenNI2.so.0" "${ARMSIGHT_OPENNI2_DIR}/libOpenNI2.so.0")
foreach(d ${_oni_drivers})
  get_filename_component(n "${d}" NAME)
  list(APPEND _layout_cmds COMMAND ${CMAKE_COMMAND} -E create_symlink "${d}" "${ARMSIGHT_OPENNI2_DIR}/OpenNI2/Drivers/${n}")
endforeach()
add_custom_target(openni2_layout ALL ${_layout_cmds}
  COMMENT "OpenNI2 folder with the system's drivers and the simulated device: ${ARMSIGHT_OPENNI2_DIR}")

add_library(ArmsightSim MODULE
  dir_feed.cpp
  scenario_feed.cpp
  sim_depth_stream.cpp
  sim_device.cpp
  sim_driver.cpp
  sim_driver_config.cpp)
target_include_directories(ArmsightSim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ArmsightSim PRIVATE harness PkgConfig::OPENNI2 yaml-cpp opencv_core opencv_imgcodecs)
# Only the OpenNI2 entry points are exported: the static libraries inside stay private, so they
# never bind to the copies a host program (a test linking the harness) has.
set_target_properties(ArmsightSim PROPERTIES
  PREFIX "lib" OUTPUT_NAME "ArmsightSim" SUFFIX ".so.0"
  LIBRARY_OUTPUT_DIRECTORY "${ARMSIGHT_OPENNI2_DIR}/OpenNI2/Drivers"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(ArmsightSim PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
add_dependencies(ArmsightSim openni2_layout)
armsight_warnings(ArmsightSim)
