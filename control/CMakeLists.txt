# control: what turns the tracker's estimate into robot motion, and what keeps it from a person.
# The visual-servoing controller (servo_controller.hpp), the robot command interface a simulator
# or a real robot's streaming driver implements (robot_interface.hpp), the obstacles the tracked
# robot does not explain (obstacle_detector.hpp) and speed-and-separation monitoring
# (separation_monitor.hpp). It runs on a real robot: robots, config and the tracker's algorithms
# (back_projection.hpp) only; never the simulator, a frame source or a device library
# (cmake/CheckDependencyGraph.cmake enforces this).
find_package(nanoflann REQUIRED)
file(GLOB CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(control STATIC ${CONTROL_SOURCES})
target_include_directories(control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(control PUBLIC robots config tracker PRIVATE nanoflann::nanoflann)
armsight_warnings(control)
