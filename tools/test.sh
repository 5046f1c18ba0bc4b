#!/usr/bin/env bash
# The README's test command: installs what is missing, builds both configurations
# (optimised, and ASan+UBSan), and runs the whole test suite under both.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh release
bash tools/build.sh asan
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
echo "== tests: sanitizer build (build-asan) =="
(cd build-asan && ctest --output-on-failure -j2)
echo "== tests: optimised build (build) =="
(cd build && ctest --output-on-failure -j2)
