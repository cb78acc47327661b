#!/usr/bin/env bash
# Builds the libFuzzer targets of test/fuzz with clang (ASan + UBSan), replays the inputs that
# once crashed (test/fuzz/regressions/<target>/), then fuzzes each target for a bounded time from
# its seed corpus (test/fuzz/corpus/<target>/; new inputs go to a scratch copy, the repository
# is not changed). Any crash, hang or sanitizer report fails. Build folder: build/fuzz/ (rosrun
# never searches build/).
# VBI_FUZZ_SECONDS sets the time per target (default 30); VBI_JOBS targets run at once (default 2).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
export PATH=/usr/bin:$PATH
seconds="${VBI_FUZZ_SECONDS:-30}"
# The message target needs the message headers of the catkin build (scripts/build.sh).
msg_include="$here/.build/devel/include"
if [ ! -f "$msg_include/vbi_monitor/TrainPassage.h" ]; then
  echo "fuzz: no generated message headers in .build/devel/include: run scripts/build.sh first" >&2
  exit 1
fi
cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DVBI_CORE_ONLY=ON -DVBI_BUILD_FUZZERS=ON -DVBI_BUILD_TESTS=OFF -DVBI_BUILD_BENCHMARKS=OFF \
  -DVBI_MSG_INCLUDE_DIR="$msg_include" >/dev/null
targets=(scenario_loader timetable analysis_stream passage_request train_passage_message)
cmake --build build/fuzz -j"${VBI_JOBS:-2}" --target "${targets[@]/%/_fuzz}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# One target: replay its regressions, then fuzz it. Its report goes to $scratch/$t.out.
fuzz_target() {
  local t="$1" exe="build/fuzz/${1}_fuzz" reg="test/fuzz/regressions/$1"
  if compgen -G "$reg/*" >/dev/null; then
    echo "fuzz: $t: replaying $(ls "$reg" | wc -l) regression input(s)"
    "$exe" -runs=0 "$reg"/* 2>"$scratch/$t.replay.log" || { cat "$scratch/$t.replay.log"; return 1; }
  fi
  mkdir -p "$scratch/$t"
  echo "fuzz: $t: ${seconds} s"
  "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
    -artifact_prefix="$scratch/$t-" "$scratch/$t" "test/fuzz/corpus/$t" \
    >"$scratch/$t.log" 2>&1 || {
    tail -40 "$scratch/$t.log"
    echo "fuzz: $t failed; the input is in $scratch (copy it to $reg/ as a regression case)"
    return 1
  }
  grep -E "^#[0-9]+\s+DONE" "$scratch/$t.log" || tail -2 "$scratch/$t.log"
}
# VBI_JOBS targets at a time (default 2), each on its own core; reports in the targets' order.
parallel="${VBI_JOBS:-2}"
declare -A pid_of
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
  fuzz_target "$t" >"$scratch/$t.out" 2>&1 &
  pid_of[$t]=$!
done
failed=0
for t in "${targets[@]}"; do
  wait "${pid_of[$t]}" || failed=1
  cat "$scratch/$t.out"
done
if [ "$failed" != 0 ]; then
  trap - EXIT
  exit 1
fi
echo "fuzz: all targets passed"
