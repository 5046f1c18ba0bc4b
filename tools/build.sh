#!/usr/bin/env bash
# Configures and builds one configuration: `tools/build.sh` (optimised, build/) or
# `tools/build.sh asan` (AddressSanitizer + UndefinedBehaviorSanitizer, build-asan/).
# A new build folder is configured for Ninja when it is installed (tools/setup.sh installs
# ninja-build); a folder configured before keeps its generator.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
configure() {
  local dir=$1; shift
  local gen=()
  if [ ! -f "$dir/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then gen=(-G Ninja); fi
  cmake -S . -B "$dir" "${gen[@]}" "$@" >/dev/null
}
case "${1:-release}" in
  release) configure build -DCMAKE_BUILD_TYPE=Release
           cmake --build build -j"$jobs" ;;
  # The sanitizer build at -O1 with line tables (-g1: every frame of a report still has its
  # file and line), not RelWithDebInfo's -O2 -g: ~40% less compile time, the same checks.
  asan)    configure build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANIMAT_SANITIZE=ON -DANIMAT_BUILD_BENCH=OFF \
             -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
           cmake --build build-asan -j"$jobs" ;;
  *) echo "build.sh: unknown configuration '$1' (expected release or asan)" >&2; exit 2 ;;
esac
