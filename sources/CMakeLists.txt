# sources: where a tracker's frames come from outside the simulator. The FrameSource interface
# and SourceOptions, the URI parser (source_uri.hpp), every source (openni2: live cameras, oni:
# recordings, dir: folders as `armsight render` writes them, TUM RGB-D folders, bag: ROS 1 bags)
# and the OpenNI2 recorder. The only library below the harness that links OpenNI2 and the bag
# library; it sees the tracker only through its frame types (tracker_frames), never its algorithms
# (cmake/CheckDependencyGraph.cmake enforces this).
pkg_check_modules(OPENNI2 REQUIRED IMPORTED_TARGET GLOBAL libopenni2)
file(GLOB SOURCES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sources STATIC ${SOURCES_SOURCES})
target_include_directories(sources PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sources
  PUBLIC tracker_frames robots config
  PRIVATE bags PkgConfig::OPENNI2 yaml-cpp opencv_core opencv_imgcodecs)
armsight_warnings(sources)
