# Source this: OpenNI2 programs of this shell then see Debian's drivers plus armsight's
# simulated device (docs/openni2.md).
#
#   source tools/openni2-env.sh [BUILD_DIR] [SCENARIO.yaml|RENDER_DIR]
#
# BUILD_DIR (default build) must hold openni2/OpenNI2/Drivers/libArmsightSim.so.0 (the build
# makes it). A scenario sets ARMSIGHT_SIM_SCENARIO, a folder written by `armsight render` sets
# ARMSIGHT_SIM_DIR (both as absolute paths); without one the simulated device offers nothing.
_armsight_build="${1:-build}"
_armsight_what="${2:-}"
if [ ! -f "$_armsight_build/openni2/OpenNI2/Drivers/libArmsightSim.so.0" ]; then
  echo "openni2-env: $_armsight_build/openni2/OpenNI2/Drivers/libArmsightSim.so.0 not found; build it with:" >&2
  echo "  cmake -S . -B $_armsight_build -DCMAKE_BUILD_TYPE=Release && cmake --build $_armsight_build --target ArmsightSim" >&2
else
  _armsight_dir="$(cd "$_armsight_build/openni2" && pwd)"
  export LD_LIBRARY_PATH="$_armsight_dir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  echo "LD_LIBRARY_PATH=$LD_LIBRARY_PATH"
  if [ -n "$_armsight_what" ]; then
    if [ -d "$_armsight_what" ]; then
      export ARMSIGHT_SIM_DIR="$(cd "$_armsight_what" && pwd)"
      unset ARMSIGHT_SIM_SCENARIO
      echo "ARMSIGHT_SIM_DIR=$ARMSIGHT_SIM_DIR"
    elif [ -f "$_armsight_what" ]; then
      export ARMSIGHT_SIM_SCENARIO="$(cd "$(dirname "$_armsight_what")" && pwd)/$(basename "$_armsight_what")"
      unset ARMSIGHT_SIM_DIR
      echo "ARMSIGHT_SIM_SCENARIO=$ARMSIGHT_SIM_SCENARIO"
    else
      echo "openni2-env: $_armsight_what is neither a scenario file nor a render folder" >&2
    fi
  fi
fi
unset _armsight_build _armsight_what _armsight_dir
