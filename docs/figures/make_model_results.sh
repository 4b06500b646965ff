#!/usr/bin/env bash
# Regenerates the reference-model figures and tables of docs/results.md:
#   bash docs/figures/make_model_results.sh [build/apps/nlcwfs/nlcwfs] [out-folder]
# Pictures land in docs/figures/, raw JSON in the out folder (default
# /tmp/nlcwfs-results). Takes about 25 minutes on the 2-core machine (the
# D/r0 = 8 Z-map, 16 screens in the design's loop order, about 5 of them).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
exe=${1:-$root/build/apps/nlcwfs/nlcwfs}
out=${2:-/tmp/nlcwfs-results}
mkdir -p "$out"
paper4="--dr0 4 --planes=-47e3,47e3,-180e3,180e3"

for k in 1 4; do
  "$exe" reconstruct --dr0 8 --screens 16 --oversample $k --json --out "$out/dr0_8_k$k" > "$out/dr0_8_k$k.json"
  "$exe" reconstruct $paper4 --screens 16 --oversample $k --json --out "$out/paper_dr0_4_k$k" > "$out/paper_dr0_4_k$k.json"
done
cp "$out/dr0_8_k4/phases.png" "$root/docs/figures/default_phases.png"
cp "$out/dr0_8_k4/intensities.png" "$root/docs/figures/default_intensities.png"
cp "$out/dr0_8_k4/convergence.png" "$root/docs/figures/default_convergence.png"

"$exe" study planes $paper4 --screens 16 --out "$out/study_planes" > "$out/study_planes.txt"
cp "$out/study_planes/study.png" "$root/docs/figures/study_planes.png"
"$exe" study sampling --dr0 8 --screens 16 --out "$out/study_sampling" > "$out/study_sampling.txt"
cp "$out/study_sampling/study.png" "$root/docs/figures/study_sampling.png"
[ "${SKIP_PLACEMENT:-0}" = 1 ] || "$exe" study placement $paper4 --screens 8 --trials 200 --out "$out/study_placement" > "$out/study_placement.txt"
[ "${SKIP_PLACEMENT:-0}" = 1 ] || cp "$out/study_placement/study.png" "$root/docs/figures/study_placement.png"
# Z_near x Z_far maps (results.md, "Z_near x Z_far maps").
for d in 4 8; do
  "$exe" study zmap --dr0 $d --screens 16 --fft fftw --out "$out/study_zmap_dr$d" > "$out/study_zmap_dr$d.txt"
  cp "$out/study_zmap_dr$d/study_zmap_wfe.png" "$root/docs/figures/study_zmap_dr${d}_wfe.png"
  cp "$out/study_zmap_dr$d/study_zmap_loops.png" "$root/docs/figures/study_zmap_dr${d}_loops.png"
done
echo "done: $out"
