# sim: the simulated world and its cameras, in stages (one folder each; an arrow is "includes"):
#   world/    what the scenario describes: environment (table, obstacles, occluders), trajectories
#   physics/  the Bullet world that moves the robot along its trajectory (ground truth over time)
#   render/   the scene and the OSMesa renderer: exact depth, normals and labels per pixel
#   sensors/  the depth sensor models (structured light, ToF) and the Cramér–Rao bound
#   cameras/  presets, rigs, and one camera's capture (render + sensor model)
#   world <- physics;  world <- render <- sensors <- cameras  (cmake/CheckDependencyGraph.cmake)
# The only place Bullet and OSMesa are linked; OpenCV's calib3d for the D4xx-class matcher (StereoSGBM).
# Double-precision Bullet (Debian ships both): link frames then match FK to ~1e-15.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(sim STATIC ${SIM_SOURCES})
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC robots config
  PRIVATE PkgConfig::BULLET PkgConfig::OSMESA yaml-cpp opencv_core opencv_calib3d)
armsight_warnings(sim)
