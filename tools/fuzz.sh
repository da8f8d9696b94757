#!/bin/sh
# The sanitizer build: the core alone (no MuJoCo, no ROS) with clang under
# AddressSanitizer and UndefinedBehaviorSanitizer into build-fuzz/, its
# libFuzzer targets run for a bounded time each (ctest -L fuzz), then the
# core's tests in the same build.
#   tools/fuzz.sh [JOBS]   (default 2)
set -eu
cd "$(dirname "$0")/.."
jobs=${1:-2}
if ! command -v clang++ >/dev/null 2>&1 || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz.sh: installing clang and libclang-rt-14-dev" >&2
  if [ "$(id -u)" -eq 0 ]; then apt-get install -y clang libclang-rt-14-dev; else sudo apt-get install -y clang libclang-rt-14-dev; fi
fi
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DBAXTER_FUZZ=ON -DBAXTER_WITH_MUJOCO=OFF -DBAXTER_WITH_ROS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$jobs"
ctest --test-dir build-fuzz -L fuzz --output-on-failure
ctest --test-dir build-fuzz -LE fuzz -j"$jobs" --output-on-failure
