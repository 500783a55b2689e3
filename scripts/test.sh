#!/usr/bin/env bash
# Builds MotionPyramid (Release, warnings as errors) and runs every test not labelled `long`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)
cmake --preset ci
cmake --build --preset ci -j"$jobs"
ctest --preset ci -j"$jobs" "$@"
