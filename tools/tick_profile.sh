#!/usr/bin/env bash
# Prints where a tick's instructions go, stage by stage: callgrind instruction counts (they do
# not move with the machine's load, unlike wall time) of an exp1 condition-A run, seed 4, of
# SECONDS simulated seconds (600 by default), divided by its ticks. It runs
# build/animat_profile, the run without the recorder's files (`animat run` runs under valgrind
# too, since the render stack is a module it does not load, but writes its trace: README,
# "Speed"); valgrind has no AVX-512, so the BG step runs its AVX2 copy here.
# `tools/tick_profile.sh [--seconds S] [--keep FILE]`; 600 s take about 20 s under valgrind (session 21).
# --keep FILE keeps the callgrind output (for callgrind_annotate's function-level view).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=600
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="${2:?--seconds needs a number}"; shift 2 ;;
    --keep) keep="${2:?--keep needs a file name}"; shift 2 ;;
    *) echo "tick_profile.sh: unknown argument '$1' (expected --seconds S or --keep FILE)" >&2; exit 2 ;;
  esac
done
case "$seconds" in '' | *[!0-9]*) echo "tick_profile.sh: --seconds: expected a whole number of seconds, got '$seconds'" >&2; exit 2 ;; esac
bin=build/animat_profile
[ -x "$bin" ] || { echo "tick_profile.sh: build first (tools/build.sh): no $bin" >&2; exit 2; }
command -v valgrind >/dev/null && command -v callgrind_annotate >/dev/null ||
  { echo "tick_profile.sh: needs valgrind and callgrind_annotate (Debian package 'valgrind')" >&2; exit 2; }
tmp="$(mktemp -d /tmp/animat_profile.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT

valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.out" "$bin" scenes/exp1.json "$seconds" 4 >"$tmp/run.txt" 2>"$tmp/valgrind.txt"
callgrind_annotate --inclusive=yes "$tmp/cg.out" >"$tmp/annotate.txt"
if [ -n "$keep" ]; then cp "$tmp/cg.out" "$keep"; fi

python3 - "$tmp" "$seconds" <<'EOF'
import re, sys
tmp, seconds = sys.argv[1], sys.argv[2]
run = open(f"{tmp}/run.txt").read()
ticks = int(re.search(r"(\d+) ticks", run).group(1))
inclusive = {}
for line in open(f"{tmp}/annotate.txt"):
    m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\S*?:(.*?) \[", line)
    if m:
        name = m.group(2)
        inclusive.setdefault(name, int(m.group(1).replace(",", "")))

def per_tick(pattern, optional=False):
    hits = [v for k, v in inclusive.items() if re.search(pattern, k)]
    if not hits:
        if optional:
            return None
        sys.exit(f"tick_profile.sh: no function matching {pattern!r} in the profile")
    return max(hits) / ticks

rows = [
    # (label, function, part of the row above); the persistence sums are inside the step since
    # session 10 (bg::step_with_persistence), a row of their own before it.
    ("BG: 50 coupled steps (`bg::step`, `bg::step_with_persistence`)",
     r"^animat::bg::step(_with_persistence)?\(animat::bg::CoupledModel", False),
    ("BG: 50 persistence additions (`control::add_persistence`, before session 10)",
     r"^animat::control::add_persistence\(", False),
    ("senses (`Senses::read`: camera, Prox, sonars)", r"^animat::Senses::read\(", False),
    ("senses: the camera of it (`Camera::capture`)", r"^animat::Camera::capture", True),
    ("navigation (`Navigation::update`)", r"^animat::nav::Navigation::update\(", False),
]
tick = per_tick(r"^animat::sim::Simulation::tick\(\)")
print(f"exp1, condition A, seed 4, first {seconds} s ({ticks} ticks): instructions per tick (callgrind)")
print("| stage | instructions per tick |")
print("|---|---|")
top = 0.0
for label, pattern, part in rows:
    v = per_tick(pattern, optional="add_persistence" in pattern)
    if v is None:
        print(f"| {label} | (inside the step) |")
        continue
    if not part:
        top += v
    print(f"| {label} | {v / 1e3:.1f}k |")
print(f"| world step, saliences, readouts, reflex, metabolism (the rest) | {(tick - top) / 1e3:.1f}k |")
print(f"| whole tick (`Simulation::tick`) | {tick / 1e3:.1f}k |")
print(f"coupled BG step: {per_tick(r'^animat::bg::step(_with_persistence)?[(]animat::bg::CoupledModel') / 50:,.0f} instructions")
EOF
