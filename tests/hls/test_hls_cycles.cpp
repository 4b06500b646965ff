// The cycle model (hls/cycles.hpp) as exact numbers, and the clocks the C
// model counts while it steps its loops equal to it, phase by phase: every
// pass, the load and the unload (counted clock by clock in hls/pass.hpp and
// hls/reconstruct.hpp, not computed). The numbers are written out by hand
// from the formula, as the RTL's cycle benches assert them:
//   pass = N^2 + 2(N-1) + (2 log2 N + 3) + 3 (multiply) + 2 (log2 N - 2) 3
//          (twiddle multipliers) + 2*16+3 (tail)
//   load = P N^2 + 23 (square root) + 41 (mean) + 18 (a0); unload = N^2 + 1
// With the GS variant units (VariantParams): the tail + 2*3+2 (the relaxed
// amplitude), the load + 18+1 (a0 / K_n). With L lanes the N^2 of the pass,
// the P N^2 of the load and the N^2 of the unload become N^2 / L.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "hls/cycles.hpp"
#include "hls/host/cycle_probe.hpp"
#include "hls/host/host_run.hpp"
#include "hls/pass.hpp"
#include "hls_test_util.hpp"

namespace nlcwfs {
namespace hls {
namespace {

TEST(HlsCycles, ExactFigures) {
  constexpr CycleModel m = CycleModel::of<DefaultParams<128>>(4);
  static_assert(m.pass() == 16384 + 254 + 17 + 3 + 30 + 35, "pass formula");
  EXPECT_EQ(m.pass(), 16723);
  EXPECT_EQ(m.iteration(), 167230);
  EXPECT_EQ(m.bound(), 163840.0);
  EXPECT_EQ(m.load(), 4 * 16384 + 23 + 41 + 18);
  EXPECT_EQ(m.unload(), 16385);
  EXPECT_EQ(m.frame(20), m.load() + 20 * 167230 + 16385);
  EXPECT_EQ(CycleModel::of<DefaultParams<32>>(4).pass(), 1024 + 62 + 13 + 3 + 18 + 35);
  EXPECT_EQ(CycleModel::of<DefaultParams<512>>(3).iteration(), 8 * (262144 + 1022 + 21 + 3 + 42 + 35));
  EXPECT_EQ((CycleModel::of<CordicSweepParams<64, 8>>(2).pass()), 4096 + 126 + 15 + 3 + 24 + 19);
  constexpr CycleModel v = CycleModel::of<VariantParams<128>>(4);
  EXPECT_EQ(v.pass(), 16723 + 8);
  EXPECT_EQ(v.iteration(), 10 * (16723 + 8));
  EXPECT_EQ(v.load(), 4 * 16384 + 23 + 41 + 18 + 19);
  EXPECT_EQ(v.frame(10), v.load() + 10 * 167310 + 16385);
  EXPECT_LE(m.ratio_to_bound(), 1.03);
  EXPECT_EQ(m.latency(20), m.frame(20) - 4 * 16384);
  EXPECT_EQ(m.frames_per_second(20), 250e6 / double(m.frame(20)));
  std::printf("N 128, P 4: pass %lld, iteration %lld cycles, bound %.0f, ratio %.4f\n",
              static_cast<long long>(m.pass()), static_cast<long long>(m.iteration()), m.bound(), m.ratio_to_bound());
}

// L lanes at N = 128, P = 4: the pass's fill and flush (339 clocks) stay,
// the samples divide by L.
TEST(HlsCycles, ExactFiguresWithLanes) {
  constexpr CycleModel m4 = CycleModel::of<DefaultParams<128>::WithLanes<4>>(4);
  static_assert(m4.pass() == 4096 + 339, "pass formula at L = 4");
  EXPECT_EQ(m4.lanes, 4);
  EXPECT_EQ(m4.iteration(), 10 * 4435);
  EXPECT_EQ(m4.bound(), 40960.0);
  EXPECT_EQ(m4.load(), 4 * 4096 + 23 + 41 + 18);
  EXPECT_EQ(m4.unload(), 4097);
  EXPECT_EQ(m4.latency(20), 23 + 41 + 18 + 20 * 44350 + 4097);
  constexpr CycleModel m16 = CycleModel::of<DefaultParams<128>::WithLanes<16>>(4);
  EXPECT_EQ(m16.pass(), 1024 + 339);
  EXPECT_EQ(m16.iteration(), 13630);
  EXPECT_EQ(m16.load(), 4 * 1024 + 82);
  EXPECT_EQ(m16.unload(), 1025);
  EXPECT_EQ(m16.frame(20), 4178 + 20 * 13630 + 1025);
  EXPECT_EQ(m16.latency(20), 82 + 20 * 13630 + 1025);
  EXPECT_DOUBLE_EQ(m16.latency_us(20), (82 + 20 * 13630 + 1025) / 250.0);
  constexpr CycleModel v8 = CycleModel::of<VariantParams<128>::WithLanes<8>>(4);
  EXPECT_EQ(v8.pass(), 2048 + 339 + 8);
  EXPECT_EQ(v8.load(), 4 * 2048 + 23 + 41 + 18 + 19);
  // The target ratio 1.03 is met at L = 1 only (docs/results.md,
  // "Lanes"): printed, not asserted, at L > 1.
  std::printf("N 128, P 4, L 4: ratio %.4f; L 16: ratio %.4f\n", m4.ratio_to_bound(), m16.ratio_to_bound());
}

template <class P>
void pass_matches_model() {
  auto tab = std::make_unique<Tables<P>>();
  tab->config.crop_lo = 0;
  tab->config.crop_hi = P::N;
  auto mem = std::make_unique<Memories<P>>();
  PassEngine<P> engine;
  SaturationCounter sat;
  PassSpec spec;
  spec.mode = TailMode::replace;
  spec.columns = true;
  std::uint64_t metric = 0;
  const long clocks = engine.run(spec, pass_inputs(*tab, 0), *mem, sat, metric);
  EXPECT_EQ(clocks, CycleModel::of<P>(4).pass()) << "N = " << P::N;
}

TEST(HlsCycles, PassEngineEqualsModel) {
  pass_matches_model<DefaultParams<32>>();
  pass_matches_model<DefaultParams<64>>();
  pass_matches_model<DefaultParams<128>>();
  pass_matches_model<DefaultParams<256>>();
  pass_matches_model<DefaultParams<512>>();
  pass_matches_model<CordicSweepParams<64, 8>>();
  pass_matches_model<VariantParams<32>>();
  pass_matches_model<VariantParams<128>>();
  pass_matches_model<DefaultParams<128>::WithLanes<4>>();
  pass_matches_model<DefaultParams<128>::WithLanes<16>>();
  pass_matches_model<VariantParams<32>::WithLanes<8>>();
}

// A whole frame: the probe's load, every pass, the unload, each equal to the
// model, at 3 loops (tol 0 forces them).
template <class P>
void frame_phases_equal_model(bool variants_on) {
  const test::Case c = test::make_case(4.0, 1, 2);
  TableSpec spec = table_spec(c.setup, GsConfig(), FixedWidths());
  spec.tol_m = 0.0;
  spec.max_iter = 3;
  TableWords words = generate_tables(spec);
  words.config.pupil_amplitude = variants_on;
  words.config.relax = variants_on ? KernelConfig::relax_word(1.3) : KernelConfig::kRelaxOne;
  const std::vector<std::uint16_t> det =
      to_detector_words(c.setup, c.truth.intensities, auto_gain(c.setup, c.truth.intensities), nullptr);
  KernelRun run;
  run.tables = &words;
  run.words = &det;
  const KernelResult r = run_kernel<P>(run);
  const CycleModel m = CycleModel::of<P>(4);
  EXPECT_EQ(r.status.iterations, 3);
  EXPECT_EQ(r.cycles.load, m.load());
  EXPECT_EQ(r.cycles.unload, m.unload());
  EXPECT_EQ(r.cycles.pass_min, m.pass());
  EXPECT_EQ(r.cycles.pass_max, m.pass());
  EXPECT_EQ(r.cycles.passes, 3 * m.iteration());
  EXPECT_EQ(r.cycles.total(), m.frame(3));
}

TEST(HlsCycles, FramePhasesEqualModel) { frame_phases_equal_model<DefaultParams<32>>(false); }

// The variant units cost the same clocks whether a frame uses them or not.
TEST(HlsCycles, FramePhasesEqualModelWithVariantUnits) {
  frame_phases_equal_model<VariantParams<32>>(false);
  frame_phases_equal_model<VariantParams<32>>(true);
}

}  // namespace
}  // namespace hls
}  // namespace nlcwfs
