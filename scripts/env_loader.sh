#!/usr/bin/env bash
# roslaunch env-loader for <machine> tags (fleet.launch): sets up the ROS environment of this
# package on the host that runs the node, then runs the node's command line.
# Debian's ROS lives in /usr (no /opt/ros), so only the package's own setup is sourced: the
# checkout's devel space (scripts/ next to .build/), or the install space this script was
# installed into (PREFIX/share/vbi_monitor/scripts/, setup.bash in PREFIX).
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH=/usr/bin:$PATH
for setup in "$here/.build/devel/setup.bash" "$here/../../setup.bash"; do
  if [ -f "$setup" ]; then
    # shellcheck disable=SC1090
    source "$setup"
    break
  fi
done
exec "$@"
