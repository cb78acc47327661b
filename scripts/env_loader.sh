#!/usr/bin/env bash
# roslaunch env-loader for <machine> tags (fleet.launch): sets up the ROS environment of this
# package on the host that runs the node, then runs the node's command line.
# Debian's ROS lives in /usr (no /opt/ros), so only the package's own devel space is sourced.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH=/usr/bin:$PATH
if [ -f "$here/.build/devel/setup.bash" ]; then
  # shellcheck disable=SC1091
  source "$here/.build/devel/setup.bash"
fi
exec "$@"
