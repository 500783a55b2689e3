#!/bin/sh
# Rebuilds data/motions/cmu.motionset, the default bundled motion set, from the CMU clips with the
# shipped retarget config at 30 Hz. The ten clips of the first teacher come first, in the order they
# always had (clip indices 0-9), then the seven added for the second teacher (cmu/README-extra.md).
# Usage: data/motions/regenerate.sh [path/to/mpyr]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
mpyr=$(realpath "${1:-$here/../../build/release/bin/mpyr}")
cd "$here"  # relative sources, so the file does not record this checkout's path
original="07_01 10_06 115_02 115_06 13_32 16_07 16_27 35_17 80_10 83_66"
extra="09_03 16_29 16_51 132_19 16_33 16_35 16_53"
files=""
for clip in $original $extra; do files="$files cmu/$clip.bvh"; done
# shellcheck disable=SC2086
"$mpyr" motion import $files --config cmu/retarget.cfg --fps 30 --out cmu.motionset
