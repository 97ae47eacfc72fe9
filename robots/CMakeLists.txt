# robots: model loading (urdfdom + assimp), DH tables, kinematics, link point clouds.
add_library(robots STATIC
  camera.cpp
  dh.cpp
  dh_check.cpp
  gravity.cpp
  kinematics.cpp
  link_cloud.cpp
  mesh.cpp
  collada_check.cpp
  mesh_io.cpp
  primitives.cpp
  resource_path.cpp
  robot_checks.cpp
  robot_model.cpp
  surface_cloud.cpp
  tool_mount.cpp
  urdf_loader.cpp
  urdf_xml_check.cpp
  xml_text.cpp
)
target_include_directories(robots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robots
  PUBLIC Eigen3::Eigen config
  PRIVATE urdfdom::urdfdom_model assimp::assimp yaml-cpp PkgConfig::TINYXML PkgConfig::CONSOLE_BRIDGE)
armsight_warnings(robots)
