// Cycle counts of the RTL loop (rtl/nlcwfs_top.sv, N = 32; with the GS
// variant units, Vtop32v against hls::VariantParams; with 4 lanes, Vtop32l4
// against hls::DefaultParams<32>::WithLanes<4>) with no stalls,
// against the cycle model (hls/cycles.hpp) and the C model's own count, as
// exact numbers: the load, every pass (min = max = last), the last loop, the
// unload, the frame. Also the ratio to the lower bound 2 (P + 1) N^2 per
// loop, printed.
#include <gtest/gtest.h>

#include <cstdio>

#include "cosim.hpp"
#include "hls/cycles.hpp"
#include "hls/params.hpp"
#include "top/top_case.hpp"

namespace nlcwfs {
namespace cosim {
namespace {

TEST(RtlCycles, EqualTheCycleModelAtN32) {
  using P = hls::DefaultParams<32>;
  const test::TopCase c = test::top_case(4.0, 1, 3, 4, 0.0);  // 4 loops, tol 0
  const RtlResult r = run_rtl(c.tables, c.words);
  ASSERT_FALSE(r.hung);
  const hls::CycleModel m = hls::CycleModel::of<P>(4);
  // The numbers, by hand from the formula (hls/cycles.hpp):
  //   pass = 1024 + 62 + 13 + 3 + 2*3*3 + 35 = 1155; loop = 10 pass = 11550
  //   load = 4*1024 + 23 + 41 + 18 = 4178; unload = 1025
  EXPECT_EQ(m.pass(), 1155);
  EXPECT_EQ(m.load(), 4178);
  EXPECT_EQ(r.cycles.pass_min, 1155u);
  EXPECT_EQ(r.cycles.pass_max, 1155u);
  EXPECT_EQ(r.cycles.pass_last, 1155u);
  EXPECT_EQ(r.cycles.iteration_last, 11550u);
  EXPECT_EQ(r.cycles.load, 4178u);
  EXPECT_EQ(r.cycles.unload, 1025u);
  EXPECT_EQ(r.cycles.passes, 40u);
  EXPECT_EQ(r.cycles.frame, 4178u + 4 * 11550u + 1025u);
  EXPECT_EQ(r.cycles.frame, static_cast<std::uint64_t>(m.frame(4)));
  const ModelResult cm = run_c_model(c.tables, c.words);
  EXPECT_EQ(cm.frame, r.cycles.frame) << "the C model counts the same clocks";
  EXPECT_EQ(cm.load, r.cycles.load);
  EXPECT_EQ(cm.unload, r.cycles.unload);
  // The bench counts from the cycle after the start write to the done cycle:
  // the frame, then the one DONE cycle.
  EXPECT_EQ(r.cycles.start_to_done, r.cycles.frame + 1);
  std::printf("N 32, P 4: pass %llu, loop %llu cycles, bound %.0f, ratio %.4f; frame %llu at 4 loops\n",
              static_cast<unsigned long long>(r.cycles.pass_last),
              static_cast<unsigned long long>(r.cycles.iteration_last), m.bound(),
              double(r.cycles.iteration_last) / m.bound(), static_cast<unsigned long long>(r.cycles.frame));
}

void variant_cycles_equal_the_model(bool variants_on) {
  using P = hls::VariantParams<32>;
  const test::TopCase c = test::top_case(4.0, 1, 3, 4, 0.0, variants_on, variants_on ? 1.3 : 1.0);  // 4 loops, tol 0
  RtlOptions opt;
  opt.variant_units = true;
  const RtlResult r = run_rtl(c.tables, c.words, opt);
  ASSERT_FALSE(r.hung);
  const hls::CycleModel m = hls::CycleModel::of<P>(4);
  // The numbers, by hand from the formula (hls/cycles.hpp):
  //   pass = 1024 + 62 + 13 + 3 + 2*3*3 + 35 + 8 (relaxed amplitude) = 1163;
  //   loop = 10 pass = 11630
  //   load = 4*1024 + 23 + 41 + 18 + 19 (a0 / K_n) = 4197; unload = 1025
  EXPECT_EQ(m.pass(), 1163);
  EXPECT_EQ(m.load(), 4197);
  EXPECT_EQ(r.cycles.pass_min, 1163u);
  EXPECT_EQ(r.cycles.pass_max, 1163u);
  EXPECT_EQ(r.cycles.pass_last, 1163u);
  EXPECT_EQ(r.cycles.iteration_last, 11630u);
  EXPECT_EQ(r.cycles.load, 4197u);
  EXPECT_EQ(r.cycles.unload, 1025u);
  EXPECT_EQ(r.cycles.passes, 40u);
  EXPECT_EQ(r.cycles.frame, 4197u + 4 * 11630u + 1025u);
  EXPECT_EQ(r.cycles.frame, static_cast<std::uint64_t>(m.frame(4)));
  const ModelResult cm = run_c_model(c.tables, c.words, true);
  EXPECT_EQ(cm.frame, r.cycles.frame) << "the C model counts the same clocks";
  EXPECT_EQ(cm.load, r.cycles.load);
  EXPECT_EQ(cm.unload, r.cycles.unload);
  EXPECT_EQ(r.cycles.start_to_done, r.cycles.frame + 1);
  std::printf("N 32, P 4, GS variant units (%s): pass %llu, loop %llu cycles; frame %llu at 4 loops\n",
              variants_on ? "on" : "off", static_cast<unsigned long long>(r.cycles.pass_last),
              static_cast<unsigned long long>(r.cycles.iteration_last), static_cast<unsigned long long>(r.cycles.frame));
}

// The units cost their pipeline stages whether a frame uses them or not.
TEST(RtlCycles, EqualTheCycleModelAtN32WithGsVariantUnits) {
  variant_cycles_equal_the_model(false);
  variant_cycles_equal_the_model(true);
}

// Four lanes: the N^2 of the pass, the P N^2 of the load and the N^2 of the
// unload become N^2 / 4; the fill, flush and pipeline depth stay.
TEST(RtlCycles, EqualTheCycleModelAtN32WithFourLanes) {
  using P = hls::DefaultParams<32>::WithLanes<4>;
  const test::TopCase c = test::top_case(4.0, 1, 3, 4, 0.0);  // 4 loops, tol 0
  RtlOptions opt;
  opt.lanes = 4;
  const RtlResult r = run_rtl(c.tables, c.words, opt);
  ASSERT_FALSE(r.hung);
  const hls::CycleModel m = hls::CycleModel::of<P>(4);
  // By hand: pass = 1024 / 4 + 62 + 13 + 3 + 2*3*3 + 35 = 387; loop = 3870;
  //   load = 4*1024/4 + 23 + 41 + 18 = 1106; unload = 1024/4 + 1 = 257
  EXPECT_EQ(m.pass(), 387);
  EXPECT_EQ(m.load(), 1106);
  EXPECT_EQ(r.cycles.pass_min, 387u);
  EXPECT_EQ(r.cycles.pass_max, 387u);
  EXPECT_EQ(r.cycles.pass_last, 387u);
  EXPECT_EQ(r.cycles.iteration_last, 3870u);
  EXPECT_EQ(r.cycles.load, 1106u);
  EXPECT_EQ(r.cycles.unload, 257u);
  EXPECT_EQ(r.cycles.passes, 40u);
  EXPECT_EQ(r.cycles.frame, 1106u + 4 * 3870u + 257u);
  EXPECT_EQ(r.cycles.frame, static_cast<std::uint64_t>(m.frame(4)));
  const ModelResult cm = run_c_model(c.tables, c.words, false, 4);
  EXPECT_EQ(cm.frame, r.cycles.frame) << "the C model at 4 lanes counts the same clocks";
  EXPECT_EQ(cm.load, r.cycles.load);
  EXPECT_EQ(cm.unload, r.cycles.unload);
  EXPECT_EQ(cm.model_latency, static_cast<std::uint64_t>(m.latency(4)));
  EXPECT_EQ(r.cycles.start_to_done, r.cycles.frame + 1);
  std::printf("N 32, P 4, 4 lanes: pass %llu, loop %llu cycles, bound %.0f, ratio %.4f; frame %llu at 4 loops\n",
              static_cast<unsigned long long>(r.cycles.pass_last),
              static_cast<unsigned long long>(r.cycles.iteration_last), m.bound(),
              double(r.cycles.iteration_last) / m.bound(), static_cast<unsigned long long>(r.cycles.frame));
}

// Four lanes with the GS variant units: + 8 a pass, + 19 the load.
TEST(RtlCycles, EqualTheCycleModelAtN32WithFourLanesAndGsVariantUnits) {
  using P = hls::VariantParams<32>::WithLanes<4>;
  const test::TopCase c = test::top_case(4.0, 1, 3, 4, 0.0, true, 1.3);  // 4 loops, tol 0
  RtlOptions opt;
  opt.lanes = 4;
  opt.variant_units = true;
  const RtlResult r = run_rtl(c.tables, c.words, opt);
  ASSERT_FALSE(r.hung);
  const hls::CycleModel m = hls::CycleModel::of<P>(4);
  EXPECT_EQ(m.pass(), 387 + 8);
  EXPECT_EQ(m.load(), 1106 + 19);
  EXPECT_EQ(r.cycles.pass_min, 395u);
  EXPECT_EQ(r.cycles.pass_max, 395u);
  EXPECT_EQ(r.cycles.load, 1125u);
  EXPECT_EQ(r.cycles.unload, 257u);
  EXPECT_EQ(r.cycles.frame, 1125u + 4 * 3950u + 257u);
  EXPECT_EQ(r.cycles.frame, static_cast<std::uint64_t>(m.frame(4)));
  const ModelResult cm = run_c_model(c.tables, c.words, true, 4);
  EXPECT_EQ(cm.frame, r.cycles.frame) << "the C model at 4 lanes counts the same clocks";
}

}  // namespace
}  // namespace cosim
}  // namespace nlcwfs
