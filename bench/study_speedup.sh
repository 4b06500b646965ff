#!/usr/bin/env bash
# The study runner's speed-up (docs/results.md, "Study runner"): one study run
# at --threads 1 and at --threads 2, one after the other in one go, with the
# same screens; prints both wall times, the ratio, the reconstructions per
# core-second of each (points / (wall time x threads)), and checks that both
# wrote the same study.json. Arguments after the binary are the study's.
#
#   bash bench/study_speedup.sh build/apps/nlcwfs/nlcwfs placement --dr0 4 \
#       --planes=-47e3,47e3,-180e3,180e3 --screens 4 --trials 7 --fft fftw
set -euo pipefail
nlcwfs="$1"
shift
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# FFTW plans measured by a first, untimed run into a wisdom file of its own,
# so neither timed run measures any (and the user's wisdom cache is untouched).
export NLCWFS_FFTW_WISDOM="$scratch/wisdom"
"$nlcwfs" study "$@" --threads 2 --out "$scratch/warm" > /dev/null
declare -A wall
for t in 1 2; do
  start=$(date +%s.%N)
  "$nlcwfs" study "$@" --threads "$t" --out "$scratch/t$t" > "$scratch/t$t.txt"
  wall[$t]=$(echo "$(date +%s.%N) - $start" | bc -l)
done
cmp -s "$scratch/t1/study.json" "$scratch/t2/study.json" || { echo "study.json differs between 1 and 2 threads" >&2; exit 1; }
points=$(grep -o 'points: [0-9]* computed' "$scratch/t1.txt" | grep -o '[0-9]*')
printf 'points (reconstructions): %d; study.json identical at 1 and 2 threads\n' "$points"
for t in 1 2; do
  printf 'threads %d: %8.2f s wall, %.3f reconstructions per core-second\n' "$t" "${wall[$t]}" \
    "$(echo "$points / (${wall[$t]} * $t)" | bc -l)"
done
printf 'speed-up at 2 threads: %.2f\n' "$(echo "${wall[1]} / ${wall[2]}" | bc -l)"
