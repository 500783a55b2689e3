#!/usr/bin/env bash
# The probes' viewer page (issue 15, docs/probes.md): the traversal grid of a level (its three
# most effective coordinates, one row each, -2 to +2 prior sigmas) above the interpolation row
# between two clips (alpha 0 to 1), as one self-contained HTML file written by `mpyr view
# --columns 5` (rows of five envs: a row per coordinate, then the alphas).
# usage: scripts/probe_page.sh [LEVEL (1)] [PYRAMID_DIR (assets/models/pyramid)] [OUT.html (probes_z<LEVEL>.html)]
#        env: CLIP (traversal start, 80_10), CLIPS (interpolation, 35_17,80_10), MPYR (the binary)
set -euo pipefail
cd "$(dirname "$0")/.."
level=${1:-1} pyramid=${2:-assets/models/pyramid} out=${3:-probes_z${1:-1}.html}
clip=${CLIP:-80_10} clips=${CLIPS:-35_17,80_10}
mpyr=${MPYR:-./build/release/bin/mpyr}
[ -x "$mpyr" ] || { echo "probe_page.sh: no $mpyr; build it or set MPYR" >&2; exit 1; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$mpyr" probe traverse --pyramid "$pyramid" --level "$level" --clip "$clip" --steps 30 \
  --record "$scratch/traverse.traj" --top 3 > /dev/null
"$mpyr" probe interpolate --pyramid "$pyramid" --level "$level" --clips "$clips" \
  --alphas 0,0.25,0.5,0.75,1 --steps 30 --record "$scratch/interpolate.traj" > /dev/null
"$mpyr" view "$scratch/traverse.traj" "$scratch/interpolate.traj" --columns 5 --out "$out"
