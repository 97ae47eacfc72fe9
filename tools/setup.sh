#!/usr/bin/env bash
# Installs exactly the Debian 12 packages armsight needs that are missing.
# Idempotent: installs nothing when everything is present. Non-interactive.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev
  liburdfdom-dev liburdfdom-headers-dev
  libassimp-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libtinyxml-dev libconsole-bridge-dev
  libpcl-dev libnanoflann-dev libopenni2-dev
  libbullet-dev libosmesa6-dev
  libopencv-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # ROS 1 bags in and out (bags/): the bag library and the message headers; no ROS install
  librosbag-storage-dev libsensor-msgs-dev libtf2-msgs-dev
  # a real third-party client of those bags in the tests (tests/tools/bag_check.py), and the
  # rosbag Python API that writes the hand-made fixture (tests/tools/make_fixture_bag.py)
  python3-rosbag python3-sensor-msgs python3-tf2-msgs python3-pil
  # independent reference for the kinematics cross-check (tests/robots/fk_reference.py)
  python3 python3-numpy python3-pykdl
  # GNU parallel: the cluster route of sweeps (`sweep --list | parallel`) is tested with it
  parallel
)

missing=()
for p in "${PACKAGES[@]}"; do
  if [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "setup: missing ${#missing[@]} package(s): ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO=sudo
  else
    echo "setup: error: installing packages needs root. Run as root, or run:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi

export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: installed ${missing[*]}"
