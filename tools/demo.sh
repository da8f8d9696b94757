#!/usr/bin/env bash
# On a fresh Debian 12 machine: installs what is missing, builds, and runs
# the default drawing (scenarios/default.yaml) headless, printing where its
# outputs are.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-dependencies.sh
tools/build.sh
build/bin/baxter-draw camera --out out/camera
build/bin/baxter-draw run scenarios/default.yaml --out out/default
