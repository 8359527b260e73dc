#!/usr/bin/env bash
# Installs the Debian packages ompl_deform needs when they are missing. Idempotent; prints
# nothing when everything is present. Needs root (or sudo) only when something is missing.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang-format clang-14 libclang-rt-14-dev
  libeigen3-dev libnanoflann-dev liblbfgspp-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev libtbb-dev libpng-dev
  libbullet-dev libfcl-dev libompl-dev liburdfdom-dev libboost-graph-dev liborocos-kdl-dev
  libopenmpi-dev openmpi-bin python3 python3-sklearn python3-numpy
  # plugins/: pluginlib plugins and the ROS 1 node with its live-master test
  pluginlib-dev libclass-loader-dev libroscpp-dev libnav-msgs-dev libstd-msgs-dev
  python3-rosmaster python3-roslaunch python3-rosgraph python3-catkin rospack-tools
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
