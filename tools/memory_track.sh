#!/usr/bin/env bash
# Prints the resident memory of one `animat run` as the simulated hours pass (issue 14: memory
# flat over a 24-hour run, under 100 MB): an exp1 condition-A run of H hours (24 by default) at
# seed N (1 by default: seed 1 lives the whole 24 h; seeds 2-4 in condition A die before, and
# a run that ends early says nothing of the hours after). Five times a second it reads the process's
# VmRSS and VmHWM (/proc/PID/status) and the simulated time of the trace's last row, and prints
# one row per simulated hour reached, then the run's end and its max RSS (/usr/bin/time -v).
# `tools/memory_track.sh [--hours H] [--seed N]`
set -euo pipefail
cd "$(dirname "$0")/.."
hours=24 seed=1
while [ $# -gt 0 ]; do
  case "$1" in
    --hours) hours="${2:?--hours needs a number}"; shift 2 ;;
    --seed) seed="${2:?--seed needs a number}"; shift 2 ;;
    *) echo "memory_track.sh: unknown option '$1' (expected --hours H or --seed N)" >&2; exit 2 ;;
  esac
done
for v in "$hours" "$seed"; do
  case "$v" in '' | *[!0-9]*) echo "memory_track.sh: expected whole numbers for --hours and --seed, got '$v'" >&2; exit 2 ;; esac
done
bin=build/animat
[ -x "$bin" ] || { echo "memory_track.sh: build first (tools/build.sh): no $bin" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "memory_track.sh: needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }
tmp="$(mktemp -d /tmp/animat_memory.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT

/usr/bin/time -v "$bin" run scenes/exp1.json --condition A --seed "$seed" --duration "${hours}h" --out "$tmp/run" \
  >/dev/null 2>"$tmp/run.time" &
time_pid=$!
python3 - "$tmp" "$hours" "$seed" "$time_pid" <<'EOF'
import os, re, sys, time
tmp, hours, seed, time_pid = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])

def animat_pid():  # the run is /usr/bin/time's child
    for _ in range(100):
        try:
            kids = open(f"/proc/{time_pid}/task/{time_pid}/children").read().split()
            if kids:
                return int(kids[0])
        except OSError:
            return None
        time.sleep(0.05)
    return None

def status(pid):
    try:
        text = open(f"/proc/{pid}/status").read()
    except OSError:
        return None
    kb = lambda k: int(re.search(k + r":\s+(\d+) kB", text).group(1))
    return kb("VmRSS") / 1024, kb("VmHWM") / 1024

def last_t(path):  # simulated time of the last complete row of the trace being written
    try:
        with open(path, "rb") as f:
            f.seek(max(0, os.path.getsize(path) - 4096))
            rows = f.read().split(b"\n")[:-1]
        return float(rows[-1].split(b",")[0]) if len(rows) > 1 else 0.0
    except (OSError, ValueError):
        return None

pid = animat_pid()
print(f"exp1, condition A, seed {seed}, {hours} h: resident memory of the process as simulated time passes")
print("| simulated time | VmRSS | VmHWM (peak so far) |")
print("|---|---|---|")
next_h = 1
while pid is not None and os.path.exists(f"/proc/{pid}"):
    s, t = status(pid), last_t(f"{tmp}/run/trace.csv.partial")
    if s and t is not None and t >= next_h * 3600:
        print(f"| {t / 3600:.1f} h | {s[0]:.1f} MB | {s[1]:.1f} MB |", flush=True)
        next_h = int(t // 3600) + 1
    time.sleep(0.2)
EOF
wait "$time_pid" || { echo "memory_track.sh: the run failed:" >&2; tail -3 "$tmp/run.time" >&2; exit 1; }
python3 - "$tmp" <<'EOF'
import json, re, sys
tmp = sys.argv[1]
run = json.load(open(f"{tmp}/run/summary.json"))
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f"{tmp}/run.time").read()).group(1)) / 1024
print(f"run ended: {run['end_cause']} at {run['survival_s'] / 3600:.2f} h, {run['map_nodes']} map nodes; "
      f"max RSS {rss:.1f} MB (/usr/bin/time)")
EOF
