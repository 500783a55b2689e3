#!/usr/bin/env bash
# Residual Interfaces beside the fixed z1 and z3 interfaces on one task (issue 14): each policy
# runs the same first evaluation episode (the runs' evaluation seed, env 0), recorded as a
# trajectory; a filmstrip of each (docs/images/task_<task>_<interface>_filmstrip.png) and one viewer
# page with the three side by side (OUT.html, default task_<task>.html; opens from disk).
#
# usage: scripts/task_page.sh TASK [RUNS_DIR] [OUT.html]
#   RUNS_DIR holds the matrix's run directories <task>_<interface>_s1 (default: runs/downstream);
#   a committed model directory assets/models/tasks/<task>_<interface> is used where it exists.
set -euo pipefail
cd "$(dirname "$0")/.."
task=${1:?usage: scripts/task_page.sh TASK [RUNS_DIR] [OUT.html]}
runs=${2:-runs/downstream} page=${3:-task_${1}.html}
mpyr=${MPYR:-./build/release/bin/mpyr}
[ -x "$mpyr" ] || { echo "task_page.sh: no $mpyr; build it or set MPYR" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
trajectories=()
for interface in z1 z3 residual; do
  dir=assets/models/tasks/${task}_${interface}
  [ -f "$dir/policy.ckpt" ] || dir=$runs/${task}_${interface}_s1
  [ -f "$dir/task.txt" ] || { echo "task_page.sh: no $dir (train the cell first: scripts/downstream_matrix.sh)" >&2; exit 1; }
  traj=$out/${task}_${interface}.traj
  "$mpyr" eval task --run "$dir" --pyramid assets/models/pyramid --threads 1 --envs 1 --record "$traj" --record-envs 1
  "$mpyr" render "$traj" --out "docs/images/task_${task}_${interface}_filmstrip.png" --frames 8 --width 192 --height 240 \
    --label "$task / ${interface/residual/RI}"
  trajectories+=("$traj")
done
"$mpyr" view "${trajectories[@]}" --out "$page"
echo "task_page.sh: docs/images/task_${task}_{z1,z3,residual}_filmstrip.png and $page"
