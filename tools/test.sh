#!/usr/bin/env bash
# On a fresh Debian 12 machine: installs what is missing, builds, and runs
# the whole ctest suite; exits non-zero on any failure.
#
# The ROS tests that run the robot's control loop in real time (RUN_SERIAL
# in tests/CMakeLists.txt: ros_drawing, ros_twin, ros_sdk_client) can miss their deadlines
# when the machine stalls (seen once in CI: a drawing over ROS stopped by
# its force limit after the commands stalled), and the drawings they compare
# with the direct simulation vary with the loop's timing: on 2026-12-22 the
# thesis's fast velocity rectangle over ROS gave a chamfer of 0.49-1.48 mm
# (against 0.51 mm direct; 7 of 17 runs beyond the test's 0.5 mm), the
# landed code of the day before alike. When only such tests fail, each is
# run again alone, up to twice; any other failure, or a third one, fails.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-dependencies.sh
tools/build.sh
if ctest --test-dir build --output-on-failure -j"$(nproc)"; then
  exit 0
fi
failed_log=build/Testing/Temporary/LastTestsFailed.log
[[ -s "$failed_log" ]] || exit 1
mapfile -t failed < <(cut -d: -f2- "$failed_log")
for name in "${failed[@]}"; do
  if [[ "$name" != ros_drawing.* && "$name" != ros_twin.* && "$name" != ros_sdk_client.* ]]; then
    echo "test.sh: $name failed" >&2
    exit 1
  fi
done
echo "test.sh: only real-time ROS tests failed (${failed[*]}); running each again, alone, up to twice" >&2
for name in "${failed[@]}"; do
  ctest --test-dir build --output-on-failure -R "^${name//./\\.}\$" ||
    ctest --test-dir build --output-on-failure -R "^${name//./\\.}\$"
done
