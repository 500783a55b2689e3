#!/usr/bin/env bash
# A/B of two mpyr binaries on `bench physics`, alternated so that drifts of the machine hit both:
#   scripts/ab_bench_physics.sh BIN_A BIN_B [extra bench args, e.g. --warmup 2]
# prints per run: binary, env-steps/s (wall), env-steps per CPU s, substepped env-steps; then the
# mean of each. ROUNDS (default 3) alternations; BATCH (2048), SECONDS (6) per run.
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: $0 BIN_A BIN_B [bench physics args...]" >&2
  exit 2
fi
a=$1 b=$2
shift 2
for bin in "$a" "$b"; do
  [[ -x $bin ]] || { echo "$0: $bin is not an executable" >&2; exit 2; }
done
rounds=${ROUNDS:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for ((i = 0; i < rounds; ++i)); do
  for side in a b; do
    bin=$a
    [[ $side == b ]] && bin=$b
    "$bin" bench physics --json --batch "${BATCH:-2048}" --threads 1 --seconds "${SECONDS_PER_RUN:-6}" --rounds 3 \
      --mujoco-envs 4 --probe-envs 2 --probe-seconds 0.1 "$@" 2>/dev/null >"$out/run.json"
    /usr/bin/env python3 - "$out/run.json" "$bin" "$out/$side.txt" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
rate = d.get("ours_env_steps_per_s", 0)
print(sys.argv[2], round(rate), round(d.get("ours_env_steps_per_cpu_s", 0)), d.get("ours_substepped_env_steps"))
open(sys.argv[3], "a").write(f"{rate}\n")
PY
  done
done
for side in a b; do
  bin=$a
  [[ $side == b ]] && bin=$b
  python3 -c "import sys; v=[float(x) for x in open('$out/$side.txt')]; print('mean', '$bin', round(sum(v)/len(v)))"
done
