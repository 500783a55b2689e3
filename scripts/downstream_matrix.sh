#!/usr/bin/env bash
# The fixed-interface experiment of docs/downstream.md: every task x interface x seed cell trains
# `mpyr train task` in runs/downstream/<task>_<interface>_s<seed> and, once it has all its
# iterations, exports its record to results/downstream/<cell>/ (task.txt, config.txt,
# invocations.tsv, eval.jsonl and a thinned log.jsonl), which is committed. Cells already exported are
# skipped and an unfinished run is resumed, so the matrix continues across sittings; cells run one
# at a time (the machine has 2 cores). Plot with scripts/plot_downstream.py results/downstream.
#
# usage: scripts/downstream_matrix.sh [--tasks speed,reach] [--interfaces raw,z1,z2,z3]
#          [--seeds 1,2,3] [--iterations N] [--eval-every K] [--threads T] [--pyramid DIR] [--config FILE]
# Without --config a cell takes configs/downstream_<interface>.toml where there is one, else
# configs/downstream.toml.
set -euo pipefail
cd "$(dirname "$0")/.."
tasks=speed,reach,strike interfaces=raw,z1,z2,z3,moi,residual seeds=1,2,3 iterations=400 eval_every=20 threads=$(nproc)
pyramid=assets/models/pyramid config=
while [ $# -gt 0 ]; do
  case "$1" in
    --tasks) tasks=$2 ;; --interfaces) interfaces=$2 ;; --seeds) seeds=$2 ;;
    --iterations) iterations=$2 ;; --eval-every) eval_every=$2 ;; --threads) threads=$2 ;;
    --pyramid) pyramid=$2 ;;
    --config) config=$2 ;;
    *) echo "downstream_matrix.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
mpyr=${MPYR:-./build/release/bin/mpyr}
[ -x "$mpyr" ] || { echo "downstream_matrix.sh: no $mpyr; build it (cmake --preset release && cmake --build --preset release --target mpyr) or set MPYR" >&2; exit 1; }
export OMP_WAIT_POLICY=passive
for task in ${tasks//,/ }; do
  for interface in ${interfaces//,/ }; do
    for seed in ${seeds//,/ }; do
      cell=${task}_${interface}_s${seed}
      result=results/downstream/$cell run=runs/downstream/$cell
      if [ -f "$result/eval.jsonl" ]; then echo "== $cell: exported, skipped"; continue; fi
      echo "== $cell"
      cell_config=$config
      if [ -z "$cell_config" ]; then
        cell_config=configs/downstream.toml
        [ -f "configs/downstream_$interface.toml" ] && cell_config=configs/downstream_$interface.toml
      fi
      if [ -f "$run/checkpoint.ckpt" ]; then
        "$mpyr" train task --resume "$run" --iterations "$iterations" --eval-every "$eval_every" --threads "$threads"
      else
        rm -rf "$run"
        "$mpyr" train task --task "$task" --interface "$interface" --pyramid "$pyramid" --config "$cell_config" \
          --seed "$seed" --out "$run" --iterations "$iterations" --eval-every "$eval_every" --threads "$threads"
      fi
      done_iterations=$(tail -n 1 "$run/log.jsonl" | sed -n 's/.*"iteration": \([0-9]*\).*/\1/p')
      if [ "${done_iterations:-0}" -lt "$iterations" ] || [ ! -s "$run/eval.jsonl" ]; then
        echo "== $cell stopped at iteration ${done_iterations:-0} of $iterations (or evaluated never); run the script again to resume" >&2
        exit 1
      fi
      mkdir -p "$result"
      cp "$run"/{task.txt,config.txt,invocations.tsv,eval.jsonl} "$result"/
      # the training log, thinned to what the curves and the throughput need
      python3 -c '
import json, sys
keep = ("iteration", "total_env_steps", "wall_s", "samples_per_s", "mean_reward", "episodes",
        "mean_episode_length", "mean_episode_return", "terminated", "truncated", "flagged",
        "selected_level1", "selected_level2", "selected_level3", "decisions_per_step", "option_cost")
for line in open(sys.argv[1]):
    row = json.loads(line)
    print(json.dumps({k: row[k] for k in keep if k in row}))' "$run/log.jsonl" > "$result/log.jsonl"
      # provenance: the machine the cell ran on (runs do not outlive the machine's session)
      python3 -c '
import json, sys
cell, task, interface, seed, log, machine, cores = sys.argv[1:8]
last = [json.loads(line) for line in open(log)][-1]
print(json.dumps({"cell": cell, "task": task, "interface": interface, "seed": int(seed),
                  "iterations": last["iteration"], "env_steps": last["total_env_steps"],
                  "wall_s": last["wall_s"], "machine": machine, "cores": int(cores),
                  "invocations": "invocations.tsv"}, indent=2))' "$cell" "$task" "$interface" "$seed" "$run/log.jsonl" \
        "$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)" "$(nproc)" > "$result/manifest.json"
    done
  done
done
echo "== all cells exported; plot: scripts/plot_downstream.py results/downstream --out docs/images/downstream.png"
