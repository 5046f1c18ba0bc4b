#!/usr/bin/env bash
# Prints "FROM TO" (simulated seconds) of the clip in which the animat reloads E_P and then
# converts it at E, from a run's events.csv: 20 s before the first reload_start of ReloadEp to
# 20 s after the reload_stop of the next ReloadE. A run with no such sequence (it may live on
# its initial E_P for hours, or die first) gets the clip of its first ReloadE instead: 20 s
# before its reload_start to 20 s after its reload_stop. Exit 1 when the run never reloads.
# A rule on the run's own events, not a time: the model may change (tools/main.sh,
# tools/make_examples.sh).
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: tools/reload_clip.sh EVENTS.csv" >&2; exit 2; }
awk -F, '
  $2 == "reload_start" && $3 == "ReloadEp" && !ep { ep = $1 }
  ep && $2 == "reload_start" && $3 == "ReloadE" && $1 > ep && !e { e = $1 }
  e && $2 == "reload_stop" && $3 == "ReloadE" && $1 > e && !stop { stop = $1 }
  $2 == "reload_start" && $3 == "ReloadE" && !e1 { e1 = $1 }
  e1 && $2 == "reload_stop" && $3 == "ReloadE" && $1 > e1 && !stop1 { stop1 = $1 }
  END {
    if (stop) { f = ep - 20; t = stop + 20 }
    else if (stop1) { f = e1 - 20; t = stop1 + 20 }
    else exit 1
    if (f < 0) f = 0
    printf "%.2f %.2f\n", f, t
  }' "$1" ||
  { echo "reload_clip.sh: no reload of E in $1" >&2; exit 1; }
