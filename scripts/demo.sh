#!/usr/bin/env bash
# The demo command: installs what is missing, builds, runs the paper's verification case
# monitored end to end (scheduler -> simulator -> analysis in simulated time; the launch ends by
# itself with the frequency verdict), then the command-line simulator on both verification cases.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/install_deps.sh
bash scripts/build.sh
export PATH=/usr/bin:$PATH
export ROS_HOSTNAME=localhost
unset ROS_IP
export ROS_HOME="$here/.build/ros_home"
mkdir -p "$ROS_HOME" .build/demo
set +u
# shellcheck disable=SC1091
source .build/devel/setup.bash
roslaunch -p "${VBI_DEMO_PORT:-11411}" vbi_monitor paper_sprung_mass.launch \
  record:=true bag:="$here/.build/demo/paper_sprung_mass.bag" 2>&1 |
  grep --line-buffered -E "vbi_(simulator|train_scheduler|analysis):" || true
./.build/devel/lib/vbi_monitor/vbi_simulate config/scenarios/paper_sprung_mass.yaml --modes \
  --output .build/demo/paper_sprung_mass.csv
./.build/devel/lib/vbi_monitor/vbi_simulate config/scenarios/paper_rigid_bar.yaml --modes \
  --output .build/demo/paper_rigid_bar.csv
echo "demo: bag and CSV files in .build/demo/"
