# tracker: frames -> clouds, the paper tracker, the articulated tracker, calibration, frame
# sources. Links robots, PCL, nanoflann and OpenNI2; never Bullet or OSMesa (it must run on real
# cameras without the simulator; cmake/CheckDependencyGraph.cmake enforces this).
# PCL is found at the top level (tests use it too). Sources: every tracker/*.cpp; keep PCL
# headers in few of them (they are slow to compile on 2 cores).
find_package(nanoflann REQUIRED)
pkg_check_modules(OPENNI2 REQUIRED IMPORTED_TARGET GLOBAL libopenni2)
file(GLOB TRACKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tracker STATIC ${TRACKER_SOURCES})
target_include_directories(tracker PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(tracker SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(tracker PUBLIC robots config nanoflann::nanoflann PRIVATE bags ${PCL_LIBRARIES} PkgConfig::OPENNI2 yaml-cpp opencv_core opencv_imgcodecs)
armsight_warnings(tracker)
