#!/usr/bin/env bash
# The main job on the bundled default: simulates a batch of SMPL humanoids under random PD targets
# on the ground, prints throughput and the determinism hash, and writes a trajectory file.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target mpyr
mkdir -p out
./build/release/bin/mpyr sim --envs 4096 --seconds 10 --threads "$(nproc)" --record out/demo.traj "$@"
