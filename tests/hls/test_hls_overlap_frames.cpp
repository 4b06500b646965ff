// Overlapped passes (Params::kOverlapPasses; hls/pass.hpp, docs/
// architecture.md section 8): whole frames with the next pass started once
// what it reads is written, against the same frames back to back. Every
// output bit (phase, metrics, status word, saturation count, final frame
// buffer) is the same, and the clocks are the cycle model's with the gap G
// (hls/cycles.hpp): the first pass takes S + d, every other S + G, the
// frame d - G more than its loops (the pass begun after the last is
// dropped). The engine's own read-after-write check (host) would throw if
// G were too short for any pixel.
#include "lanes_test_util.hpp"

namespace nlcwfs {
namespace hls {
namespace {

constexpr int kIters = 3;

template <class P>
void expect_overlap_clocks(const KernelResult& r, const CycleModel& m, int iters) {
  ASSERT_TRUE(m.overlap);
  EXPECT_EQ(r.cycles.load, m.load()) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.unload, m.unload()) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.pass_min, m.pass_in_frame()) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.pass_min, PassEngine<P>::kFramePassClocks) << "L = " << P::kLanes;  // LOOP_TRIPCOUNT min
  EXPECT_EQ(r.cycles.pass_max, m.pass() + m.first_pass_extra()) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.passes, iters * m.iteration() + m.fill() - m.gap() + m.first_pass_extra())
      << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.total(), m.frame(iters)) << "L = " << P::kLanes;
}

// The same frame back to back and overlapped at L lanes.
template <class P1, int L>
void expect_overlap_matches(double d_r0, std::uint64_t seed, int iters, bool variants_on, double gain_scale = 1.0) {
  using PB = typename P1::template WithLanes<L>;
  using PO = typename PB::template WithOverlap<true>;
  const KernelResult back = test::run_lanes_case<PB>(d_r0, seed, iters, variants_on, gain_scale);
  const KernelResult over = test::run_lanes_case<PO>(d_r0, seed, iters, variants_on, gain_scale);
  test::expect_same_bits(over, back, L);
  expect_overlap_clocks<PO>(over, CycleModel::of<PO>(4), iters);
  EXPECT_LT(over.cycles.total(), back.cycles.total());
  std::printf("N %d L %2d variants %d: frame %lld clocks overlapped, %lld back to back; saturations %u\n", P1::N,
              L, int(variants_on), static_cast<long long>(over.cycles.total()),
              static_cast<long long>(back.cycles.total()), over.status.saturations);
}

// L = 1 on the plain kernel; L = 4 on the variant kernel, with the units
// off (the plain loop) and on. (Fewer kernel instances keep CI's build in
// its budget; tests/hls/test_hls_lanes_* show the two kernels agree at
// every L.)
TEST(HlsOverlapFrames, BitIdenticalToBackToBackAtN32) {
  expect_overlap_matches<DefaultParams<32>, 1>(4.0, 1, kIters, false);
  expect_overlap_matches<VariantParams<32>, 4>(4.0, 2, kIters, false);
  expect_overlap_matches<VariantParams<32>, 4>(4.0, 1, kIters, true);
}

// An overdriven detector saturates in every pass: the events of each pass
// are counted once, and none of the pass dropped at the frame's end.
TEST(HlsOverlapFrames, SaturationCountIsTheBackToBackCount) {
  using P = VariantParams<32>::WithLanes<4>;
  const KernelResult back = test::run_lanes_case<P>(4.0, 1, kIters, false, 64.0);
  ASSERT_GT(back.status.saturations, 0u);
  expect_overlap_matches<VariantParams<32>, 4>(4.0, 1, kIters, false, 64.0);
}

// The frame of `words` on the case's intensities, back to back and
// overlapped at PB's lanes: the same bits, the model's clocks. Returns the
// overlapped run.
template <class PB>
KernelResult expect_frame_matches(const test::Case& c, const TableWords& words) {
  using PO = typename PB::template WithOverlap<true>;
  const std::vector<std::uint16_t> det =
      to_detector_words(c.setup, c.truth.intensities, auto_gain(c.setup, c.truth.intensities), nullptr);
  KernelRun run;
  run.tables = &words;
  run.words = &det;
  const KernelResult back = run_kernel<PB>(run);
  const KernelResult over = run_kernel<PO>(run);
  test::expect_same_bits(over, back, PB::kLanes);
  expect_overlap_clocks<PO>(over, over.model, over.status.iterations);
  return over;
}

// A frame that converges before max_iter: the pass begun after its last
// loop is dropped (no write, no saturation event, no metric).
TEST(HlsOverlapFrames, AFrameThatStopsEarlyDropsThePassInFlight) {
  const test::Case c = test::make_case(4.0, 1, 3);
  const TableWords words = host_tables(c.setup, GsConfig(), FixedWidths());
  const KernelResult r = expect_frame_matches<VariantParams<32>::WithLanes<4>>(c, words);
  EXPECT_TRUE(r.status.converged);
  EXPECT_LT(int(r.status.iterations), int(words.config.max_iter));
}

// The tilt start: the first pass reads through the rotator, and the second
// starts G after the rotator has drained.
TEST(HlsOverlapFrames, TheTiltStartsRotatorPassIsFollowedAfterItDrains) {
  const test::Case c = test::make_case(4.0, 4, 2);
  GsConfig gs;
  gs.start = GsStart::centroid_tilt;
  const KernelResult r =
      expect_frame_matches<VariantParams<32>::WithLanes<4>>(c, host_tables(c.setup, gs, FixedWidths()));
  EXPECT_TRUE(r.model.tilt);
}

// One frame of 2 loops of the design's sensor at D/r0 = d_r0 (grid n).
template <class PB>
void expect_design_frame_matches(double d_r0, int n) {
  const test::Case c = test::make_case(d_r0, 4, 1);
  ASSERT_EQ(c.setup.grid.n, n);
  TableSpec spec = table_spec(c.setup, GsConfig(), FixedWidths());
  spec.tol_m = 0.0;
  spec.max_iter = 2;
  EXPECT_EQ(expect_frame_matches<PB>(c, generate_tables(spec)).status.iterations, 2u);
}

// The design's N = 128: the kernel that runs the default method at L = 4,
// and the plain kernel at L = 16 (the 1 ms case).
TEST(HlsOverlapFrames, BitIdenticalAtN128) {
  expect_design_frame_matches<VariantParams<128>::WithLanes<4>>(8.0, 128);
  expect_design_frame_matches<DefaultParams<128>::WithLanes<16>>(8.0, 128);
}

// At N = 256 the corner turn would allow G = d - 2 (N - 1) + 2 (L - 1) =
// 93 .. 123, but a stage's restart needs its longest delay line (N / 2 =
// 128) empty: G = 128 at every L.
TEST(HlsOverlapFrames, AtN256TheGapIsTheLongestDelayLine) {
  using P = DefaultParams<256>::WithOverlap<true>;
  EXPECT_EQ(CycleModel::of<P>(4).gap(), 128);
  EXPECT_EQ(CycleModel::of<P::WithLanes<16>>(4).gap(), 128);
  EXPECT_LT(CycleModel::of<P::WithLanes<16>>(4).fill() - 2 * 255 + 2 * 15, 128);
  expect_design_frame_matches<DefaultParams<256>::WithLanes<16>>(12.0, 256);
}

// The cycle target of issue 11 (docs/results.md, "Lanes"): cycles per loop
// <= 1.03 x the bound 2 (P + 1) N^2 / L, at N = 128 and P = 4, is met
// overlapped up to L = 4 and missed beyond, where the pipe's registers and
// the lanes' skew exceed 3% of a pass (docs/architecture.md section 8).
TEST(HlsOverlapFrames, CyclesPerLoopAgainstTheBoundAtN128) {
  using P = DefaultParams<128>::WithOverlap<true>;
  const double want[] = {1.0052, 1.0106, 1.0222, 1.0483, 1.1123};
  const CycleModel m[] = {CycleModel::of<P>(4), CycleModel::of<P::WithLanes<2>>(4),
                          CycleModel::of<P::WithLanes<4>>(4), CycleModel::of<P::WithLanes<8>>(4),
                          CycleModel::of<P::WithLanes<16>>(4)};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(m[i].ratio_to_bound(), want[i], 5e-5) << "L = " << m[i].lanes;
    EXPECT_EQ(m[i].ratio_to_bound() <= 1.03, m[i].lanes <= 4) << "L = " << m[i].lanes;
  }
  EXPECT_EQ(m[4].gap(), 115);  // d 339 - 2 (N - 1) + 2 (L - 1)
  EXPECT_EQ(m[0].gap(), 85);
}

}  // namespace
}  // namespace hls
}  // namespace nlcwfs
