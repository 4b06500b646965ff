#!/usr/bin/env bash
# The Z-maps at D/r0 = 32 and 64 as benchmarks (docs/results.md, "Z_near x
# Z_far maps"): the full 6 x 6 maps are out of reach of one machine, so
# this runs a reduced map around the design's planes and prints what it
# cost: points, wall and CPU seconds, seconds per reconstruction, the peak
# memory, and the map itself. The grids grow as (D/r0)^2 (the pitch is
# r0 / 4 and the far plane's beam widens), so:
#   D/r0 = 32: a 3 x 3 map, Z_near = Z_T, 2 Z_T, 4 Z_T (0.92-3.67 km) and
#              Z_far = 31.4, 49.8, 79.1 km (factors of 4^(1/3) around
#              C D^2/lambda), every cell on the detector of the 79.1 km
#              plane, grids of 1536, 1800 and 2880 px, the truth at --oversample 2
#              (3.0 GB a worker at the largest grid; 4 would need more
#              than twice that);
#   D/r0 = 64: the design's cell alone (0.92 / 49.8 km), a 7200 px grid,
#              the truth at --oversample 1: 7.3 GB at its peak (the
#              memory check estimates 13.9), so one worker.
# Every run resumes its store, so a stopped benchmark goes on where it was.
#
#   bash bench/study_zmap_large.sh build/apps/nlcwfs/nlcwfs 32 [out_dir] [extra study flags...]
#   bash bench/study_zmap_large.sh build/apps/nlcwfs/nlcwfs 64 [out_dir] [extra study flags...]
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: study_zmap_large.sh NLCWFS 32|64 [OUT_DIR] [study flags...]" >&2
  exit 2
fi
nlcwfs="$1"
dr0="$2"
out="${3:-zmap_dr$dr0}"
shift $(($# >= 3 ? 3 : 2))
case "$dr0" in
  32) grid=(--znear 917.82189849624:3671.287593984962:3 --zfar 31379.612614862908:79071.9:3
            --oversample 2 --screens 2 --threads 2) ;;
  64) grid=(--znear 917.82189849624:917.82189849624:1 --zfar 49812.03007518796:49812.03007518796:1
            --oversample 1 --screens 1 --threads 1) ;;
  *) echo "study_zmap_large.sh: D/r0 '$dr0': allowed 32 or 64" >&2; exit 2 ;;
esac
times="$(mktemp)"
trap 'rm -f "$times"' EXIT
/usr/bin/time -f "%e %U %S %M" -o "$times" \
  "$nlcwfs" study zmap --dr0 "$dr0" "${grid[@]}" --fft fftw --out "$out" --resume "$@"
read -r wall user sys peak_kb < "$times"
points=$(/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(sum(r["metrics"]["screens"] for r in d["rows"]))' "$out/study.json")
awk -v w="$wall" -v u="$user" -v s="$sys" -v m="$peak_kb" -v p="$points" -v d="$dr0" 'BEGIN {
  printf "D/r0 %d: %d points (reconstructions) in the map, %.0f s wall, %.0f s CPU this run, peak %.1f GB\n", d, p, w, u + s, m / 1048576
  printf "(a resumed run counts only the points it computed in its CPU seconds: see the study line above)\n"
}'
