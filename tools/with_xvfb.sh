#!/usr/bin/env bash
# Runs a command on a private virtual X display: `tools/with_xvfb.sh CMD ARGS...`.
# Xvfb picks a free display number itself (-displayfd), so parallel tests never race for one
# (xvfb-run -a can). The server is stopped when the command ends; the command's exit code is
# returned. Used by the window tests (tests/view_test.cpp) and tools/view_fps.sh.
set -euo pipefail
command -v Xvfb >/dev/null || { echo "with_xvfb.sh: Xvfb is not installed (package xvfb, tools/setup.sh)" >&2; exit 3; }
size="${XVFB_SCREEN:-1920x1080x24}"
fifo="$(mktemp -u /tmp/animat_xvfb.XXXXXX)"
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 "$size" -nolisten tcp -noreset 3>"$fifo" 2>/dev/null &
xpid=$!
trap 'kill "$xpid" 2>/dev/null || true; wait "$xpid" 2>/dev/null || true; rm -f "$fifo"' EXIT
read -r -t 20 num <"$fifo" || { echo "with_xvfb.sh: Xvfb did not start" >&2; exit 3; }
export DISPLAY=":$num"
unset WAYLAND_DISPLAY
set +e
"$@"
rc=$?
exit $rc
