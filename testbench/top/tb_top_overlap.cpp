// The overlapped tops (rtl/nlcwfs_top.sv with OverlapPasses: Vtop32vo, one
// lane, and Vtop32l4vo, four; both with the GS variant units) against the C
// model with the passes overlapped (hls::VariantParams<32>[::WithLanes<4>]
// ::WithOverlap<true>), which gives the back-to-back bits
// (tests/hls/test_hls_overlap_frames.cpp): every phase word, metric and
// status word equal, and every cycle count the cycle model's
// (hls/cycles.hpp, CycleModel::gap()). The cases: the default method (the
// tilt start's rotator pass first, then the passes G + its latency after it),
// a frame that stops early (the pass begun after its last loop is dropped,
// its saturation events with it), an overdriven detector (events in every
// pass), a plain configuration, random stalls, and frames back to back.
#include <gtest/gtest.h>

#include <cstdio>

#include "cosim.hpp"
#include "hls/cycles.hpp"
#include "hls/params.hpp"
#include "top/top_case.hpp"

namespace nlcwfs {
namespace cosim {
namespace {

using test::TopCase;

RtlOptions overlapped(int lanes) {
  RtlOptions opt;
  opt.overlap = true;
  opt.variant_units = true;
  opt.lanes = lanes;
  return opt;
}

hls::Status expect_bit_exact(const TopCase& c, const RtlOptions& opt, const std::string& what) {
  const ModelResult m = run_c_model(c.tables, c.words, true, opt.lanes, true);
  const RtlResult r = run_rtl(c.tables, c.words, opt);
  const Comparison cmp = compare(m, r);
  const hls::Status s = hls::Status::unpack(m.status);
  std::printf("%s: %d loops, converged %d, %u saturations, %zu phase words, stalls in %.2f out %.2f: %s\n",
              what.c_str(), s.iterations, int(s.converged), s.saturations, r.phase.size(), opt.stall_in,
              opt.stall_out, cmp.bit_exact ? "bit-exact" : cmp.first_difference.c_str());
  EXPECT_TRUE(cmp.bit_exact) << what << ": " << cmp.first_difference;
  EXPECT_EQ(r.phase.size(), std::size_t(c.tables.n) * c.tables.n);
  if (opt.stall_in == 0.0 && opt.stall_out == 0.0) {
    EXPECT_EQ(r.cycles.frame, m.frame) << what << ": the C model counts the same clocks";
    EXPECT_EQ(r.cycles.frame, m.model_frame) << what << ": the cycle model's frame";
  }
  return s;
}

// Every count of a frame run to its cap, against the model: the first pass
// (the rotator's) from its first read to its last write, S + d + the
// rotator's latency; every other from the last write before it, S + G.
template <class P>
void cycles_equal_the_model(int lanes) {
  const TopCase c = test::default_method_case(1, 4, 0.0);  // 4 loops, tol 0
  ASSERT_TRUE(c.tables.config.tilt_start);
  const RtlResult r = run_rtl(c.tables, c.words, overlapped(lanes));
  ASSERT_FALSE(r.hung);
  const hls::CycleModel m = hls::CycleModel::of<P>(4).with_tilt(true);
  ASSERT_TRUE(m.overlap);
  const ModelResult cm = run_c_model(c.tables, c.words, true, lanes, true);
  const std::uint64_t s = static_cast<std::uint64_t>(m.samples()), g = static_cast<std::uint64_t>(m.gap());
  const std::uint64_t d = static_cast<std::uint64_t>(m.fill());
  EXPECT_EQ(r.cycles.pass_last, s + g);
  EXPECT_EQ(r.cycles.pass_min, s + g);
  EXPECT_EQ(r.cycles.pass_max, s + d + static_cast<std::uint64_t>(m.tilt_latency));
  EXPECT_EQ(r.cycles.iteration_last, static_cast<std::uint64_t>(m.iteration()));
  EXPECT_EQ(r.cycles.passes, 40u);
  EXPECT_EQ(r.cycles.load, static_cast<std::uint64_t>(m.load()));
  EXPECT_EQ(r.cycles.unload, static_cast<std::uint64_t>(m.unload()));
  EXPECT_EQ(r.cycles.frame, static_cast<std::uint64_t>(m.frame(4)));
  EXPECT_EQ(cm.frame, r.cycles.frame) << "the C model counts the same clocks";
  EXPECT_EQ(cm.load, r.cycles.load);
  EXPECT_EQ(cm.unload, r.cycles.unload);
  EXPECT_EQ(r.cycles.start_to_done, r.cycles.frame + 1);
  std::printf("N 32, P 4, %d lane(s), overlapped: d %llu, G %llu, loop %llu cycles, bound %.0f, ratio %.4f "
              "(back to back %.4f); frame %llu at 4 loops\n",
              lanes, static_cast<unsigned long long>(d), static_cast<unsigned long long>(g),
              static_cast<unsigned long long>(r.cycles.iteration_last), m.bound(),
              double(r.cycles.iteration_last) / m.bound(),
              double(hls::CycleModel::of<typename P::template WithOverlap<false>>(4).iteration()) / m.bound(),
              static_cast<unsigned long long>(r.cycles.frame));
}

TEST(RtlOverlapCycles, EqualTheCycleModelAtN32) {
  cycles_equal_the_model<hls::VariantParams<32>::WithOverlap<true>>(1);
}
TEST(RtlOverlapCycles, EqualTheCycleModelAtN32WithFourLanes) {
  cycles_equal_the_model<hls::VariantParams<32>::WithLanes<4>::WithOverlap<true>>(4);
}

// The default method on screens; frames that converge before the cap drop
// the pass begun after their last loop.
TEST(RtlOverlapTop, BitExactWithTheDefaultMethod) {
  int early = 0;
  for (int lanes : {1, 4})
    for (std::uint64_t seed : {1, 2, 3}) {
      const hls::Status s = expect_bit_exact(test::default_method_case(seed), overlapped(lanes),
                                             std::to_string(lanes) + " lane(s), seed " + std::to_string(seed));
      early += s.converged && s.iterations < 20 ? 1 : 0;
    }
  EXPECT_GT(early, 0) << "no frame stopped early: the dropped pass was not exercised";
}

// An overdriven detector (64 times the host's gain): events in every pass.
// Run to the cap, and stopping after 2 loops (tol 1e-7 m), where the pass
// begun after the last loop is dropped with its events: the counts are the
// C model's, which are the back-to-back counts (574 and 54 at 4 lanes).
TEST(RtlOverlapTop, SaturationCountOfAnOverdrivenDetector) {
  for (int lanes : {1, 4})
    for (double tol : {GsConfig::kDefaultTol, 1e-7}) {
      const hls::Status s = expect_bit_exact(test::default_method_case(1, 20, tol, 64.0), overlapped(lanes),
                                             std::to_string(lanes) + " lane(s), overdriven, tol " + std::to_string(tol));
      EXPECT_GT(s.saturations, 0u);
      EXPECT_EQ(s.converged, tol > GsConfig::kDefaultTol) << "the case must stop early exactly with the loose tol";
    }
}

// A plain configuration (the variant units off) on the overlapped tops.
TEST(RtlOverlapTop, BitExactWithThePlainMethod) {
  for (int lanes : {1, 4})
    expect_bit_exact(test::top_case(4.0, 4, 5), overlapped(lanes), std::to_string(lanes) + " lane(s), plain");
}

TEST(RtlOverlapTop, StallsChangeOnlyTheTiming) {
  RtlOptions opt = overlapped(4);
  opt.stall_in = 0.3;
  opt.stall_out = 0.4;
  opt.seed = 7;
  expect_bit_exact(test::default_method_case(6), opt, "4 lanes, random stalls (seed 7)");
}

// Three screens back to back through one instance (one sensor: the tables
// and registers of the first): each frame that stops early drops the pass
// begun after its last loop, and the next frame starts clean.
TEST(RtlOverlapTop, BackToBackFramesStartClean) {
  const TopCase a = test::default_method_case(1), b = test::default_method_case(2), e = test::default_method_case(3);
  for (int lanes : {1, 4}) {
    RtlFrame fa, fb, fe;
    fa.words = a.words;
    fb.words = b.words;
    fe.words = e.words;
    const std::vector<RtlResult> r = run_rtl_frames(a.tables, {fa, fb, fe}, overlapped(lanes));
    ASSERT_EQ(r.size(), 3u);
    int k = 0;
    for (const TopCase* c : {&a, &b, &e}) {
      const ModelResult m = run_c_model(a.tables, c->words, true, lanes, true);
      const Comparison cmp = compare(m, r[k]);
      EXPECT_TRUE(cmp.bit_exact) << lanes << " lane(s), frame " << k + 1 << ": " << cmp.first_difference;
      EXPECT_EQ(r[k].cycles.frame, m.frame) << lanes << " lane(s), frame " << k + 1;
      ++k;
    }
  }
}

}  // namespace
}  // namespace cosim
}  // namespace nlcwfs
