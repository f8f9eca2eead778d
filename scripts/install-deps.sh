#!/usr/bin/env bash
# Installs the Debian 12 packages jl2p needs.
#   bash scripts/install-deps.sh            the build, the tests and the benchmarks (test.sh)
#   bash scripts/install-deps.sh --runtime  only what building jl2p and the demo need (demo.sh)
# Idempotent: packages already present are left alone; when nothing is missing it
# touches neither the network nor apt's lists.
set -euo pipefail

runtime=(
  # toolchain and build
  build-essential cmake ninja-build pkg-config
  # libraries the code links against
  libeigen3-dev libceres-dev libyaml-cpp-dev libmodbus-dev libgpiod-dev
  libcli11-dev nlohmann-json3-dev libpugixml-dev zlib1g-dev libzip-dev
  liburdfdom-dev libcairo2-dev libfontconfig-dev fonts-dejavu-core
  # how commands are read: the Snowball stemmer and WordNet 3.0 (jl2p/text/lexicon.hpp)
  libstemmer-dev wordnet-base
)
packages=(
  "${runtime[@]}"
  # formatting check and sources
  git clang-format
  # the ROS 1 node (nodes/ros) and its tests: roscpp, messages, roscore, rostopic, roslaunch
  libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libtrajectory-msgs-dev libvisualization-msgs-dev
  python3-roslaunch python3-roslib python3-rostopic python3-trajectory-msgs python3-sensor-msgs
  python3-visualization-msgs rosout rospack-tools
  ros-robot-state-publisher librosbag-dev
  # data-parallel training (mpirun -np N jl2p train) and its tests
  libopenmpi-dev openmpi-bin
  # URDF checks (check_urdf) in the tests
  liburdfdom-tools
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev socat python3 python3-numpy
  python3-pymodbus python3-serial python3-serial-asyncio
  python3-torch libopenblas0-pthread
  # headless browser for the render viewer test
  chromium
  # the portable binary under other CPUs (scripts/check-install.sh) and memory checks
  # (scripts/check-valgrind.sh)
  qemu-user valgrind
)

if [[ "${1:-}" == "--runtime" ]]; then
  packages=("${runtime[@]}")
elif [[ -n "${1:-}" ]]; then
  echo "install-deps: unknown option '$1' (expected --runtime or nothing)" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if ((EUID != 0)); then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
