#!/usr/bin/env bash
# Builds the viewer bundle: `npm ci` when node_modules is missing or older than package-lock.json,
# then esbuild into OUT (default viewer/dist/viewer.js, the committed copy `mpyr view` inlines).
set -euo pipefail
cd "$(dirname "$0")"
out="${1:-dist/viewer.js}"
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund >&2
fi
node build.mjs "$out"
