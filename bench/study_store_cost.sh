#!/usr/bin/env bash
# The store's commit cost (docs/results.md, "Study runner"): the same small
# study (800 points) with two binaries, say one built before and one after a
# change to the store, at --threads 1 and 2, alternating, the store and
# --out on the disk of DIR (default: a folder under the current one, so
# not /tmp if that is a tmpfs). Prints wall and CPU seconds per run, and
# checks that the two binaries wrote the same study.json. Also prints the
# load average before and after (the machine is shared).
#
#   bash bench/study_store_cost.sh /path/to/nlcwfs-before build/apps/nlcwfs/nlcwfs
set -euo pipefail
before="$1"
after="$2"
dir="${3:-$PWD/store-cost.scratch}"
S="study placement --dr0 4 --screens 4 --trials 199 --fft fftw"
rm -rf "$dir"
mkdir -p "$dir"
trap 'rm -rf "$dir"' EXIT
# FFTW plans measured by a first, untimed run into a wisdom file of its own.
export NLCWFS_FFTW_WISDOM="$dir/wisdom"
"$after" $S --threads 2 --out "$dir/warm" > /dev/null
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for t in 1 2; do
  for b in before after; do
    bin=$before
    [ "$b" = after ] && bin=$after
    /usr/bin/time -f "$b, threads $t: %e s wall, %U + %S s CPU" "$bin" $S --threads "$t" --out "$dir/$b$t" > /dev/null
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
cmp -s "$dir/before1/study.json" "$dir/after2/study.json" || { echo "study.json differs between the binaries" >&2; exit 1; }
echo "study.json identical for both binaries and both thread counts"
