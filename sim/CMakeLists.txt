# sim: Bullet world, OSMesa renderer, sensor models, camera rigs. The only place Bullet and
# OSMesa are linked. Sources: every sim/*.cpp (one concept per file).
# Double-precision Bullet (Debian ships both): link frames then match FK to ~1e-15.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sim STATIC ${SIM_SOURCES})
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC robots config PRIVATE PkgConfig::BULLET PkgConfig::OSMESA yaml-cpp)
armsight_warnings(sim)
