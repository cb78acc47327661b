#!/usr/bin/env bash
# Configures and builds vbi_monitor into .build/ (a hidden folder: rosrun skips build/).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
# ROS's python modules exist only for the system interpreter: keep it first on PATH.
export PATH=/usr/bin:$PATH
jobs="${VBI_JOBS:-$(nproc 2>/dev/null || echo 2)}"
cmake -S . -B .build -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 "$@" >/dev/null
cmake --build .build -j"$jobs"
