# bags: ROS 1 bags in and out (Debian's librosbag_storage and message headers, no ROS install).
# Plain data at its interface (bags/bag_types.hpp): no other library sees a ROS header, and only
# bag_writer.cpp and bag_reader.cpp include them (bag_structure.cpp: roslz4's C header only). Depends on robots (camera intrinsics) only.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(RosbagStorage REQUIRED)
find_package(BZip2 REQUIRED)
add_library(bags STATIC bag_types.cpp bag_writer.cpp bag_reader.cpp bag_structure.cpp)
target_include_directories(bags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bags PUBLIC robots PRIVATE RosbagStorage::RosbagStorage BZip2::BZip2)
armsight_warnings(bags)
