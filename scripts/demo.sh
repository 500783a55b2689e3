#!/usr/bin/env bash
# The main job on the bundled default: the committed pyramid (assets/models/pyramid) drives SMPL
# humanoids in closed loop at every level it holds, tracking the ten bundled clips beside the
# teacher and sampling from each level's prior with no reference; prints the tracking table, the
# random-rollout statistics and the fused decoder pass's throughput, and writes the trajectories
# and one viewer page (out/pyramid.html) with every level side by side and the reference ghost.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target mpyr
mkdir -p out
mpyr=./build/release/bin/mpyr
threads=$(nproc)
pyramid=assets/models/pyramid
echo "== scratch: the teacher tracking the bundled clips (PHC's failure rule)"
"$mpyr" eval tracking --checkpoint assets/models/teacher/policy.ckpt --threads "$threads" --record out/teacher.traj
trajectories=(out/teacher.traj)
for level in 1 2 3; do
  [ -f "$pyramid/level$level.manifest.json" ] || continue
  echo "== z$level: the level's encoder mean as the tracking controller"
  "$mpyr" eval tracking --pyramid "$pyramid" --level "$level" --threads "$threads" --record "out/pyramid_z$level.traj"
  echo "== z$level: 64 rollouts of 10 s from the level's prior, no reference, no termination"
  "$mpyr" probe sample --pyramid "$pyramid" --level "$level" --rollouts 64 --seconds 10 --threads "$threads" \
    --record "out/prior_z$level.traj"
  trajectories+=("out/pyramid_z$level.traj" "out/prior_z$level.traj")
done
echo "== the tracking table beside the paper's (scripts/pyramid_table.py)"
python3 scripts/pyramid_table.py "$pyramid"
echo "== fused decoder pass of a three-level pyramid per control step (mpyr bench pyramid)"
"$mpyr" bench pyramid --envs 2048 --threads "$threads" "$@"
"$mpyr" view "${trajectories[@]}" --out out/pyramid.html
