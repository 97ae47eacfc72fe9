# Finds Debian 12's ROS 1 bag library (librosbag-storage-dev) and the message headers
# (libsensor-msgs-dev, libtf2-msgs-dev) without ROS or catkin: Debian's rosbag_storageConfig.cmake
# and rosbag_storage.pc need ROS 2's ament and pluginlib tooling, so neither is usable here.
# rosbag/bag.h includes pluginlib (for its encryption plugins), which Debian installs as ROS 2's
# pluginlib under /usr/include/<name>/<name>; those folders go on the include path too.
#
# Defines the imported target RosbagStorage::RosbagStorage (headers as SYSTEM).
find_path(ROSBAG_STORAGE_INCLUDE_DIR rosbag/bag.h)
find_path(ROSBAG_SENSOR_MSGS_INCLUDE_DIR sensor_msgs/Image.h)
find_path(ROSBAG_TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h)
set(_rosbag_nested_includes "")
foreach(_header pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
                rcutils/types.h ament_index_cpp/get_package_prefix.hpp)
  get_filename_component(_pkg ${_header} DIRECTORY)
  find_path(ROSBAG_${_pkg}_INCLUDE_DIR ${_header} PATH_SUFFIXES ${_pkg})
  if(ROSBAG_${_pkg}_INCLUDE_DIR)
    list(APPEND _rosbag_nested_includes ${ROSBAG_${_pkg}_INCLUDE_DIR})
  endif()
endforeach()
set(_rosbag_libs "")
set(_rosbag_missing "")
foreach(_lib rosbag_storage roslz4 rostime cpp_common roscpp_serialization console_bridge)
  find_library(ROSBAG_${_lib}_LIBRARY ${_lib})
  if(ROSBAG_${_lib}_LIBRARY)
    list(APPEND _rosbag_libs ${ROSBAG_${_lib}_LIBRARY})
  else()
    list(APPEND _rosbag_missing ${_lib})
  endif()
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(RosbagStorage
  REQUIRED_VARS ROSBAG_STORAGE_INCLUDE_DIR ROSBAG_SENSOR_MSGS_INCLUDE_DIR ROSBAG_TF2_MSGS_INCLUDE_DIR
                ROSBAG_rosbag_storage_LIBRARY ROSBAG_roslz4_LIBRARY ROSBAG_rostime_LIBRARY
                ROSBAG_cpp_common_LIBRARY ROSBAG_roscpp_serialization_LIBRARY ROSBAG_console_bridge_LIBRARY
  FAIL_MESSAGE "ROS 1 bag support needs Debian packages librosbag-storage-dev libsensor-msgs-dev libtf2-msgs-dev (tools/setup.sh installs them)")

if(RosbagStorage_FOUND AND NOT TARGET RosbagStorage::RosbagStorage)
  add_library(RosbagStorage::RosbagStorage INTERFACE IMPORTED)
  set_target_properties(RosbagStorage::RosbagStorage PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${ROSBAG_STORAGE_INCLUDE_DIR};${_rosbag_nested_includes}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${ROSBAG_STORAGE_INCLUDE_DIR};${_rosbag_nested_includes}"
    INTERFACE_LINK_LIBRARIES "${_rosbag_libs}")
endif()
