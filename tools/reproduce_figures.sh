#!/usr/bin/env bash
# The figures of issue 5, measured on this machine:
#   1. a 4-hour exp1 condition-A run on one core: wall time and simulated-to-wall ratio;
#   2. the whole `animat reproduce` at the paper's run counts: wall time and its report.
# Usage: tools/reproduce_figures.sh [OUT_DIR]   (builds first if needed)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/figures}
mkdir -p "$out"
[ -x build/animat ] || bash tools/build.sh release
# A timing figure needs a run that lives the whole 4 h: seeds are tried from SEED (default 1)
# upward until one reaches the cap (the survival of each tried seed is printed too).
seed=${SEED:-1}
echo "== 4-hour exp1 condition A run (one core) =="
for try in $(seq 0 19); do
  s=$((seed + try))
  /usr/bin/time -f "seed $s: wall %e s, max RSS %M KiB" ./build/animat run scenes/exp1.json --condition A \
    --seed "$s" --duration 4h --out "$out/exp1_4h" 2>&1 | tail -2
  python3 -c "import json,sys;s=json.load(open('$out/exp1_4h/summary.json'));sys.exit(0 if s['end_cause']=='max_duration' else 1)" && break
done
python3 -c "import json;s=json.load(open('$out/exp1_4h/summary.json'));print('simulated %.0f s in %.2f s wall: %.0fx real time (end: %s)'%(s['survival_s'],s['wall_s'],s['sim_to_wall'],s['end_cause']))"
echo "== animat reproduce at the paper's run counts (all cores) =="
start=$(date +%s.%N)
./build/animat reproduce --out "$out/reproduce" 2>/dev/null | tail -1
end=$(date +%s.%N)
python3 -c "print('reproduce wall time: %.1f s' % ($end - $start))"
echo "report: $out/reproduce/report.md and $out/reproduce/index.html"
