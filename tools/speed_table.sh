#!/usr/bin/env bash
# Prints issue 14's speed table, every figure measured in this one run, back to back:
#   1. a 4-hour exp1 condition-A run (seed 4): process wall and CPU time, real-time factor
#      (simulated / wall seconds), steps per second, max RSS (/usr/bin/time -v);
#   2. BM_CoupledStep, BM_NavUpdateSteady/10, BM_StepAndSense/0 (Google Benchmark, CPU time,
#      the least of 5 repetitions, the median beside it: another job slows a repetition down,
#      never speeds it up, so the least is the fairer figure of the code on a shared machine);
#   3. `animat bg --loop coupled`, 2 + 36 channels, 300 s, --every 100000: process wall time
#      per step (the least of 5 runs), and its ratio to BM_CoupledStep measured minutes earlier
#      (the issue's bar: within 1.5x).
# Wall time on a shared machine moves with the load, so the load average is printed before
# and after, CPU (user) time beside wall time, and the bg command as a ratio to the library
# step. `tools/speed_table.sh [--hours H]` (H = 4 by default; seed 4 dies at 4.3 h, so memory over
# 24 h is tools/memory_track.sh's, on seed 1).
set -euo pipefail
cd "$(dirname "$0")/.."
hours=4
if [ "${1:-}" = "--hours" ]; then hours="${2:?--hours needs a number}"; fi
case "$hours" in '' | *[!0-9]*) echo "speed_table.sh: --hours: expected a whole number of hours, got '$hours'" >&2; exit 2 ;; esac
bin=build/animat bench=build/animat_sim_bench
for b in "$bin" "$bench"; do
  [ -x "$b" ] || { echo "speed_table.sh: build first (tools/build.sh): no $b" >&2; exit 2; }
done
[ -x /usr/bin/time ] || { echo "speed_table.sh: needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }
tmp="$(mktemp -d /tmp/animat_speed.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"

# 1. The long run (nothing but summary.json is read back).
/usr/bin/time -v "$bin" run scenes/exp1.json --condition A --seed 4 --duration "${hours}h" --out "$tmp/run" \
  >/dev/null 2>"$tmp/run.time"

# 2. Benchmarks.
"$bench" --benchmark_filter='^(BM_CoupledStep|BM_NavUpdateSteady/10|BM_StepAndSense/0)$' \
  --benchmark_repetitions=5 --benchmark_format=json \
  >"$tmp/bench.json" 2>/dev/null

# 3. animat bg: a schedule of 2 dorsal and 36 ventral saliences (a ventral bump at 90 deg).
python3 - "$tmp/s.csv" <<'EOF'
import math, sys
cols = ["t", "d0", "d1"] + [f"v{k}" for k in range(36)]
vals = [0, 0.3, 0.1] + [round(0.5 * math.exp(-0.5 * (k - 9) ** 2 / 4.0), 6) for k in range(36)]
open(sys.argv[1], "w").write(",".join(cols) + "\n" + ",".join(map(str, vals)) + "\n")
EOF
# The least of 5 runs, each timed to the millisecond by bash (GNU time prints 10 ms, a fifth of
# the ~50 ms run: its figure moved by +-20 % with the rounding alone).
TIMEFORMAT='%3R %3U'
for _ in 1 2 3 4 5; do
  { time "$bin" bg --loop coupled --saliences "$tmp/s.csv" --duration 300 --every 100000 \
      --out "$tmp/bg.csv" >/dev/null 2>&1; } 2>>"$tmp/bg.times"
done
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"

python3 - "$tmp" "$hours" "$load_before" "$load_after" <<'EOF'
import json, re, sys
tmp, hours, load_before, load_after = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]

def gnu_time(path):
    text = open(path).read()
    def field(name):
        return re.search(re.escape(name) + r": (.*)", text).group(1).strip()
    wall = 0.0
    for part in field("Elapsed (wall clock) time (h:mm:ss or m:ss)").split(":"):
        wall = wall * 60 + float(part)
    return wall, float(field("User time (seconds)")), int(field("Maximum resident set size (kbytes)")) / 1024

reps = {}
for b in json.load(open(f"{tmp}/bench.json"))["benchmarks"]:
    if b.get("run_type") == "iteration":
        scale = {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
        reps.setdefault(b["run_name"], []).append(b["cpu_time"] * scale)  # ns
bench = {k: min(v) for k, v in reps.items()}
median = {k: sorted(v)[len(v) // 2] for k, v in reps.items()}
run = json.load(open(f"{tmp}/run/summary.json"))
run_wall, run_cpu, run_rss = gnu_time(f"{tmp}/run.time")
bg_wall, bg_cpu = min(tuple(map(float, line.split())) for line in open(f"{tmp}/bg.times") if line.strip())
bg_steps = 300 / 0.001
sim_s = run["survival_s"]

print(f"load average before {load_before}, after {load_after} (2 cores)")
print(f"| measure | this run | bar | goal |")
print(f"|---|---|---|---|")
print(f"| {hours}-hour exp1 condition-A run (seed 4; ended: {run['end_cause']} at {sim_s:.0f} s), process wall time "
      f"| {run_wall:.1f} s ({sim_s / run_wall:,.0f}x real time; CPU {run_cpu:.1f} s, {sim_s / run_cpu:,.0f}x; "
      f"{run['ticks'] / run_wall:,.0f} ticks/s) | {hours * 0.75:g} s (4,800x) | {hours * 0.5:g} s (7,200x) |")
cs = bench["BM_CoupledStep"]
print(f"| coupled BG step, 2 + 36 channels (BM_CoupledStep, CPU) | {cs:.0f} ns ({1e9 / cs / 1e6:.2f} M steps/s; "
      f"median {median['BM_CoupledStep']:.0f} ns) | 120 ns | 80 ns |")
per_step = bg_wall / bg_steps * 1e9
print(f"| `animat bg --loop coupled`, 300 s, 2 + 36 channels, --every 100000, per step of process wall time (least of 5) "
      f"| {per_step:.0f} ns ({per_step / cs:.2f}x the benchmark; CPU {bg_cpu / bg_steps * 1e9:.0f} ns) "
      f"| within 1.5x | 1x |")
nav, sense = "BM_NavUpdateSteady/10", "BM_StepAndSense/0"
print(f"| navigation update, 100 nodes steady ({nav}, CPU) | {bench[nav] / 1e3:.1f} us "
      f"(median {median[nav] / 1e3:.1f} us) | 4 us | 2 us |")
print(f"| world step + full sensor read + reflex ({sense}, CPU) | {bench[sense] / 1e3:.2f} us "
      f"(median {median[sense] / 1e3:.2f} us) | 3 us | 2 us |")
print(f"| max RSS of the {hours}-hour run | {run_rss:.0f} MB | < 100 MB | |")
EOF
