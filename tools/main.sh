#!/usr/bin/env bash
# The README's main-job command: installs what is missing, builds, and runs the main job:
# experiment 1's scene, condition A, 10 simulated minutes, recorded (trace, events, summary)
# and filmed as an annotated MP4 (x20: 30 s of video), plus a still PNG of the scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh release
mkdir -p out
./build/animat run scenes/exp1.json --condition A --duration 10min --out out/exp1_run \
  --video out/exp1.mp4 --speed 20
./build/animat render scenes/exp1.json --at 120s --out out/exp1.png
echo "main job: video $(pwd)/out/exp1.mp4, still $(pwd)/out/exp1.png, run files in $(pwd)/out/exp1_run/"
