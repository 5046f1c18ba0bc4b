#!/usr/bin/env bash
# The README's main-job command: installs what is missing, builds, and runs the main job:
# experiment 1's scene, condition A, its seed, recorded (trace, events, summary) and filmed as
# an annotated MP4 of the clip in which the animat reloads E_P and then converts it at E, plus a
# still PNG of the scene.
#
# The clip is chosen by a rule from the run's own events (the model may change, so no time is
# hard-coded): a first run (the scene protocol's: up to 4 h, ending at death; a few seconds of
# wall time) writes events.csv; tools/reload_clip.sh picks from 20 s before the first
# reload_start of ReloadEp to 20 s after the reload_stop of the next ReloadE (or, if the run
# has none, the clip of its first ReloadE). The second run films that window at x20 with slow motion (x2) within 5 s of every selection and
# reload, and the scene's event captions at reading pace.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh release
mkdir -p out
./build/animat run scenes/exp1.json --condition A --out out/exp1_events
clip=$(bash tools/reload_clip.sh out/exp1_events/events.csv)
read -r from to <<<"$clip"
echo "main job: filming t = ${from} s .. ${to} s (tools/reload_clip.sh: a ReloadE_P and the next ReloadE, 20 s either side)"
./build/animat run scenes/exp1.json --condition A --duration "${to}s" --out out/exp1_run \
  --video out/exp1.mp4 --from "$from" --to "$to" --speed 20 --slowmo 2 --slowmo-on select,reload
./build/animat render scenes/exp1.json --at 120s --out out/exp1.png
echo "main job: video $(pwd)/out/exp1.mp4, still $(pwd)/out/exp1.png, run files in $(pwd)/out/exp1_run/"
