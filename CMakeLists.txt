cmake_minimum_required(VERSION 3.22)
project(armsight VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asks for something else.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The OpenNI2 driver plugin (tools/openni2_driver) is a shared library built from the static
# libraries, so every library is position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(ARMSIGHT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ARMSIGHT_WERROR "Treat warnings in project code as errors" OFF)
# libFuzzer targets (fuzz/, tools/fuzz.sh): clang only; instruments all project code with
# coverage, AddressSanitizer and UndefinedBehaviorSanitizer.
option(ARMSIGHT_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(ARMSIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARMSIGHT_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14), got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to project targets only (third-party headers are SYSTEM via imported targets).
function(armsight_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(ARMSIGHT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# ---- dependencies: Debian 12 packages only (tools/setup.sh installs them) ----
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
pkg_check_modules(CONSOLE_BRIDGE REQUIRED IMPORTED_TARGET console_bridge)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

# PCL's optional VTK dependency is for visualisation and VTK file formats, which armsight does
# not use; Debian's VTK config also fails without MPI installed. Keep VTK out entirely.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search registration sample_consensus
             segmentation filters features surface)
set(CMAKE_DISABLE_FIND_PACKAGE_VTK OFF)

add_subdirectory(config)
add_subdirectory(robots)
add_subdirectory(sim)
add_subdirectory(bags)
add_subdirectory(tracker)
add_subdirectory(sources)
add_subdirectory(calibration)
add_subdirectory(control)
add_subdirectory(tools)
if(ARMSIGHT_BUILD_TESTS OR ARMSIGHT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ARMSIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()


include(cmake/CheckDependencyGraph.cmake)
