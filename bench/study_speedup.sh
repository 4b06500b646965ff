#!/usr/bin/env bash
# The study runner's speed-up (docs/results.md, "Study runner"): one study run
# at --threads 1 and at --threads 2, one after the other in one go, with the
# same screens; prints both wall and CPU times, the ratio, the
# reconstructions per core-second (points / CPU seconds), and the serial part:
# a --resume of the finished store, which computes no point and does only
# what is not spread over the workers (configurations, store, files). On a
# shared machine the wall times show the share the scheduler gave the run
# (the "cpu" column, 100% = one core). Checks that both runs wrote the same
# study.json. Arguments after the binary are the study's. With
# NLCWFS_REPEAT=R the pair is timed R times, alternating, and every pair's
# ratio and their median are printed too: the machine's speed swings by
# a third between identical runs, more than the effect being measured.
# The control: two one-thread runs of the study at once, as two processes
# (nothing shared but the machine), against the last one-thread run alone:
# the speed-up the machine itself allows two workers. And the load average
# before and after, since other sessions share the machine.
#
#   NLCWFS_REPEAT=5 bash bench/study_speedup.sh build/apps/nlcwfs/nlcwfs placement --dr0 4 \
#       --planes=-47e3,47e3,-180e3,180e3 --screens 8 --trials 15 --fft fftw
set -euo pipefail
nlcwfs="$1"
shift
repeat=${NLCWFS_REPEAT:-1}
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# FFTW plans measured by a first, untimed run into a wisdom file of its own,
# so neither timed run measures any (and the user's wisdom cache is untouched).
export NLCWFS_FFTW_WISDOM="$scratch/wisdom"
"$nlcwfs" study "$@" --threads 2 --out "$scratch/warm" > /dev/null
timed() {  # label, then the command; prints "label wall user sys"
  local label="$1"
  shift
  /usr/bin/time -f "$label %e %U %S" -o "$scratch/$label.time" "$@" > "$scratch/$label.txt"
  cat "$scratch/$label.time"
}
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
{
  for ((r = 1; r <= repeat; ++r)); do
    rm -rf "$scratch/t1" "$scratch/t2" "$scratch/t1.sqlite" "$scratch/t2.sqlite"
    timed t1 "$nlcwfs" study "$@" --threads 1 --out "$scratch/t1"
    timed t2 "$nlcwfs" study "$@" --threads 2 --out "$scratch/t2"
  done
  timed serial "$nlcwfs" study "$@" --threads 1 --out "$scratch/t1" --resume
  timed ca "$nlcwfs" study "$@" --threads 1 --out "$scratch/ca" > "$scratch/ca.line" &
  timed cb "$nlcwfs" study "$@" --threads 1 --out "$scratch/cb" > "$scratch/cb.line"
  wait
  cat "$scratch/ca.line" "$scratch/cb.line"
} > "$scratch/times"
cmp -s "$scratch/t1/study.json" "$scratch/t2/study.json" || { echo "study.json differs between 1 and 2 threads" >&2; exit 1; }
points=$(grep -o 'points: [0-9]* computed' "$scratch/t1.txt" | grep -o '[0-9]*')
awk -v points="$points" -v load_before="$load_before" -v load_after="$(cut -d' ' -f1-3 /proc/loadavg)" '
  { wall[$1] = $2; cpu[$1] = $3 + $4 }
  $1 == "t1" { w1 = $2 }
  $1 == "t2" { ratio[++pairs] = w1 / $2 }
  END {
    printf "points (reconstructions): %d; study.json identical at 1 and 2 threads\n", points
    for (i = 1; i <= 2; ++i) {
      k = "t" i
      printf "threads %d: %7.2f s wall, %7.2f s CPU (cpu %3.0f%%), %.2f reconstructions per core-second\n",
             i, wall[k], cpu[k], 100 * cpu[k] / wall[k], points / cpu[k]
    }
    printf "speed-up at 2 threads (wall): %.2f\n", wall["t1"] / wall["t2"]
    if (pairs > 1) {
      line = ""
      for (i = 1; i <= pairs; ++i) line = line sprintf(" %.2f", ratio[i])
      for (i = 1; i <= pairs; ++i) for (j = i + 1; j <= pairs; ++j)
        if (ratio[j] < ratio[i]) { t = ratio[i]; ratio[i] = ratio[j]; ratio[j] = t }
      m = (pairs % 2) ? ratio[(pairs + 1) / 2] : (ratio[pairs / 2] + ratio[pairs / 2 + 1]) / 2
      printf "speed-up of each of the %d pairs (wall):%s; median %.2f\n", pairs, line, m
    }
    slow = wall["ca"] > wall["cb"] ? wall["ca"] : wall["cb"]
    printf "control: two 1-thread processes at once: %.2f and %.2f s wall, one alone %.2f s: the machine allows at most %.2f at 2 workers\n",
           wall["ca"], wall["cb"], wall["t1"], 2 * wall["t1"] / slow
    printf "load average (1, 5, 15 min): before %s, after %s\n", load_before, load_after
    s = cpu["serial"] / cpu["t1"]
    printf "serial part (--resume of the finished store): %.2f s CPU, %.1f%% of the 1-thread run: at most %.2f at 2 threads on 2 free cores\n",
           cpu["serial"], 100 * s, 1 / (s + (1 - s) / 2)
  }' "$scratch/times"
