# Enforces the one-way dependency graph of docs/architecture.md at configure time, twice:
#  - by links: no target links (directly or through another) what it must never link;
#  - by includes: no source file includes a header of a folder it may not use, so that a wrong-way
#    tie between two files of one library (or two stages of the harness) fails as a link would.
#
#   config <- robots <- sim (Bullet, OSMesa)          robots <- bags (rosbag_storage)
#   robots <- tracker_frames <- tracker (PCL, nanoflann)
#   tracker_frames <- sources (OpenNI2, bags, OpenCV)   tracker_frames <- calibration (PCL)
#   tracker <- control
#   all of them <- harness: scenario <- pipeline <- outputs <- jobs, sweep
function(_armsight_collect_links target out)
  set(seen ${${out}})
  if(NOT TARGET ${target} OR ${target} IN_LIST seen)
    return()
  endif()
  list(APPEND seen ${target})
  get_target_property(type ${target} TYPE)
  set(props INTERFACE_LINK_LIBRARIES)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    list(APPEND props LINK_LIBRARIES)
  endif()
  foreach(prop ${props})
    get_target_property(libs ${target} ${prop})
    if(libs)
      foreach(lib ${libs})
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
        if(TARGET ${lib})
          _armsight_collect_links(${lib} seen)
        else()
          list(APPEND seen ${lib})
        endif()
      endforeach()
    endif()
  endforeach()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

function(armsight_forbid_links target)
  set(deps "")
  _armsight_collect_links(${target} deps)
  foreach(forbidden ${ARGN})
    foreach(dep ${deps})
      if(dep MATCHES "${forbidden}")
        message(FATAL_ERROR "dependency graph: '${target}' must not link '${dep}' (matches '${forbidden}')")
      endif()
    endforeach()
  endforeach()
endfunction()


# ---- by links ----
set(_openni "[Oo][Pp][Ee][Nn][Nn][Ii]")  # OpenNI, OpenNI2, PkgConfig::OPENNI2, libOpenNI2.so
set(_device_and_formats ${_openni} "[Rr]osbag" "^bags$" "opencv" "pcl_io" "^sources$")
set(_simulator "^sim$" "BULLET" "[Bb]ullet" "OSMESA" "OSMesa")
set(_harness "^harness")
armsight_forbid_links(config "^robots$" "^tracker" "^sources$" "^calibration$" "^control$" ${_harness}
                      ${_simulator} ${_device_and_formats} "pcl_" "nanoflann" "urdfdom" "assimp")
armsight_forbid_links(robots "^tracker" "^sources$" "^calibration$" "^control$" ${_harness} ${_simulator}
                      ${_device_and_formats} "pcl_")
armsight_forbid_links(bags "^tracker" "^sources$" "^calibration$" "^control$" ${_harness} ${_simulator} "pcl_" ${_openni})
armsight_forbid_links(sim "^tracker" "^sources$" "^calibration$" "^control$" "^bags$" ${_harness} "pcl_" ${_openni}
                      "nanoflann")
# The tracker runs on real cameras without the simulator, and links no device or file format.
armsight_forbid_links(tracker "^sources$" "^calibration$" "^control$" ${_harness} ${_simulator} ${_device_and_formats})
# No source and no calibration links the tracker's algorithms (only tracker_frames, its types).
armsight_forbid_links(sources "^tracker$" "^calibration$" "^control$" ${_harness} ${_simulator} "pcl_" "nanoflann")
armsight_forbid_links(calibration "^tracker$" "^sources$" "^control$" ${_harness} ${_simulator} ${_device_and_formats})
# The controller runs on a real robot: no simulator, no frame source, no device.
armsight_forbid_links(control "^sources$" "^calibration$" ${_harness} ${_simulator} ${_device_and_formats})
# The harness's stages link only the stages before them.
armsight_forbid_links(harness_scenario "^harness_(pipeline|outputs|jobs|sweep)$")
armsight_forbid_links(harness_pipeline "^harness_(outputs|jobs|sweep)$")
armsight_forbid_links(harness_outputs "^harness_(jobs|sweep)$")
armsight_forbid_links(harness_jobs "^harness_sweep$")
armsight_forbid_links(harness_sweep "^harness_jobs$")

# ---- by includes ----
# armsight_allow_includes(FOLDER PREFIX...): every `#include "a/b..."` (a path with a folder) in
# FOLDER's *.hpp and *.cpp (FOLDER relative to the project root, its subfolders not included)
# must start with one of the PREFIXes.
function(armsight_allow_includes folder)
  file(GLOB files ${PROJECT_SOURCE_DIR}/${folder}/*.hpp ${PROJECT_SOURCE_DIR}/${folder}/*.cpp)
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "^#include \"[^\"]*/")
    foreach(line ${lines})
      string(REGEX REPLACE "^#include \"([^\"]*)\".*" "\\1" inc "${line}")
      set(ok FALSE)
      foreach(prefix ${ARGN})
        string(FIND "${inc}" "${prefix}" at)
        if(at EQUAL 0)
          set(ok TRUE)
          break()
        endif()
      endforeach()
      if(NOT ok)
        file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
        string(REPLACE ";" " " allowed "${ARGN}")
        message(FATAL_ERROR "dependency graph: ${rel} includes \"${inc}\"; ${folder}/ may include only: ${allowed}")
      endif()
    endforeach()
  endforeach()
endfunction()

set(_frames "tracker/depth_frame.hpp")
armsight_allow_includes(config config/)
armsight_allow_includes(robots robots/ config/)
armsight_allow_includes(bags bags/ robots/ config/)
armsight_allow_includes(sim/world sim/world/ robots/ config/)
armsight_allow_includes(sim/physics sim/physics/ sim/world/ robots/ config/)
armsight_allow_includes(sim/render sim/render/ sim/world/ robots/ config/)
armsight_allow_includes(sim/sensors sim/sensors/ sim/render/ sim/world/ robots/ config/)
armsight_allow_includes(sim/cameras sim/ robots/ config/)
armsight_allow_includes(tracker tracker/ robots/ config/)
armsight_allow_includes(sources sources/ ${_frames} bags/ robots/ config/)
armsight_allow_includes(calibration calibration/ ${_frames} robots/ config/)
armsight_allow_includes(control control/ tracker/ robots/ config/)
set(_below_harness config/ robots/ sim/ tracker/ sources/ calibration/ control/ bags/)
armsight_allow_includes(tools/harness/scenario harness/scenario/ ${_below_harness})
armsight_allow_includes(tools/harness/pipeline harness/pipeline/ harness/scenario/ ${_below_harness})
armsight_allow_includes(tools/harness/outputs harness/outputs/ harness/pipeline/ harness/scenario/ ${_below_harness})
armsight_allow_includes(tools/harness/jobs harness/jobs/ harness/outputs/ harness/pipeline/ harness/scenario/
                        ${_below_harness})
armsight_allow_includes(tools/harness/sweep harness/sweep/ harness/outputs/ harness/pipeline/ harness/scenario/
                        ${_below_harness})
