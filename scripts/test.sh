#!/usr/bin/env bash
# The test command: installs what is missing, builds, runs every test. Non-zero on any failure.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/install_deps.sh
bash scripts/build.sh
export PATH=/usr/bin:$PATH
# Hermetic ROS environment for the rostests (own master on a free port, writable ROS_HOME).
export ROS_HOSTNAME=localhost
unset ROS_IP
export ROS_HOME="$here/.build/ros_home"
mkdir -p "$ROS_HOME"
cmake --build .build --target tests -j"${VBI_JOBS:-2}"
cd .build
ctest --output-on-failure -j"${VBI_JOBS:-2}" --timeout 600
