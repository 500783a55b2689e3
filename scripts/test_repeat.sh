#!/usr/bin/env bash
# Runs the default test suite (every test not labelled `long`) N times with twice as many parallel
# processes as cores, and fails on the first run with a failure: tests that share a file, a port
# or a directory race under that load. Build first (scripts/test.sh builds build/ci).
# usage: scripts/test_repeat.sh [N (20)] [BUILD_DIR (build/ci)]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-20} build=${2:-build/ci}
[ -d "$build" ] || { echo "test_repeat.sh: no $build; run scripts/test.sh first" >&2; exit 1; }
jobs=$((2 * $(nproc)))
for i in $(seq 1 "$runs"); do
  if ! ctest --test-dir "$build" -LE long -j "$jobs" --output-on-failure > "$build/test_repeat_$i.log" 2>&1; then
    echo "test_repeat.sh: run $i of $runs failed; $build/test_repeat_$i.log:" >&2
    grep -E "Failed|\*\*\*" "$build/test_repeat_$i.log" | head -20 >&2
    exit 1
  fi
  echo "run $i of $runs: $(grep -E 'tests passed' "$build/test_repeat_$i.log")"
done
