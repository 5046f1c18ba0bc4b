#!/usr/bin/env bash
# The README's test command: installs what is missing, builds both configurations
# (optimised, and ASan+UBSan), and runs the whole test suite under both.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh release
bash tools/build.sh asan
# intercept_tls_get_addr=0: GCC 12's sanitizer runtime takes a dynamic TLS block whose address
# is 16 past a page boundary for a glibc-2.19 header and scans a bogus range, and LeakSanitizer's
# tracer then dies at exit ("Tracer caught signal 11", DTLS range 0x201e-...; google/sanitizers
# #1322). It hit `animat run --frames` (llvmpipe's threads) in half the runs after the heap's
# layout moved with session 15's model; with the option, 0 of 12.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
echo "== tests: sanitizer build (build-asan) =="
(cd build-asan && ctest --output-on-failure -j2)
echo "== tests: optimised build (build) =="
(cd build && ctest --output-on-failure -j2)
