// The lanes table of docs/results.md ("Lanes"): for L = 1, 2, 4, 8, 16 at
// N = 128, P = 4, the clocks of a pass and of a loop, the ratio to the bound
// 2(P+1)N^2/L, and the frame latency (last input word to last phase word)
// and throughput at 250 MHz for a frame of the given mean loop count, and
// at the 20-loop cap. Every
// figure comes from the cycle model (hls/cycles.hpp), which tests/hls
// asserts equal to the C model's counted clocks at every L. A mean over
// frames of a clock count linear in the loops is the count at the mean loops.
// A third table is the case for the 1.03 target (docs/architecture.md,
// section 8): from the cycle model's S = N^2 / L and d = pass - S, what a
// loop would be with one barrier a plane (the row/column order alternated)
// and with two frames interleaved in the engine (derived, not built). The
// fourth and fifth are the passes overlapped (the next pass starts once
// what it reads is written), built in the C model (Params::kOverlapPasses),
// for both kernels.
//   bench_hls_lanes [loops_plain_default loops_plain_paper loops_variant_default loops_variant_paper]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hls/cycles.hpp"
#include "hls/params.hpp"

namespace {

using nlcwfs::hls::CycleModel;

struct Row {
  const char* name;
  double loops;
};

// Calls f(P{}) for P = Base at L = 1, 2, 4, 8, 16: one table row each.
template <class Base, class F>
void each_lane(F f) {
  f(typename Base::template WithLanes<1>{});
  f(typename Base::template WithLanes<2>{});
  f(typename Base::template WithLanes<4>{});
  f(typename Base::template WithLanes<8>{});
  f(typename Base::template WithLanes<16>{});
}

// The latency of a frame less its loops: load tail, unload, the tilt's
// first-pass clocks and the last pass's drain (hls/cycles.hpp frame()).
double fixed_latency(const CycleModel& m) { return double(m.latency(1) - m.iteration()); }

// The largest loop cap (max_iter) at which a frame that runs to the cap
// still ends within `seconds` of its last input word: the cap that makes
// the latency a guarantee rather than a mean. `fixed` is the latency at 0
// loops, `loop` the clocks of one loop.
std::int64_t loops_within(double fixed, double loop, double seconds) {
  const double budget = seconds * CycleModel::kClockHz - fixed;
  return budget < 0 ? 0 : static_cast<std::int64_t>(budget / loop);
}

// tilt: the frames start from the tilt (its load clocks and the first
// pass's rotator counted, hls/cycles.hpp).
template <class P>
void print_lane(const Row (&rows)[3], bool tilt) {
  const CycleModel m = CycleModel::of<P>(4).with_tilt(tilt);
  std::printf("| %d | %lld | %lld | %.0f | %.4f |", P::kLanes, static_cast<long long>(m.pass()),
              static_cast<long long>(m.iteration()), m.bound(), m.ratio_to_bound());
  for (const Row& r : rows) {
    const double latency = fixed_latency(m) + r.loops * double(m.iteration());
    const double frame = latency + double(m.planes * m.samples());
    std::printf(" %.3f | %.0f |", 1e6 * latency / CycleModel::kClockHz, CycleModel::kClockHz / frame);
  }
  std::printf(" %lld |\n", static_cast<long long>(loops_within(fixed_latency(m), double(m.iteration()), 1e-3)));
}

template <class Base>
void table(const char* title, const Row (&rows)[3], bool tilt) {
  std::printf("\n%s\n\n| L | pass clocks | loop clocks | bound | ratio |", title);
  for (const Row& r : rows) std::printf(" %s: latency (us) | %s: frames/s |", r.name, r.name);
  std::printf(" loop cap within 1 ms |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  each_lane<Base>([&](auto p) { print_lane<decltype(p)>(rows, tilt); });
}

// One pass of S samples a lane and fill-and-flush depth d; a loop of
// 2 (P + 1) passes against the bound 2 (P + 1) S:
//   as built     every pass a barrier:        2 (P + 1) (S + d)
//   alternated   P + 1 barriers (row, column, column, row, ...):
//                                             2 (P + 1) S + (P + 1) d
//   interleaved  frames A and B take turns, B's pass streams in while A's
//                flushes: A's next pass waits for its own barrier (S + d)
//                and for B's samples (2 S), so a pass of each every
//                max(2 S, S + d) clocks; per frame a loop of
//                2 (P + 1) max(2 S, S + d), two frames in flight (both
//                taken to need the same loops, the loads and unloads hidden).
template <class P>
void print_target(double loops) {
  const CycleModel m = CycleModel::of<P>(4);
  const std::int64_t s = m.samples(), d = m.pass() - s, passes = 2 * (m.planes + 1);
  const double bound = m.bound();
  const double alternated = double(passes * s + (passes / 2) * d);
  const double pair = double(2 * s > s + d ? 2 * s : s + d);  // clocks of one pass of A and one of B
  const double interleaved_loop = double(passes) * pair;      // one frame's loop, the other's in between
  const double one_latency = double(m.latency(0)) + loops * double(m.iteration());
  const double two_latency = double(m.latency(0)) + loops * interleaved_loop;
  // Frames a second: one frame's time as built; two frames' per interleaved frame time.
  const double one_rate = CycleModel::kClockHz / (double(m.frame(0)) + loops * double(m.iteration()));
  const double two_rate = 2.0 * CycleModel::kClockHz / (double(m.frame(0)) + loops * interleaved_loop);
  std::printf("| %d | %lld | %lld | %.1f | %.4f | %.1f | %.4f | %.4f | %.0f | %.1f | %.1f | %.0f | %.0f |\n",
              P::kLanes, static_cast<long long>(s), static_cast<long long>(d), 0.03 * double(s), m.ratio_to_bound(),
              0.06 * double(s), alternated / bound, interleaved_loop / 2.0 / bound, interleaved_loop,
              1e6 * one_latency / CycleModel::kClockHz, 1e6 * two_latency / CycleModel::kClockHz, one_rate, two_rate);
}

template <class Base>
void target_table(double loops) {
  std::printf("\nThe 1.03 target (DefaultParams<128>, P 4): d allowed = 0.03 S with a barrier every pass, "
              "0.06 S with one a plane; latency at %.2f loops\n\n",
              loops);
  std::printf("| L | S = N^2/L | d | d allowed | ratio as built | d allowed, alternated | ratio alternated | "
              "ratio two frames interleaved (throughput) | loop clocks of a frame, interleaved | "
              "latency as built (us) | latency interleaved (us) | frames/s as built | frames/s interleaved |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  each_lane<Base>([&](auto p) { print_target<decltype(p)>(loops); });
}

// Passes overlapped (Params::kOverlapPasses, built in the C model: hls/
// pass.hpp; docs/architecture.md section 8): the next pass starts reading
// G = max(d - 2 (N - 1) + 2 (L - 1), N / 2) tokens after this one's last
// pixel instead of d, as soon as every word it reads has been written. The
// figures are the cycle model's with the gap (hls/cycles.hpp), which
// tests/hls/test_hls_overlap_frames.cpp asserts equal to the clocks the C
// model counts, with the same bits as back to back. The RTL does not have
// it yet.
template <class P>
void print_overlap(const Row (&rows)[3], bool tilt) {
  const CycleModel m = CycleModel::of<typename P::template WithOverlap<true>>(4).with_tilt(tilt);
  const CycleModel built = CycleModel::of<P>(4).with_tilt(tilt);
  const double fixed = fixed_latency(m);
  std::printf("| %d | %lld | %lld | %lld | %.1f | %.4f | %.4f | %lld |", P::kLanes, static_cast<long long>(m.samples()),
              static_cast<long long>(m.fill()), static_cast<long long>(m.gap()), 0.03 * double(m.samples()),
              m.ratio_to_bound(), built.ratio_to_bound(), static_cast<long long>(m.iteration()));
  for (const Row& r : rows) {
    const double latency = fixed + r.loops * double(m.iteration());
    const double frame = latency + double(m.planes * m.samples());
    std::printf(" %.1f | %.0f |", 1e6 * latency / CycleModel::kClockHz, CycleModel::kClockHz / frame);
  }
  std::printf(" %lld |\n", static_cast<long long>(loops_within(fixed, double(m.iteration()), 1e-3)));
}

template <class Base>
void overlap_table(const char* title, const Row (&rows)[3], bool tilt) {
  std::printf("\n%s passes overlapped (the C model's schedule with Params::kOverlapPasses)\n\n", title);
  std::printf("| L | S | d | G | G allowed for 1.03 | ratio overlapped | ratio back to back | loop clocks |");
  for (const Row& r : rows) std::printf(" latency %s (us) | frames/s %s |", r.name, r.name);
  std::printf(" loop cap within 1 ms |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  each_lane<Base>([&](auto p) { print_overlap<decltype(p)>(rows, tilt); });
}

double arg(int argc, char** argv, int i, double fallback) {
  if (argc <= i) return fallback;
  char* end = nullptr;
  const double v = std::strtod(argv[i], &end);
  if (end == argv[i] || *end != '\0' || !(v > 0.0 && v <= 255.0)) {
    std::fprintf(stderr, "bench_hls_lanes: loops '%s': allowed a number in (0, 255]\n", argv[i]);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 1 && argc != 5) {
    std::fprintf(stderr, "usage: bench_hls_lanes [plain_default plain_paper variant_default variant_paper]\n");
    return 2;
  }
  // Defaults: the fixed engine's mean loops of docs/results.md (100 screens
  // from seed 501, K = 4): the plain loop in the paper's order 0123 at
  // tol 1 nm ("The plane order on both engines"), and the default method
  // (3210, pupamp, relax 1.2, the escape relaxation, the tilt start) at its
  // tol 6 nm on the design's planes ("The tilt start in the C model and the
  // RTL": default 49.8 / 17.6 km, the paper's 180 / 47 km).
  // The third column is the loop cap (20, the default max_iter): the
  // latency of a frame that does not converge, the worst case.
  const Row plain[3] = {{"default", arg(argc, argv, 1, 14.22)}, {"paper", arg(argc, argv, 2, 9.90)}, {"20 loops", 20}};
  const Row variant[3] = {
      {"default", arg(argc, argv, 3, 6.21)}, {"paper", arg(argc, argv, 4, 3.90)}, {"20 loops", 20}};
  std::printf("N 128, P 4, %.0f MHz; loops: plain %.2f (default) / %.2f (paper's planes), "
              "variant units %.2f / %.2f\n",
              CycleModel::kClockHz / 1e6, plain[0].loops, plain[1].loops, variant[0].loops, variant[1].loops);
  table<nlcwfs::hls::DefaultParams<128>>("Plain kernel (DefaultParams<128>), GS order 0123, tol 1 nm:", plain, false);
  table<nlcwfs::hls::VariantParams<128>>("With the GS variant units (VariantParams<128>), the default method (3210, pupamp, relax 1.2, escape, tilt start), tol 6 nm:",
                                         variant, true);
  target_table<nlcwfs::hls::DefaultParams<128>>(plain[0].loops);
  overlap_table<nlcwfs::hls::DefaultParams<128>>("Plain kernel (DefaultParams<128>),", plain, false);
  overlap_table<nlcwfs::hls::VariantParams<128>>("With the GS variant units (VariantParams<128>), the default method,",
                                                 variant, true);
  return 0;
}
