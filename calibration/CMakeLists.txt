# calibration: the cameras' extrinsics from depth frames. The paper's table-plane method (roll,
# pitch and height; plane_calibration.hpp), the robot as target (all six; robot_target_calibration.hpp)
# and the pose arithmetic they share (calibration_pose.hpp). Reads the tracker's frame types only
# (tracker_frames), never its algorithms or a device (cmake/CheckDependencyGraph.cmake).
find_package(nanoflann REQUIRED)
file(GLOB CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(calibration STATIC ${CALIBRATION_SOURCES})
target_include_directories(calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(calibration SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(calibration
  PUBLIC tracker_frames robots config
  PRIVATE nanoflann::nanoflann ${PCL_COMMON_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
          ${PCL_SEGMENTATION_LIBRARIES})  # not ${PCL_LIBRARIES}: no pcl_io, no OpenNI
armsight_warnings(calibration)
