#!/bin/sh
# Rebuilds data/motions/cmu.motionset, the default bundled motion set, from the CMU clips with the
# shipped retarget config at 30 Hz. Usage: data/motions/regenerate.sh [path/to/mpyr]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
mpyr=$(realpath "${1:-$here/../../build/release/bin/mpyr}")
cd "$here"  # relative sources, so the file does not record this checkout's path
"$mpyr" motion import cmu/*.bvh --config cmu/retarget.cfg --fps 30 --out cmu.motionset
