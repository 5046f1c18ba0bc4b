#!/usr/bin/env bash
# The README's main-job command: installs what is missing, builds, and runs the main job.
# Until the simulator lands, the main job is the coupled-loop `animat bg` demo on the
# shipped schedule assets/bg/coupled_shunt.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh release
mkdir -p out
./build/animat bg --loop coupled --saliences assets/bg/coupled_shunt.csv --duration 5 \
  --persistence --every 10 --out out/coupled_shunt_trace.csv
./build/animat bg --loop dorsal --saliences assets/bg/gpr_switching.csv --duration 5 \
  --every 10 --out out/gpr_switching_trace.csv
echo "main job: traces in $(pwd)/out/coupled_shunt_trace.csv and $(pwd)/out/gpr_switching_trace.csv"
