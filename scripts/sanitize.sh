#!/usr/bin/env bash
# A second build of the ROS-free core and its unit tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (gcc), run with every report fatal. Build folder: build/asan/ (under
# build/, which rosrun never searches: its vbi_simulate must not compete with the devel space's).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
export PATH=/usr/bin:$PATH
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVBI_CORE_ONLY=ON -DVBI_SANITIZE=ON \
  -DVBI_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build/asan -j"${VBI_JOBS:-2}" --target vbi_core_tests vbi_simulate
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Under the sanitizers the tests take minutes, most of them in a few long simulations: those run
# in a process of their own beside the rest (one after the other with VBI_JOBS=1), each process
# with its own scratch folder. A name here that matches no test only costs the parallelism.
long='PaperCaseStudy.SignalOnlyDetectorOpensNoWindowWhileAxlesAreOnTheBridge'
long+=':PaperCaseStudy.NewmarkAverageAccelerationAgreesWithHhtAlpha'
filters=("$long" "-$long")
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
run_part() {
  mkdir -p "$scratch/$1"
  TEST_TMPDIR="$scratch/$1" ./build/asan/vbi_core_tests --gtest_brief=1 --gtest_filter="$2" \
    >"$scratch/$1.log" 2>&1
}
pids=()
for i in "${!filters[@]}"; do
  if [ "${VBI_JOBS:-2}" -gt 1 ]; then
    run_part "$i" "${filters[$i]}" &
    pids+=($!)
  else
    run_part "$i" "${filters[$i]}" && pids+=("") || pids+=(fail)
  fi
done
failed=0
for i in "${!filters[@]}"; do
  if [ "${VBI_JOBS:-2}" -gt 1 ]; then
    wait "${pids[$i]}" || failed=1
  elif [ "${pids[$i]}" = fail ]; then
    failed=1
  fi
  cat "$scratch/$i.log"
done
if [ "$failed" != 0 ]; then
  echo "sanitize: the unit tests failed under the sanitizers (report above)" >&2
  exit 1
fi
echo "sanitize: the unit tests passed under AddressSanitizer and UndefinedBehaviorSanitizer"
