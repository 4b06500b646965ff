#!/usr/bin/env bash
# Install what is missing, build everything, run every test (all CTest
# labels; with the vendor's ap_fixed.h folder in NLCWFS_AP_TYPES_DIR that
# includes the vendor label), then the sanitizer job (scripts/sanitize.sh).
# Prints how long each step took. The python label (tests/python, when the
# module was built) runs pytest through scripts/pytest.sh, which fails a run
# that collects no tests (pytest's exit status 5) by name.
#   NLCWFS_AP_TYPES_DIR=<folder with ap_fixed.h>   optional (.ci/run sets it)
#   NLCWFS_SKIP_SANITIZE=1                          skip the sanitizer job
#   NLCWFS_VENDOR_COMPARE=1                         also the whole-program vendor
#       comparison (scripts/vendor_compare.sh: a second build of nlcwfs, about
#       5 minutes here; left out of CI to keep it within its budget, the vendor
#       label already compares the kernel on 32 screens)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NLCWFS_BUILD_DIR:-$root/build}
t0=$(date +%s)
step() { echo "test.sh: $1 done at $(( $(date +%s) - t0 )) s"; }

"$root/scripts/install-deps.sh"
step "dependencies"

extra=()
if [ -n "${NLCWFS_AP_TYPES_DIR:-}" ]; then
  [ -f "$NLCWFS_AP_TYPES_DIR/ap_fixed.h" ] || {
    echo "test.sh: NLCWFS_AP_TYPES_DIR = '$NLCWFS_AP_TYPES_DIR' holds no ap_fixed.h" >&2
    exit 2
  }
  extra+=("-DAP_TYPES_INCLUDE_DIR=$NLCWFS_AP_TYPES_DIR")
fi
NLCWFS_BUILD_DIR=$build "$root/scripts/build.sh" "${extra[@]}"
step "build"

(cd "$build" && ctest --output-on-failure -j "$(nproc)" --timeout 1200)
step "tests (every label)"

if [ "${NLCWFS_SKIP_SANITIZE:-0}" != 1 ]; then
  "$root/scripts/sanitize.sh"
  step "sanitizer job"
fi

if [ -n "${NLCWFS_AP_TYPES_DIR:-}" ] && [ "${NLCWFS_VENDOR_COMPARE:-0}" = 1 ]; then
  "$root/scripts/vendor_compare.sh" "$build" "$NLCWFS_AP_TYPES_DIR"
  step "vendor comparison of the whole program"
fi
