#!/usr/bin/env bash
# Soak run: one simulated hour of random traffic through the monitored sprung-mass bridge,
# faster than real time and recorded, while the simulator's resident memory is sampled; then
# the bag is audited (every sample present, no sequence gap, every passage with its result).
#   bash scripts/soak.sh            (after scripts/build.sh; results in .build/soak/)
#   rosrun vbi_monitor soak.sh      (installed; results in $ROS_HOME/vbi_soak/)
# VBI_SOAK_SECONDS (simulated s, default 3600), VBI_SOAK_RTF (default 20), VBI_SOAK_PORT,
# VBI_SOAK_OUT (output folder). ctest runs a 150 s version of it (soak_smoke).
set -eo pipefail
self="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [ -f "$self/../.build/devel/setup.bash" ]; then
  # In a checkout: its hermetic ROS environment and devel space; results under .build/.
  here="$(cd "$self/.." && pwd)"
  cd "$here"
  # shellcheck source=scripts/ros_env.sh
  source scripts/ros_env.sh
  # shellcheck disable=SC1091
  source .build/devel/setup.bash
  results_dir="$here/.build/soak"
else
  # Installed (rosrun vbi_monitor soak.sh): the caller has sourced the install's setup.bash.
  rospack find vbi_monitor >/dev/null || { echo "soak: source the setup.bash of the space vbi_monitor is installed in"; exit 2; }
  export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
  results_dir="${ROS_HOME:-$HOME/.ros}/vbi_soak"
fi
seconds="${VBI_SOAK_SECONDS:-3600}"
rtf="${VBI_SOAK_RTF:-20}"
port="${VBI_SOAK_PORT:-11431}"
rate=200
out="${VBI_SOAK_OUT:-$results_dir}"
mkdir -p "$out"
rm -f "$out"/soak.bag "$out"/soak.bag.active "$out"/rss.csv
export ROS_MASTER_URI="http://localhost:$port"

echo "== soak: $seconds simulated s of random traffic at ${rtf}x, $rate Hz, recorded to $out/soak.bag"
start=$(date +%s)
roslaunch -p "$port" vbi_monitor monitoring.launch random:=true random_rate_per_hour:=90 \
  random_min_headway:=25 random_speed_min:=20 random_speed_max:=30 random_seed:=7 \
  max_duration:="$seconds" real_time_factor:="$rtf" sensor_rate:="$rate" lowpass_hz:=30 \
  record:=true bag:="$out/soak.bag" >"$out/launch.log" 2>&1 &
launch=$!
trap 'kill -INT $launch 2>/dev/null || true' EXIT

# The simulator's process id, from its own XML-RPC API (getPid), once it is up.
sim_pid() {
  /usr/bin/python3 - "$ROS_MASTER_URI" <<'PY' 2>/dev/null
import sys, xmlrpc.client
m = xmlrpc.client.ServerProxy(sys.argv[1])
code, _, uri = m.lookupNode("/soak", "/bridge/simulator")
if code == 1:
    print(xmlrpc.client.ServerProxy(uri).getPid("/soak")[2])
PY
}
pid=""
for _ in $(seq 1 100); do
  pid="$(sim_pid || true)"
  [ -n "$pid" ] && break
  sleep 0.2
done
[ -n "$pid" ] || { echo "soak: the simulator did not come up; see $out/launch.log"; exit 1; }
echo "wall_s,rss_kib" >"$out/rss.csv"
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [ -n "$rss" ] && echo "$(( $(date +%s) - start )),$rss" >>"$out/rss.csv"
  sleep 1
done
wait "$launch" || true
trap - EXIT
echo "wall time: $(( $(date +%s) - start )) s"

/usr/bin/python3 - "$out/rss.csv" <<'PY'
import sys
rows = [tuple(map(float, l.split(","))) for l in open(sys.argv[1]).read().split()[1:]]
if len(rows) < 4:
    sys.exit("soak: too few memory samples")
t = [r[0] for r in rows]; m = [r[1] for r in rows]
n = len(rows); q = max(1, n // 4)
# Growth after the first quarter (start-up, first passages and the bag's buffers settle).
tt, mm = t[q:], m[q:]
mt = sum(tt) / len(tt); mmean = sum(mm) / len(mm)
slope = sum((a - mt) * (b - mmean) for a, b in zip(tt, mm)) / max(1e-9, sum((a - mt) ** 2 for a in tt))
print("simulator RSS: first %.0f KiB, after the first quarter %.0f KiB, last %.0f KiB, max %.0f KiB; "
      "trend after the first quarter %+.2f KiB per wall minute (%d samples)"
      % (m[0], m[q], m[-1], max(m), slope * 60.0, n))
PY
/usr/bin/python3 "$self/check_bag.py" "$out/soak.bag" --rate "$rate" --json "$out/summary.json"
