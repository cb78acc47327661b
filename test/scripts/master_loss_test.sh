#!/usr/bin/env bash
# Master loss (issue: the live nodes under hostile input, item 9). A simulator and an analysis
# node run on the wall clock with a subscriber connected; the master is killed, stays away for
# 5 s, and is started again on the same port. Checks:
#  - samples keep flowing to the connected subscriber while the master is away (the checkpoint
#    writes wait in their own thread; the longest gap between samples stays under 1 s, where a
#    blocked loop would leave one of 5 s), and none is published before its own stamp;
#  - once the master is back and no longer knows them, both nodes exit with status 3 (for
#    respawn) and say why.
# usage: master_loss_test.sh DEVEL_SETUP_BASH PACKAGE_SOURCE_DIR [PORT]
setup="$1"
src="$2"
port="${3:-11441}"
# shellcheck disable=SC1090
source "$setup"  # (it reads unset variables: -u only after it)
set -u
export ROS_MASTER_URI="http://localhost:$port"
export ROS_HOSTNAME=localhost
work="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "master_loss: FAIL: $*"
  for f in "$work"/*.log; do echo "--- $f"; tail -20 "$f"; done
  exit 1
}
master_up() {
  /usr/bin/python3 -c "import xmlrpc.client,sys; xmlrpc.client.ServerProxy(sys.argv[1]).getPid('/t')" \
    "$ROS_MASTER_URI" 2>/dev/null
}
start_master() {
  rosmaster --core -p "$port" >"$work/master$1.log" 2>&1 &
  master=$!
  pids+=("$master")
  for _ in $(seq 100); do master_up && return 0; sleep 0.1; done
  fail "the master did not start on port $port"
}

start_master 1
rosparam set /use_sim_time false
rosrun vbi_monitor vbi_simulator __name:=simulator \
  _scenario:="$src/config/scenarios/paper_sprung_mass.yaml" _checkpoint_period:=0.1 _linger:=0 \
  >"$work/simulator.log" 2>&1 &
sim=$!
pids+=("$sim")
rosrun vbi_monitor vbi_analysis __name:=analysis _sensor:=midspan >"$work/analysis.log" 2>&1 &
analysis=$!
pids+=("$analysis")
for _ in $(seq 200); do
  rostopic list 2>/dev/null | grep -q "^/sensors/midspan/imu$" && break
  sleep 0.1
done
/usr/bin/python3 "$src/test/scripts/sample_gap_monitor.py" --topic /sensors/midspan/imu \
  --duration 12 >"$work/monitor.out" 2>"$work/monitor.log" &
monitor=$!
pids+=("$monitor")
sleep 3
kill -9 "$master"
echo "master_loss: master killed"
sleep 5
start_master 2
echo "master_loss: master restarted"
wait "$monitor" || fail "the sample monitor failed"
read -r _ n _ gap _ early <"$work/monitor.out" || fail "no monitor output"
echo "master_loss: $n samples, longest gap $gap s, $early before their stamp"
[ "$n" -ge 500 ] || fail "only $n samples in 12 s at 100 Hz"
/usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 1.0 else 1)" "$gap" ||
  fail "samples stopped for $gap s while the master was away"
[ "$early" -eq 0 ] || fail "$early sample(s) published before their own stamp"
for name in sim analysis; do
  pid=${!name}
  for _ in $(seq 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && fail "$name still runs 15 s after the master came back"
  wait "$pid"
  rc=$?
  [ "$rc" -eq 3 ] || fail "$name exited with status $rc, expected 3 (master restarted)"
done
grep -q "no longer knows this node" "$work/simulator.log" || fail "the simulator did not say why"
echo "master_loss: passed"
