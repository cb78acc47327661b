#!/usr/bin/env bash
# The demo command: installs what is missing, builds, and runs the paper's verification case
# (moving sprung mass, section 3.1) with the command-line simulator, printing its summary.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/install_deps.sh
bash scripts/build.sh
mkdir -p .build/demo
./.build/devel/lib/vbi_monitor/vbi_simulate config/scenarios/paper_sprung_mass.yaml --modes \
  --output .build/demo/paper_sprung_mass.csv
./.build/devel/lib/vbi_monitor/vbi_simulate config/scenarios/paper_rigid_bar.yaml --modes \
  --output .build/demo/paper_rigid_bar.csv
echo "demo: CSV files in .build/demo/"
