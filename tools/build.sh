#!/usr/bin/env bash
# Configures and builds one configuration: `tools/build.sh` (optimised, build/) or
# `tools/build.sh asan` (AddressSanitizer + UndefinedBehaviorSanitizer, build-asan/).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
case "${1:-release}" in
  release) cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
           cmake --build build -j"$jobs" ;;
  asan)    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANIMAT_SANITIZE=ON -DANIMAT_BUILD_BENCH=OFF >/dev/null
           cmake --build build-asan -j"$jobs" ;;
  *) echo "build.sh: unknown configuration '$1' (expected release or asan)" >&2; exit 2 ;;
esac
