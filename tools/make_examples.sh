#!/usr/bin/env bash
# Makes the pictures and videos in assets/examples/ (the README shows exp1_reload.png) with the
# renderer, from scenes/exp1.json (condition A, its seed 1) and its captions:
#   exp1_60s.png         `animat render --at 60s`: exploring, the map's first nodes
#   exp1_600s.png        `animat render --at 600s`: the map of ten minutes of exploration
#   exp1_reload.png      `animat render --at` 2 s into the clip's first reload (tools/reload_clip.sh)
#   exp1.mp4             the main job's clip (tools/main.sh: the first E_P reload and the
#                        conversion at E) at 854x480, 30 fps, x20 with x2 slow motion around
#                        selections and reloads and the scene's event captions at reading pace;
#                        every layer but the sonar rays (they change at every frame and cost a
#                        third of the file)
#   coupled_loops.png    the coupled loops at t = 1.6 s: the dorsal drive of 0.8 (from 1.5 s)
#                        is selected and the STN shunt has silenced the ventral heading
#   coupled_loops.mp4    the whole 4.5 s of assets/bg/coupled_shunt.csv at 0.5 simulated s
#                        per video second (9 s of video)
# Deterministic up to the video encoder: the same build writes the same frames.
# About 70 s of wall time on the development machine (2 cores shared with other work).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/animat ] || bash tools/build.sh release
out=assets/examples
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
rm -f "$out/exp1_scene.png"  # made by earlier versions of this script (t = 0, no simulation)
./build/animat render scenes/exp1.json --at 60s --size 1280x720 --out "$out/exp1_60s.png"
./build/animat render scenes/exp1.json --at 600s --size 1280x720 --out "$out/exp1_600s.png"
./build/animat run scenes/exp1.json --condition A --out "$tmp/exp1_events" >/dev/null
clip=$(bash tools/reload_clip.sh "$tmp/exp1_events/events.csv")
read -r from to <<<"$clip"
./build/animat render scenes/exp1.json --at "$(awk -v f="$from" 'BEGIN { print f + 22 }')s" --size 1280x720 --out "$out/exp1_reload.png"
./build/animat run scenes/exp1.json --condition A --duration "${to}s" --out "$tmp/exp1_run" --from "$from" --to "$to" \
  --video "$out/exp1.mp4" --size 854x480 --fps 30 --speed 20 --slowmo 2 --slowmo-on select,reload --layers -sonar
./build/animat bg --loop coupled --persistence --saliences assets/bg/coupled_shunt.csv --duration 4.5 \
  --out "$tmp/trace.csv" --video "$out/coupled_loops.mp4" --size 960x540 --speed 0.5 \
  --frames "$tmp/frames" --from 1.6 --to 1.6
cp "$tmp/frames/frame_000000.png" "$out/coupled_loops.png"
ls -l "$out"
echo "examples in $(pwd)/$out/: exp1_60s.png exp1_600s.png exp1_reload.png exp1.mp4 coupled_loops.png coupled_loops.mp4"
