#!/usr/bin/env bash
# The GS candidates of docs/results.md ("GS loop variants", issue 9), every
# one on the same screens: passes its arguments (configuration, K, screens,
# seed, backend, unwrapper) to build/bench/bench_gs_methods.
#
#   bash bench/run_gs_methods.sh --config paper --oversample 4 --screens 100 --seed 501 --fft fftw
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench="${NLCWFS_BUILD_DIR:-$here/build}/bench/bench_gs_methods"
methods=(
  baseline
  order=3210 order=2301 order=1032
  relax=1.5 relax=0.7
  mom=0.5 mom=1 mom=0.5,gsstep amom=3 hb=0.5
  pupamp whole tie
  order=3210,pupamp
  order=3210,relax=1.5
  pupamp,relax=1.3 pupamp,relax=1.5 pupamp,relax=1.7
  order=3210,pupamp,relax=1.2 order=3210,pupamp,relax=1.3 order=3210,pupamp,relax=1.5
  order=3210,pupamp,mom=0.5,gsstep
  order=3210,pupamp,relax=1.5,mom=0.5,gsstep
)
args=()
for m in "${methods[@]}"; do
  if [ "$m" = baseline ]; then args+=(--method baseline); else args+=(--method "$m:$m"); fi
done
exec "$bench" "$@" "${args[@]}"
