#!/usr/bin/env bash
# Filmstrips of every level of a pyramid tracking the same clip (docs/pyramid.md): each level's
# encoder mean as the tracking controller, the reference as a ghost, one PNG per level in
# docs/images/clip_pyramid_z<L>_filmstrip.png.
# usage: scripts/pyramid_filmstrips.sh [PYRAMID_DIR (assets/models/pyramid)] [CLIP (80_10)] [OUT_DIR (docs/images)]
set -euo pipefail
cd "$(dirname "$0")/.."
pyramid=${1:-assets/models/pyramid} clip=${2:-80_10} out=${3:-docs/images}
mpyr=${MPYR:-./build/release/bin/mpyr}
[ -x "$mpyr" ] || { echo "pyramid_filmstrips.sh: no $mpyr; build it or set MPYR" >&2; exit 1; }
# the evaluation runs one env per clip in the motion set's order: the clip's index is its env
env=$("$mpyr" motion stats data/motions/cmu.motionset --json | python3 -c "
import json, sys
names = [c['name'] for c in json.load(sys.stdin)['clips']]
sys.exit(f'no clip {sys.argv[1]} in the bundled set: {names}') if sys.argv[1] not in names else print(names.index(sys.argv[1]))" "$clip")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for level in 1 2 3; do
  [ -f "$pyramid/level$level.manifest.json" ] || continue
  "$mpyr" eval tracking --pyramid "$pyramid" --level "$level" --record "$scratch/z$level.traj" \
    --record-clips $((env + 1)) --threads "$(nproc)" > /dev/null
  "$mpyr" render "$scratch/z$level.traj" --env "$env" --frames 8 --out "$out/clip_pyramid_z${level}_filmstrip.png" \
    --label "z$level tracking $clip"
done
