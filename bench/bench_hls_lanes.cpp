// The lanes table of docs/results.md ("Lanes"): for L = 1, 2, 4, 8, 16 at
// N = 128, P = 4, the clocks of a pass and of a loop, the ratio to the bound
// 2(P+1)N^2/L, and the frame latency (last input word to last phase word)
// and throughput at 250 MHz for a frame of the given mean loop count, and
// at the 20-loop cap. Every
// figure comes from the cycle model (hls/cycles.hpp), which tests/hls
// asserts equal to the C model's counted clocks at every L. A mean over
// frames of a clock count linear in the loops is the count at the mean loops.
//   bench_hls_lanes [loops_plain_default loops_plain_paper loops_variant_default loops_variant_paper]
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

template <class P>
void print_lane(const Row (&rows)[3]) {
  const CycleModel m = CycleModel::of<P>(4);
  std::printf("| %d | %lld | %lld | %.0f | %.4f |", P::kLanes, static_cast<long long>(m.pass()),
              static_cast<long long>(m.iteration()), m.bound(), m.ratio_to_bound());
  for (const Row& r : rows) {
    const double latency = double(m.latency(0)) + r.loops * double(m.iteration());
    const double frame = double(m.frame(0)) + r.loops * double(m.iteration());
    std::printf(" %.3f | %.0f |", 1e6 * latency / CycleModel::kClockHz, CycleModel::kClockHz / frame);
  }
  std::printf("\n");
}

template <class Base>
void table(const char* title, const Row (&rows)[3]) {
  std::printf("\n%s\n\n| L | pass clocks | loop clocks | bound | ratio |", title);
  for (const Row& r : rows) std::printf(" %s: latency (us) | %s: frames/s |", r.name, r.name);
  std::printf("\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  print_lane<typename Base::template WithLanes<1>>(rows);
  print_lane<typename Base::template WithLanes<2>>(rows);
  print_lane<typename Base::template WithLanes<4>>(rows);
  print_lane<typename Base::template WithLanes<8>>(rows);
  print_lane<typename Base::template WithLanes<16>>(rows);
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
  // Defaults: the fixed engine's mean loops of docs/results.md, "The plane
  // order on both engines" and "The kernel's GS variants on both engines"
  // (100 screens, K = 4): plain 0123, and 3210,pupamp,relax=1.3.
  // The third column is the loop cap (20, the default max_iter): the
  // latency of a frame that does not converge, the worst case.
  const Row plain[3] = {{"default", arg(argc, argv, 1, 14.22)}, {"paper", arg(argc, argv, 2, 9.90)}, {"20 loops", 20}};
  const Row variant[3] = {
      {"default", arg(argc, argv, 3, 9.12)}, {"paper", arg(argc, argv, 4, 6.91)}, {"20 loops", 20}};
  std::printf("N 128, P 4, %.0f MHz; loops: plain %.2f (default) / %.2f (paper's planes), "
              "variant units %.2f / %.2f\n",
              CycleModel::kClockHz / 1e6, plain[0].loops, plain[1].loops, variant[0].loops, variant[1].loops);
  table<nlcwfs::hls::DefaultParams<128>>("Plain kernel (DefaultParams<128>), GS order 0123:", plain);
  table<nlcwfs::hls::VariantParams<128>>("With the GS variant units (VariantParams<128>), 3210,pupamp,relax=1.3:",
                                         variant);
  return 0;
}
