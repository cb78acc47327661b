#!/usr/bin/env bash
# Load test: B bridges in one ROS graph, each a simulator with eight sensors at 1 kHz (16
# topics), on the wall clock, all recorded to one bag by vbi_recorder; for each B the bag is
# audited (samples present, sequence gaps) and the simulators' lag and the recorder's counted
# losses are reported. Shows the rate this machine sustains without losing a message, and what
# happens beyond it.
#   bash scripts/load_test.sh           (after scripts/build.sh; results in .build/load/)
#   rosrun vbi_monitor load_test.sh     (installed; results in $ROS_HOME/vbi_load/)
# VBI_LOAD_BRIDGES (default "1 2 4 5 6"), VBI_LOAD_SECONDS (wall s per run, default 20),
# VBI_LOAD_RATE (Hz, default 1000; must divide 1000), VBI_LOAD_PORT.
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
  results_dir="$here/.build/load"
else
  # Installed (rosrun vbi_monitor load_test.sh): the caller has sourced the install's setup.bash.
  rospack find vbi_monitor >/dev/null || { echo "load_test: source the setup.bash of the space vbi_monitor is installed in"; exit 2; }
  export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
  results_dir="${ROS_HOME:-$HOME/.ros}/vbi_load"
fi
bridges_list="${VBI_LOAD_BRIDGES:-1 2 4 5 6}"
seconds="${VBI_LOAD_SECONDS:-20}"
rate="${VBI_LOAD_RATE:-1000}"
port="${VBI_LOAD_PORT:-11441}"
scenario="$(rospack find vbi_monitor)/test/load/eight_sensor_beam.yaml"
out="$results_dir"
mkdir -p "$out"
export ROS_MASTER_URI="http://localhost:$port"
results="$out/results.txt"
: >"$results"

run() {
  local bridges=$1 bag="$out/load_$1.bag" sims=() pid
  rm -f "$bag" "$bag.active"
  roscore -p "$port" >"$out/roscore_$bridges.log" 2>&1 &
  local core=$!
  until rosparam get /run_id >/dev/null 2>&1; do sleep 0.2; done
  rosparam set /use_sim_time false
  rosrun vbi_monitor vbi_recorder __name:=load_recorder _bag:="$bag" \
    _regex:='/load_[0-9]+/(sensors/.*|passage_events)|/diagnostics' >"$out/recorder_$bridges.log" 2>&1 &
  local rec=$!
  for k in $(seq 1 "$bridges"); do
    # Each waits until the recorder listens on all its topics, then runs its train and then
    # free vibration for $seconds, at 1x on the wall clock, and stays 10 s so that what its
    # publishers still queue reaches the recorder (or shows as a counted gap).
    rosrun vbi_monitor vbi_simulator __ns:=/load_"$k" __name:=simulator _scenario:="$scenario" \
      _sensor_rate:="$rate" _play_scenario_train:=true _max_duration:="$seconds" \
      _min_subscribers:=1 _linger:=10 _frame_prefix:=load_"$k"/ \
      >"$out/simulator_${bridges}_$k.log" 2>&1 &
    sims+=($!)
  done
  for pid in "${sims[@]}"; do wait "$pid" || true; done
  sleep 2  # the recorder drains its queues
  kill -INT "$rec"; wait "$rec" || true
  kill -INT "$core"; wait "$core" || true
  local offered=$((bridges * 8 * 2 * rate))
  echo "== $bridges bridge(s), $((bridges * 8)) sensors at $rate Hz: $offered messages/s offered" | tee -a "$results"
  /usr/bin/python3 "$self/check_bag.py" "$bag" --rate "$rate" --no-results --json "$out/load_$bridges.json" \
    >"$out/check_$bridges.txt" 2>&1 || true
  /usr/bin/python3 - "$out/load_$bridges.json" "$bridges" "$rate" "$seconds" <<'PY' | tee -a "$results"
import json, sys
s = json.load(open(sys.argv[1]))
b, rate, secs = int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
streams = s["streams"].values()
expected = b * 8 * 2 * (int(round(secs * rate)) + 1)
got = sum(r["count"] for r in streams)
missing = sum(r["missing"] for r in streams)
tail = sum(r.get("tail_missing", 0) for r in streams)
d = s["diagnostics"]
rec = [v for k, v in d.items() if "load_recorder" in k]
sims = [v for k, v in d.items() if k.endswith("simulator: simulation")]
lag = max((float(v.get("max lag (s)", 0)) for v in sims), default=float("nan"))
rtf = min((float(v.get("real-time factor achieved", 0)) for v in sims), default=float("nan"))
print("   in the bag %d of %d samples (%.2f %%); missing in sequence gaps %d (the recorder counted %s);"
      " tails missing %d; simulators: max lag %.3f s, lowest real-time factor %.3f"
      % (got, expected, 100.0 * got / expected, missing,
         rec[0].get("messages missing (sequence gaps)", "?") if rec else "?", tail, lag, rtf))
PY
}

for b in $bridges_list; do run "$b"; done
echo "results: $results"
