#!/usr/bin/env bash
# Area of the RTL with yosys: synth_xilinx -family xcup (UltraScale+) on the
# top (nlcwfs_top) or on one module, at grid size N and L lanes.
#
#   bash rtl/synth.sh [--n N] [--lanes L] [--variants on|off] [--overlap on|off] [--module NAME]
#                     [--build DIR] [--keep DIR]
#
# --variants on builds the GS variant units (VariantUnits = 1: the relaxed
# replacement and the pupil-amplitude reset, docs/architecture.md section 5),
# the default as in the top; off builds the plain loop (VariantUnits = 0).
# --overlap on builds the passes overlapped (OverlapPasses = 1,
# docs/architecture.md section 8); off, the default, back to back.
#
# The ROMs load the table generator's files from DIR/hls/generated (DIR: the
# CMake build, default build/; the generator target is built when the files
# are missing). The full yosys log goes to stderr's tail on failure and to
# --keep DIR/yosys.log if asked. The last line on stdout is one JSON object:
#   {"module": ..., "n": ..., "lanes": ..., "variants": ..., "overlap": ..., "dsp": ..., "bram36": ...,
#    "lut": ..., "ff": ...}
# bram36 counts a RAMB18E2 as half a RAMB36E2; lut counts logic LUTs plus LUTs
# used as RAM and shift registers; ff counts every flip-flop primitive.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
n=128
lanes=1
variants=on
variants_given=no
overlap=off
overlap_given=no
module=nlcwfs_top
build=${NLCWFS_BUILD_DIR:-$root/build}
keep=""

usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; }
die() {
  echo "synth.sh: $*" >&2
  exit 2
}

while [ $# -gt 0 ]; do
  case "$1" in
    --n) n=${2:-}; shift 2 ;;
    --lanes) lanes=${2:-}; shift 2 ;;
    --variants) variants=${2:-}; variants_given=yes; shift 2 ;;
    --overlap) overlap=${2:-}; overlap_given=yes; shift 2 ;;
    --module) module=${2:-}; shift 2 ;;
    --build) build=${2:-}; shift 2 ;;
    --keep) keep=${2:-}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1'; allowed: --n N, --lanes L, --variants on|off, --overlap on|off, --module NAME, --build DIR, --keep DIR" ;;
  esac
done

case "$n" in
  32) log2n=5 ;; 64) log2n=6 ;; 128) log2n=7 ;; 256) log2n=8 ;; 512) log2n=9 ;;
  *) die "--n $n: allowed 32, 64, 128, 256, 512" ;;
esac
case "$variants" in
  on|off) ;;
  *) die "--variants $variants: allowed on, off" ;;
esac
case "$overlap" in
  on|off) ;;
  *) die "--overlap $overlap: allowed on, off" ;;
esac
case "$lanes" in
  1|2|4|8|16) ;;
  *) die "--lanes $lanes: allowed 1, 2, 4, 8, 16" ;;
esac
src="$root/rtl/$module.sv"
[ -f "$src" ] || die "--module $module: no rtl/$module.sv; modules: $(cd "$root/rtl" && ls *.sv | sed 's/\.sv$//' | tr '\n' ' ')"
command -v yosys > /dev/null || die "yosys not found (scripts/install-deps.sh installs it)"

gen="$build/hls/generated"
twiddle="$gen/n${n}_c18_twiddle.mem"
cordic="$gen/default_dr8_cordic.mem"  # the same words for every N (16 iterations, 20-bit angles)
if [ ! -f "$twiddle" ] || [ ! -f "$cordic" ]; then
  [ -f "$build/CMakeCache.txt" ] || die "no table files in $gen and no CMake build in $build: run scripts/build.sh first"
  cmake --build "$build" --target nlcwfs_hls_tables > /dev/null
fi

# Set only the parameters the module has (chparam fails on unknown ones).
params=""
has() { grep -Eq "parameter[^;]*\\b$1\\b" "$src"; }
has Log2N && params="$params -set Log2N $log2n"
has Lanes && params="$params -set Lanes $lanes"
if ! has VariantUnits; then
  [ "$variants_given" = no ] || die "--variants $variants: $module has no VariantUnits parameter"
elif [ "$variants" = on ]; then
  params="$params -set VariantUnits 1"
else
  params="$params -set VariantUnits 0"
fi
if ! has OverlapPasses; then
  [ "$overlap_given" = no ] || die "--overlap $overlap: $module has no OverlapPasses parameter"
elif [ "$overlap" = on ]; then
  params="$params -set OverlapPasses 1"
fi
has TwiddleFile && params="$params -set TwiddleFile \"$twiddle\""
has CordicFile && params="$params -set CordicFile \"$cordic\""

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
log="$work/yosys.log"
{
  echo "read_verilog -sv -defer $root/rtl/*.sv"
  [ -n "$params" ] && echo "chparam$params $module"
  echo "hierarchy -top $module"
  echo "synth_xilinx -family xcup -flatten -top $module"
  echo "tee -o $work/stat.txt stat"
} > "$work/synth.ys"

start=$(date +%s)
if ! yosys -q -l "$log" -s "$work/synth.ys" > /dev/null 2>&1; then
  tail -30 "$log" >&2
  [ -n "$keep" ] && mkdir -p "$keep" && cp "$log" "$keep/yosys.log"
  echo "synth.sh: yosys failed on $module (N = $n, lanes = $lanes); the log's end is above" >&2
  exit 1
fi
secs=$(( $(date +%s) - start ))
[ -n "$keep" ] && mkdir -p "$keep" && cp "$log" "$work/stat.txt" "$keep/"

count() {  # sum of the cell counts whose name matches the regex $1
  awk -v re="$1" '$1 ~ re && $2 ~ /^[0-9]+$/ { s += $2 } END { print s + 0 }' "$work/stat.txt"
}
dsp=$(count '^DSP48E2$')
ramb36=$(count '^RAMB36E2$')
ramb18=$(count '^RAMB18E2$')
lut=$(count '^(LUT[1-6]|RAM[0-9]+[MSX]|RAM[0-9]+X[0-9]+[DS]|SRL16E|SRLC32E)$')
ff=$(count '^(FDRE|FDSE|FDCE|FDPE)$')
bram36=$(awk -v a="$ramb36" -v b="$ramb18" 'BEGIN { printf "%g", a + b / 2 }')

echo "synth.sh: $module at N = $n, lanes = $lanes, variants $variants, overlap $overlap: $dsp DSP48E2, $ramb36 RAMB36E2 + $ramb18 RAMB18E2, $lut LUT, $ff FF (yosys $secs s)" >&2
printf '{"module": "%s", "n": %d, "lanes": %d, "variants": "%s", "overlap": "%s", "dsp": %d, "bram36": %s, "lut": %d, "ff": %d}\n' \
  "$module" "$n" "$lanes" "$variants" "$overlap" "$dsp" "$bram36" "$lut" "$ff"
