#!/usr/bin/env bash
# The sanitizer job: the fixed, hls and model tests built with AddressSanitizer
# and UndefinedBehaviorSanitizer, no recovery (the first report fails the
# test), at -O1 with line tables only (-g1: file and line in the reports; a
# full -O2 -g build of the template-heavy fixed tests takes several times
# longer to compile; five of them compile at -O0, tests/CMakeLists.txt),
# in build-asan/. Only what those labels need is built
# (no benches, no Verilator models, no width-sweep kernel instances), so the
# job fits CI's budget; scripts/test.sh runs it after the main tests and
# docs/usage.md says what it costs.
#   bash scripts/sanitize.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NLCWFS_ASAN_BUILD_DIR:-$root/build-asan}
labels="fixed|hls|model"  # the target nlcwfs_tests_sanitized builds these (tests/CMakeLists.txt)
flags="-O1 -g1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=None -DNLCWFS_VERILATOR=OFF -DNLCWFS_BUILD_BENCH=OFF \
  -DNLCWFS_SWEEP_INSTANCES=OFF -DNLCWFS_BUILD_PYTHON=OFF -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  > /dev/null
cmake --build "$build" -j "$(nproc)" --target nlcwfs_tests_sanitized
built=$(date +%s)
cd "$build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j "$(nproc)" --timeout 1200 -L "$labels"
echo "sanitize.sh: labels $labels: build $((built - start)) s, tests $(($(date +%s) - built)) s"
