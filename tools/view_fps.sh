#!/usr/bin/env bash
# Frame rate of the live window (`animat view`) at 1280x720 under a private Xvfb: runs a
# scene for SECONDS of simulated time at 1x (real time, so SECONDS of wall time) and prints
# the frames drawn per second. `tools/view_fps.sh [SCENE] [SECONDS] [SIZE]`.
set -euo pipefail
cd "$(dirname "$0")/.."
scene="${1:-scenes/exp1.json}"
seconds="${2:-10}"
size="${3:-1280x720}"
bin="${ANIMAT_BIN:-build/animat}"
[ -x "$bin" ] || { echo "view_fps.sh: build first (tools/build.sh): no $bin" >&2; exit 2; }
script="$(mktemp /tmp/animat_fps.XXXXXX)"
trap 'rm -f "$script"' EXIT
printf 'at 0 speed 1\nat %s quit\n' "$seconds" >"$script"
bash tools/with_xvfb.sh "$bin" view "$scene" --script "$script" --size "$size" --print-fps | grep 'frames in'
