#!/usr/bin/env bash
# Makes the pictures in assets/examples/ (shown in the README) with the renderer:
#   exp1_scene.png       still of the exp1 scene at t = 0 (`animat render`)
#   coupled_loops.png    the coupled loops at t = 1.6 s: the dorsal drive of 0.8 (from 1.5 s)
#                        is selected and the STN shunt has silenced the ventral heading
#   coupled_loops.mp4    the whole 4.5 s of assets/bg/coupled_shunt.csv at 0.5 simulated s
#                        per video second (9 s of video)
# The exp1 simulation is not wired to the renderer yet; when it is, this script is where its
# annotated MP4 goes.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/animat ] || bash tools/build.sh release
out=assets/examples
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
./build/animat render scenes/exp1.json --out "$out/exp1_scene.png"
./build/animat bg --loop coupled --persistence --saliences assets/bg/coupled_shunt.csv --duration 4.5 \
  --out "$tmp/trace.csv" --video "$out/coupled_loops.mp4" --size 960x540 --speed 0.5 \
  --frames "$tmp/frames" --from 1.6 --to 1.6
cp "$tmp/frames/frame_000000.png" "$out/coupled_loops.png"
echo "examples: $(pwd)/$out/exp1_scene.png, $(pwd)/$out/coupled_loops.png, $(pwd)/$out/coupled_loops.mp4"
