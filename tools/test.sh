#!/usr/bin/env bash
# On a fresh Debian 12 machine: installs what is missing, builds, and runs
# the whole ctest suite; exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-dependencies.sh
tools/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
