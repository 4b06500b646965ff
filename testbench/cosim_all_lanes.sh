#!/usr/bin/env bash
# Issue 11's cosimulation at every lane count: the N = 32 RTL tops with
# L = 1, 2, 4, 8, 16 lanes (plain and with the GS variant units) against the
# C model, `nlcwfs cosim <N = 32 design> --lanes L --screens S --json` (the
# N = 32 design of the tests, tests/cli/cli_test_util.hpp kN32Dr4: D/r0 = 4
# at --n 32, a 30 px detector, its four planes) for both GS
# methods (the default, on the tops with the variant units; the plain loop,
# --pupil-amplitude off --relax 1 --escape-ratio 0 --start flat, on the plain tops), and the default
# method with the passes overlapped (--overlap, the tops with the units and
# OverlapPasses: docs/architecture.md, "Overlapped passes in the RTL"). Checks every screen
# bit-exact and the RTL's frame and latency clocks equal to the cycle
# model's; prints a table (docs/results.md, "The lanes in the RTL,
# cosimulated") and exits 1 if any check fails.
#
#   bash testbench/cosim_all_lanes.sh [BUILD_DIR] [SCREENS]
#
# BUILD_DIR (default build-lanes/ in the repository) is configured with
# -DNLCWFS_RTL_ALL_LANES=ON (testbench/CMakeLists.txt) and only nlcwfs is
# built in it. After a first build, each top's generated C++ is compiled
# again on its own, afresh (its objects removed) and without ccache
# (CCACHE_DISABLE), so the table's compile times are real ones, at every
# run; everything else uses ccache if it is installed. NLCWFS_COMPILE_TIMES=0 skips the timed
# compiles (the table then says "not timed"). Builds run at nice 10 with
# make -j2 (NLCWFS_JOBS overrides the 2).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-lanes}
screens=${2:-8}
jobs=${NLCWFS_JOBS:-2}
lanes_list=(1 2 4 8 16)
config=(--dr0 4 --n 32 --detector 30
        --planes=49812.030075187962,-49812.030075187962,58740.60150375939,-58740.60150375939)
logs=$build/cosim_all_lanes  # the logs and each run's JSON
mkdir -p "$logs"

launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
echo "cosim_all_lanes: configuring $build (NLCWFS_RTL_ALL_LANES=ON; Verilator runs here)" >&2
nice -n 10 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DNLCWFS_RTL_ALL_LANES=ON "${launcher[@]}" \
  > "$logs/configure.log" 2>&1 || { cat "$logs/configure.log" >&2; exit 1; }

# The top of L lanes: Vtop32 (L = 1) or Vtop32l<L>, with a "v" for the
# variant units and "vo" for them and the passes overlapped.
top_name() {
  if [ "$1" = 1 ]; then echo "Vtop32$2"; else echo "Vtop32l$1$2"; fi
}

# Compiles the objects of one Verilated top; notes its wall and CPU seconds.
declare -A compile_wall compile_cpu
compile_top() {
  local top=$1 objs
  objs=$(grep -oE "(verilated/nlcwfs_rtl_tops/$top/[^ :]*\.cpp\.o|Unity/unity_${top}_cxx\.cxx\.o)" \
           "$build/testbench/Makefile" | sort -u)
  if [ -z "$objs" ]; then
    echo "cosim_all_lanes: no objects of $top in $build/testbench/Makefile" >&2
    exit 1
  fi
  # Removed first, so a second run measures a compile too.
  for o in $objs; do rm -f "$build/testbench/CMakeFiles/nlcwfs_rtl_tops.dir/$o"; done
  CCACHE_DISABLE=1 /usr/bin/time -o "$logs/compile_$top.time" -f "%e %U %S" \
    nice -n 10 make -C "$build/testbench" -j"$jobs" $objs > "$logs/compile_$top.log" 2>&1 \
    || { cat "$logs/compile_$top.log" >&2; exit 1; }
  read -r wall user sys < "$logs/compile_$top.time"
  compile_wall[$top]=$wall
  compile_cpu[$top]=$(python3 -c "print(round($user + $sys, 1))")
  echo "cosim_all_lanes: compiled $top: ${compile_cpu[$top]} s of CPU, $wall s wall" >&2
}
# nlcwfs first, whole: the tables the tops read and every generated file in
# place (make touches a Verilator output older than its run's first one, and
# a unity object's sources are known only after its first compile: timed
# before that, the tops would all be compiled again after).
build_nlcwfs() {
  echo "cosim_all_lanes: building nlcwfs ($1)" >&2
  nice -n 10 cmake --build "$build" --target nlcwfs -j"$jobs" > "$logs/build_$1.log" 2>&1 \
    || { tail -40 "$logs/build_$1.log" >&2; exit 1; }
}
build_nlcwfs first
if [ "${NLCWFS_COMPILE_TIMES:-1}" != 0 ]; then
  for l in "${lanes_list[@]}"; do
    for v in "" v vo; do compile_top "$(top_name "$l" "$v")"; done
  done
  build_nlcwfs relink
fi
exe=$build/apps/nlcwfs/nlcwfs

# One cosimulation; appends its row to the table and returns 1 if a check fails.
rows=()
failed=0
cosim_row() {
  local l=$1 method=$2 top=$3
  shift 3
  local out=$logs/cosim_l${l}_$method.json start end
  start=$(date +%s.%N)
  if ! nice -n 10 "$exe" cosim "${config[@]}" --lanes "$l" --screens "$screens" --json "$@" > "$out" 2> "$out.err"; then
    echo "cosim_all_lanes: nlcwfs cosim --lanes $l ($method) failed:" >&2
    cat "$out.err" >&2
    failed=1
  fi
  end=$(date +%s.%N)
  local row
  row=$(python3 - "$out" "$l" "$method" "$top" "$start" "$end" "${compile_cpu[$top]:-not timed}" \
          "${compile_wall[$top]:-not timed}" <<'EOF'
import json, sys
path, l, method, top, start, end, cpu, wall = sys.argv[1:]
try:
    j = json.load(open(path))
except (OSError, ValueError):
    print(f"| {l} | {method} ({top}) | no result | | | | | | | | {cpu} / {wall} |")
    sys.exit(1)
s = j["per_screen"]
exact = sum(1 for x in s if x["bit_exact"])
clocks = sum(1 for x in s if x["cycles_per_frame"] == x["cycles_model_frame"]
             and x["cycles_latency"] == x["cycles_model_latency"])
ok = (j["bit_exact"] and exact == len(s) and clocks == len(s) and j["lanes"] == int(l)
      and j["variant_units"] == ("v" in top[len("Vtop32"):]) and j["overlap"] == top.endswith("o"))
print(f"| {l} | {method} ({top}) | {exact} / {len(s)} | {clocks} / {len(s)} | {j['cycles_per_iteration']:,} | "
      f"{j['bound_cycles_per_iteration']:,.0f} | {j['ratio_to_bound']:.4f} | {j['iterations']:g} | "
      f"{j['frame_latency_us']:.1f} | {float(end) - float(start):.1f} | {cpu} / {wall} |")
sys.exit(0 if ok else 1)
EOF
  ) || failed=1
  rows+=("$row")
}
for l in "${lanes_list[@]}"; do
  cosim_row "$l" default "$(top_name "$l" v)"
  cosim_row "$l" plain "$(top_name "$l" "")" --pupil-amplitude off --relax 1 --escape-ratio 0 --start flat
  cosim_row "$l" overlapped "$(top_name "$l" vo)" --overlap
done

echo "N = 32, P = 4 (nlcwfs cosim ${config[*]} --screens $screens), 250 MHz assumed; compile: the top's generated C++, CPU s / wall s"
echo "| L | method (top) | screens bit-exact | frame clocks = cycle model | cycles per loop | bound 2(P+1)N^2/L | ratio | mean loops | frame latency (us) | cosim wall (s) | compile (s) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
if [ "$failed" != 0 ]; then
  echo "cosim_all_lanes: a check FAILED (see above)" >&2
  exit 1
fi
echo "cosim_all_lanes: every screen bit-exact at every L, the clocks those of the cycle model" >&2
