# tracker: the algorithms only: frames -> clouds, the paper tracker, the articulated tracker, the
# joint filter, the published estimate's prediction. Links robots, config, PCL and nanoflann;
# never a device or file-format library (OpenNI2, bags, OpenCV) and never the simulator: it runs
# on real cameras without it (cmake/CheckDependencyGraph.cmake enforces both).
# PCL is found at the top level (tests use it too). Sources: every tracker/*.cpp; keep PCL
# headers in few of them (they are slow to compile on 2 cores).

# tracker_frames: the frame types (tracker/depth_frame.hpp: DepthFrame, FrameSet), header only.
# What a source produces and a calibration reads; they link this, not the algorithms.
add_library(tracker_frames INTERFACE)
target_include_directories(tracker_frames INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(tracker_frames INTERFACE robots Eigen3::Eigen)

find_package(nanoflann REQUIRED)
file(GLOB TRACKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tracker STATIC ${TRACKER_SOURCES})
target_include_directories(tracker PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(tracker SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# Only the PCL components the algorithms use: ${PCL_LIBRARIES} would bring pcl_io and, through
# it, OpenNI and OpenNI2 (a device library) onto the link line of everything above.
target_link_libraries(tracker PUBLIC tracker_frames robots config nanoflann::nanoflann
  PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
          ${PCL_FILTERS_LIBRARIES} ${PCL_FEATURES_LIBRARIES} ${PCL_SURFACE_LIBRARIES}
          ${PCL_REGISTRATION_LIBRARIES} yaml-cpp)
armsight_warnings(tracker)
