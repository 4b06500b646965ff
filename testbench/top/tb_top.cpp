// The RTL loop (rtl/nlcwfs_top.sv at N = 32) against the C model
// (hls::reconstruct), frame by frame: every phase word, every metric word, the
// iteration count and the status word equal; random TVALID / TREADY stalls
// change none of them; bad input ends a frame with a defined status instead
// of a hang (a short plane, a long plane, start while busy, a bad
// configuration); back-to-back frames start clean. The first difference is
// printed with its index, both values and the run's inputs. The 4-lane top
// (Vtop32l4) gives the one-lane C model's bits, with and without stalls, and
// ends a short and a long plane and back-to-back frames as one lane does.
#include <gtest/gtest.h>

#include <cstdio>

#include "cosim.hpp"
#include "hls/params.hpp"
#include "top/top_case.hpp"

namespace nlcwfs {
namespace cosim {
namespace {

using test::TopCase;
using test::top_case;

// The status word of a frame that stopped on an error: only its error bit.
std::uint64_t error_status(bool short_plane, bool long_plane, bool bad_config) {
  hls::Status s;
  s.short_plane = short_plane;
  s.long_plane = long_plane;
  s.bad_config = bad_config;
  return s.pack();
}

void expect_bit_exact(const TopCase& c, const RtlOptions& opt, const char* what) {
  const ModelResult m = run_c_model(c.tables, c.words, opt.variant_units);
  const RtlResult r = run_rtl(c.tables, c.words, opt);
  const Comparison cmp = compare(m, r);
  const hls::Status s = hls::Status::unpack(m.status);
  std::printf("%s: %d loops, converged %d, %u saturations, %zu phase words, stalls in %.2f out %.2f: %s\n", what,
              s.iterations, int(s.converged), s.saturations, r.phase.size(), opt.stall_in, opt.stall_out,
              cmp.bit_exact ? "bit-exact" : cmp.first_difference.c_str());
  EXPECT_TRUE(cmp.bit_exact) << what << ": " << cmp.first_difference;
  EXPECT_EQ(r.phase.size(), std::size_t(c.tables.n) * c.tables.n);
  EXPECT_GT(s.iterations, 0);
}

TEST(RtlTop, BitExactOnScreens) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const TopCase c = top_case(4.0, seed == 2 ? 1 : 4, seed);
    expect_bit_exact(c, RtlOptions(), ("screen seed " + std::to_string(seed)).c_str());
  }
}

// The top with the GS variant units (Vtop32v) against hls::VariantParams:
// the pupil-amplitude reset with relaxation 1.3 (the issue-9 pair), each
// alone, an under-relaxation, both off; with stalls on one of them.
TEST(RtlTop, BitExactWithGsVariants) {
  struct V {
    bool pupamp;
    double relax;
  };
  const V vs[] = {{true, 1.3}, {true, 1.0}, {false, 1.3}, {false, 0.7}, {false, 1.0}};
  std::uint64_t seed = 21;
  RtlOptions opt;
  opt.variant_units = true;
  for (const V& v : vs) {
    const TopCase c = top_case(4.0, seed % 2 ? 1 : 4, seed, 20, 1e-9, v.pupamp, v.relax);
    expect_bit_exact(c, opt, ("pupamp " + std::to_string(int(v.pupamp)) + ", relax " + std::to_string(v.relax) +
                              ", seed " + std::to_string(seed))
                                 .c_str());
    ++seed;
  }
  opt.stall_in = 0.3;
  opt.stall_out = 0.4;
  opt.seed = 12;
  expect_bit_exact(top_case(4.0, 4, 26, 6, 1e-9, true, 1.3), opt, "pupamp, relax 1.3, random stalls");
}

// Without the units a frame that asks for a variant is a bad configuration,
// in the RTL as in the C model (KernelConfig::check).
TEST(RtlTop, VariantsWithoutTheUnitsAreABadConfiguration) {
  for (int k = 0; k < 2; ++k) {
    const TopCase c = top_case(4.0, 1, 27, 20, 1e-9, k == 0, k == 0 ? 1.0 : 1.3);
    RtlFrame f;
    f.words = c.words;
    f.budget = 1000;
    const RtlResult r = run_rtl(c.tables, f);
    ASSERT_FALSE(r.hung);
    EXPECT_EQ(r.status, error_status(false, false, true)) << (k == 0 ? "pupamp" : "relax 1.3");
    EXPECT_EQ(c.tables.config.check_for<hls::DefaultParams<32>>(), hls::ConfigRule::no_variant_units);
    EXPECT_EQ(c.tables.config.check_for<hls::VariantParams<32>>(), hls::ConfigRule::ok);
    EXPECT_EQ(r.words_taken, 0u);
  }
}

TEST(RtlTop, StallsChangeOnlyTheTiming) {
  const TopCase c = top_case(4.0, 4, 5, 6);
  RtlOptions opt;
  opt.stall_in = 0.3;
  opt.stall_out = 0.4;
  opt.seed = 11;
  expect_bit_exact(c, opt, "random stalls (seed 5)");
  opt.stall_in = 0.9;
  opt.stall_out = 0.0;
  opt.seed = 12;
  expect_bit_exact(c, opt, "90% input gaps");
}

TEST(RtlTop, StopsAtMaxIterationsWithZeroTolerance) {
  const TopCase c = top_case(4.0, 1, 7, 3, 0.0);
  expect_bit_exact(c, RtlOptions(), "tol 0, 3 loops");
}

TEST(RtlTop, ShortPlaneEndsTheFrameWithItsStatusBit) {
  const TopCase c = top_case(4.0, 1, 8);
  RtlFrame f;
  f.words = c.words;
  f.last.assign(f.words.size(), false);
  const std::size_t plane = std::size_t(c.tables.n) * c.tables.n;
  f.last[plane - 1] = true;    // plane 1 is whole
  f.last[plane + 100] = true;  // plane 2 ends 100 words in
  f.words.resize(plane + 101);
  f.last.resize(plane + 101);
  const RtlResult r = run_rtl(c.tables, f);
  ASSERT_FALSE(r.hung) << "a short plane must not hang the RTL";
  EXPECT_EQ(r.status, error_status(true, false, false));
  EXPECT_TRUE(r.phase.empty());
  EXPECT_EQ(r.words_taken, plane + 101);
}

TEST(RtlTop, LongPlaneIsDrainedToItsTlast) {
  const TopCase c = top_case(4.0, 1, 9);
  const std::size_t plane = std::size_t(c.tables.n) * c.tables.n;
  RtlFrame f;
  f.words = c.words;
  f.words.insert(f.words.begin() + static_cast<long>(plane), 5, 123);  // plane 1 is 5 words long
  f.last.assign(f.words.size(), false);
  f.last[plane + 4] = true;
  const RtlResult r = run_rtl(c.tables, f);
  ASSERT_FALSE(r.hung) << "a long plane must not hang the RTL";
  EXPECT_EQ(r.status, error_status(false, true, false));
  EXPECT_TRUE(r.phase.empty());
  EXPECT_EQ(r.words_taken, plane + 5) << "drained up to the TLAST, not beyond";
}

TEST(RtlTop, StartWhileBusyIsIgnoredAndReported) {
  const TopCase c = top_case(4.0, 1, 10);
  RtlFrame f;
  f.words = c.words;
  f.start_while_busy = true;
  const ModelResult m = run_c_model(c.tables, c.words);
  const RtlResult r = run_rtl(c.tables, f);
  ASSERT_FALSE(r.hung);
  hls::Status want = hls::Status::unpack(m.status);
  want.start_while_busy = true;
  EXPECT_EQ(r.status, want.pack()) << "same frame, plus the start-while-busy bit";
  EXPECT_EQ(r.phase, m.phase);
}

TEST(RtlTop, BadConfigurationStartsNoFrame) {
  TopCase c = top_case(4.0, 1, 11);
  c.tables.config.crop_hi = c.tables.n + 1;
  RtlFrame f;
  f.words = c.words;
  f.budget = 1000;
  const RtlResult r = run_rtl(c.tables, f);
  ASSERT_FALSE(r.hung);
  EXPECT_EQ(r.status, error_status(false, false, true));
  EXPECT_EQ(r.words_taken, 0u);
  EXPECT_TRUE(r.phase.empty());
  // A relax word outside 1..2^17-1, as the C model's check.
  for (std::uint32_t bad : {0u, 1u << 17}) {
    TopCase d = top_case(4.0, 1, 11);
    d.tables.config.relax = bad;
    const RtlResult rr = run_rtl(d.tables, f);
    ASSERT_FALSE(rr.hung);
    EXPECT_EQ(rr.status, error_status(false, false, true)) << "relax word " << bad;
    EXPECT_EQ(d.tables.config.check_for<hls::DefaultParams<32>>(), hls::ConfigRule::relax) << "relax word " << bad;
  }
}

// Frames back to back through one RTL instance: a frame that stopped on a
// short plane, then two good frames of different screens; each good one is
// bit-exact with the C model, so nothing of the frame before leaks in.
TEST(RtlTop, BackToBackFramesStartClean) {
  const TopCase a = top_case(4.0, 1, 12), b = top_case(4.0, 4, 13);
  ASSERT_EQ(a.tables.config.crop_lo, b.tables.config.crop_lo);
  RtlFrame bad;
  bad.words.assign(a.words.begin(), a.words.begin() + 50);
  bad.last.assign(50, false);
  bad.last[49] = true;
  RtlFrame fa, fb;
  fa.words = a.words;
  fb.words = b.words;
  // The tables (transfer, pupil) are the same for both screens: same sensor.
  const std::vector<RtlResult> r = run_rtl_frames(a.tables, {bad, fa, fb});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].status, error_status(true, false, false));
  const Comparison ca = compare(run_c_model(a.tables, a.words), r[1]);
  const Comparison cb = compare(run_c_model(b.tables, b.words), r[2]);
  EXPECT_TRUE(ca.bit_exact) << "second frame: " << ca.first_difference;
  EXPECT_TRUE(cb.bit_exact) << "third frame: " << cb.first_difference;
}

// Four lanes: the same bits as the one-lane C model (lanes change timing,
// never values), 4 words a beat in and out.
TEST(RtlTop, FourLanesAreBitExactWithOneLane) {
  RtlOptions opt;
  opt.lanes = 4;
  for (std::uint64_t seed : {1, 2}) {
    const TopCase c = top_case(4.0, seed == 2 ? 1 : 4, seed);
    expect_bit_exact(c, opt, ("4 lanes, screen seed " + std::to_string(seed)).c_str());
  }
  opt.stall_in = 0.3;
  opt.stall_out = 0.4;
  opt.seed = 5;
  expect_bit_exact(top_case(4.0, 1, 5, 6), opt, "4 lanes, random stalls (seed 5)");
}

// Four lanes with the GS variant units (Vtop32l4v): the one-lane
// hls::VariantParams bits, with the units on (pupil-amplitude reset, relax
// 1.3) and off.
TEST(RtlTop, FourLanesWithGsVariantsAreBitExactWithOneLane) {
  RtlOptions opt;
  opt.lanes = 4;
  opt.variant_units = true;
  expect_bit_exact(top_case(4.0, 1, 21, 20, 1e-9, true, 1.3), opt, "4 lanes, pupamp, relax 1.3, seed 21");
  expect_bit_exact(top_case(4.0, 4, 22, 20, 1e-9, false, 1.0), opt, "4 lanes, variant units off, seed 22");
}

// Four lanes: a short plane (TLAST on a beat before the plane's last), a long
// plane drained to its TLAST, then a good frame bit-exact: nothing leaks.
TEST(RtlTop, FourLanesEndFramingErrorsAndStartClean) {
  const TopCase a = top_case(4.0, 1, 12);
  const std::size_t plane = std::size_t(a.tables.n) * a.tables.n;
  RtlFrame shrt, lng, good;
  shrt.words.assign(a.words.begin(), a.words.begin() + static_cast<long>(plane + 100));
  shrt.last.assign(shrt.words.size(), false);
  shrt.last[plane - 1] = true;
  shrt.last[plane + 99] = true;  // plane 2 ends 100 words (25 beats) in
  lng.words = a.words;
  lng.words.insert(lng.words.begin() + static_cast<long>(plane), 8, 123);  // plane 1 is 2 beats long
  lng.last.assign(lng.words.size(), false);
  lng.last[plane + 7] = true;
  good.words = a.words;
  RtlOptions opt;
  opt.lanes = 4;
  const std::vector<RtlResult> r = run_rtl_frames(a.tables, {shrt, lng, good}, opt);
  ASSERT_EQ(r.size(), 3u);
  ASSERT_FALSE(r[0].hung || r[1].hung);
  EXPECT_EQ(r[0].status, error_status(true, false, false));
  EXPECT_EQ(r[0].words_taken, plane + 100);
  EXPECT_EQ(r[1].status, error_status(false, true, false));
  EXPECT_EQ(r[1].words_taken, plane + 8) << "drained up to the TLAST, not beyond";
  EXPECT_TRUE(r[0].phase.empty() && r[1].phase.empty());
  const Comparison cg = compare(run_c_model(a.tables, a.words), r[2]);
  EXPECT_TRUE(cg.bit_exact) << "the good frame after the errors: " << cg.first_difference;
}

}  // namespace
}  // namespace cosim
}  // namespace nlcwfs
