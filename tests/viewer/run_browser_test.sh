#!/usr/bin/env bash
# CTest driver of the viewer tests: checks the committed bundle is what the sources build to,
# records a sample with `mpyr sim`, makes a version-2 copy, writes the page with `mpyr view` and
# runs browser_test.mjs in headless Chromium. Exit 77 (skipped) only when Chromium is missing.
# Usage: run_browser_test.sh MPYR MAKE_SAMPLE VIEWER_DIR WORK_DIR
set -euo pipefail
mpyr="$1" make_sample="$2" viewer="$3" work="$4"
here="$(cd "$(dirname "$0")" && pwd)"
if [ ! -x /usr/bin/chromium ]; then
  echo "SKIPPED: /usr/bin/chromium is not installed, so the viewer's browser tests did not run." >&2
  echo "         Install it with scripts/setup.sh (Debian package chromium)." >&2
  exit 77
fi
command -v node >/dev/null || { echo "FAIL: node is not on PATH (needed to bundle and drive the viewer)" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"

bash "$viewer/build.sh" "$work/viewer.js"
if ! cmp -s "$work/viewer.js" "$viewer/dist/viewer.js"; then
  echo "FAIL: viewer/dist/viewer.js is stale: the sources build to something else." >&2
  echo "      Run viewer/build.sh and commit viewer/dist/viewer.js." >&2
  exit 1
fi

(cd "$work" && "$mpyr" sim --envs 2 --seconds 1 --threads 1 --record "$work/sim.traj" >/dev/null 2>&1)
"$make_sample" "$work/sim.traj" "$work/sample_v2.traj"
"$mpyr" view "$work/sample_v2.traj" "$work/sim.traj" --out "$work/view.html"
"$mpyr" view "$work/sample_v2.traj" "$work/sim.traj" --columns 3 --out "$work/view_grid.html"
printf 'this is not a trajectory file\n' > "$work/malformed.traj"
head -c 3000 "$work/sim.traj" > "$work/truncated.traj"
node "$here/browser_test.mjs" "$work/view.html" "$work/malformed.traj" "$work/truncated.traj" "$viewer" "$work/view_grid.html"
