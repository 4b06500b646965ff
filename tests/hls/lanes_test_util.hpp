// Shared by the lanes tests (tests/hls/test_hls_lanes_*.cpp): one frame of
// the kernel at L lanes on a simulated screen, and the checks that it is the
// one-lane frame bit for bit, with the clocks of the cycle model at L.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>

#include "hls/cycles.hpp"
#include "hls/host/host.hpp"
#include "hls/host/host_run.hpp"
#include "hls/pass.hpp"
#include "hls_test_util.hpp"

namespace nlcwfs {
namespace hls {
namespace test {

// The design sensor at D/r0 = d_r0 (N = 32 at 4, 64 at 6), `iters` loops
// (tol 0 forces them all), with or without the GS variants switched on.
// gain_scale > 1 overdrives the detector (words clamp at 65535, and the
// amplitudes are large enough for the propagated field to saturate): the
// case that tests the per-lane saturation counters' sum.
template <class P>
KernelResult run_lanes_case(double d_r0, std::uint64_t seed, int iters, bool variants_on, double gain_scale = 1.0) {
  const Case c = make_case(d_r0, 1, seed);
  if (c.setup.grid.n != P::N) throw std::logic_error("lanes test: the case has N = " + std::to_string(c.setup.grid.n));
  TableSpec spec = table_spec(c.setup, GsConfig(), FixedWidths());
  spec.tol_m = 0.0;
  spec.max_iter = iters;
  TableWords words = generate_tables(spec);
  words.config.pupil_amplitude = variants_on;
  words.config.relax = variants_on ? KernelConfig::relax_word(1.3) : KernelConfig::kRelaxOne;
  const std::vector<std::uint16_t> det =
      to_detector_words(c.setup, c.truth.intensities, gain_scale * auto_gain(c.setup, c.truth.intensities), nullptr);
  KernelRun run;
  run.tables = &words;
  run.words = &det;
  return run_kernel<P>(run);
}

// Every clock count equals the model's at the instance's L.
template <class P>
void expect_model_clocks(const KernelResult& r, int iters) {
  const CycleModel m = CycleModel::of<P>(4);
  EXPECT_EQ(m.lanes, P::kLanes);
  EXPECT_EQ(r.cycles.load, m.load()) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.unload, m.unload()) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.pass_min, m.pass()) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.pass_max, m.pass()) << "L = " << P::kLanes;
  // The pass loop's LOOP_TRIPCOUNT is the clocks it runs.
  EXPECT_EQ(r.cycles.pass_max, PassEngine<P>::kPassClocks) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.passes, iters * m.iteration()) << "L = " << P::kLanes;
  EXPECT_EQ(r.cycles.total(), m.frame(iters)) << "L = " << P::kLanes;
}

// Every output bit of two frames the same: status word, saturation count,
// phase words, metrics and the final frame buffer.
inline void expect_same_bits(const KernelResult& a, const KernelResult& b, int lanes) {
  EXPECT_EQ(a.status.pack(), b.status.pack()) << "L = " << lanes;
  EXPECT_EQ(a.status.saturations, b.status.saturations) << "L = " << lanes;
  EXPECT_EQ(a.phase, b.phase) << "L = " << lanes;
  EXPECT_EQ(a.metrics, b.metrics) << "L = " << lanes;
  EXPECT_EQ(a.field_re, b.field_re) << "L = " << lanes;
  EXPECT_EQ(a.field_im, b.field_im) << "L = " << lanes;
}

// L lanes against one lane: every output bit the same, clocks as modelled.
template <class P1, int L>
void expect_lanes_match_one_lane(const KernelResult& one, double d_r0, std::uint64_t seed, int iters,
                                 bool variants_on, double gain_scale = 1.0) {
  using PL = typename P1::template WithLanes<L>;
  const KernelResult r = run_lanes_case<PL>(d_r0, seed, iters, variants_on, gain_scale);
  expect_same_bits(r, one, L);
  expect_model_clocks<PL>(r, iters);
  std::printf("N %d L %2d variants %d: frame %lld clocks (one lane %lld), saturations %u\n", P1::N, L,
              int(variants_on), static_cast<long long>(r.cycles.total()),
              static_cast<long long>(one.cycles.total()), r.status.saturations);
}

}  // namespace test
}  // namespace hls
}  // namespace nlcwfs
