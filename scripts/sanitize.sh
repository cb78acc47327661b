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
./build/asan/vbi_core_tests --gtest_brief=1
