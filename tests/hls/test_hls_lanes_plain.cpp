// L parallel lanes on the plain kernel (Params::kLanes; hls/pass.hpp,
// hls/banks.hpp): at L = 2, 4, 8, 16 the phase words, metrics, status word,
// saturation count and final frame buffer equal the one-lane kernel's bit for
// bit, and the load, every pass, the unload and the frame take the clocks of
// the cycle model at L (hls/cycles.hpp), which is also the pass loop's
// LOOP_TRIPCOUNT.
#include "lanes_test_util.hpp"

namespace nlcwfs {
namespace hls {
namespace {

constexpr int kIters = 3;

TEST(HlsLanesPlain, BitIdenticalToOneLaneAtN32) {
  using P = DefaultParams<32>;
  for (std::uint64_t seed : {1u, 2u}) {
    const KernelResult one = test::run_lanes_case<P>(4.0, seed, kIters, false);
    test::expect_model_clocks<P>(one, kIters);
    test::expect_lanes_match_one_lane<P, 2>(one, 4.0, seed, kIters, false);
    test::expect_lanes_match_one_lane<P, 4>(one, 4.0, seed, kIters, false);
    test::expect_lanes_match_one_lane<P, 8>(one, 4.0, seed, kIters, false);
    test::expect_lanes_match_one_lane<P, 16>(one, 4.0, seed, kIters, false);
  }
}

// An overdriven detector: the frame saturates, and the count summed over
// the lanes is the one-lane count.
TEST(HlsLanesPlain, SaturationCountsSumOverTheLanes) {
  using P = DefaultParams<32>;
  const KernelResult one = test::run_lanes_case<P>(4.0, 1, kIters, false, 64.0);
  EXPECT_GT(one.status.saturations, 0u);
  test::expect_lanes_match_one_lane<P, 4>(one, 4.0, 1, kIters, false, 64.0);
  test::expect_lanes_match_one_lane<P, 16>(one, 4.0, 1, kIters, false, 64.0);
}

TEST(HlsLanesPlain, BitIdenticalToOneLaneAtN64) {
  using P = DefaultParams<64>;
  const KernelResult one = test::run_lanes_case<P>(6.0, 1, 2, false);
  test::expect_lanes_match_one_lane<P, 4>(one, 6.0, 1, 2, false);
  test::expect_lanes_match_one_lane<P, 16>(one, 6.0, 1, 2, false);
}

// The pass loop's LOOP_TRIPCOUNT (hls/pass.hpp kPassClocks) at N = 128
// for every L: the pass clocks of docs/results.md's table of L
// (build/bench/bench_hls_lanes), with the variant units 8 clocks more.
TEST(HlsLanesPlain, PassTripCountIsThePassAtEveryL) {
  EXPECT_EQ(PassEngine<DefaultParams<128>>::kPassClocks, 16723);
  EXPECT_EQ(PassEngine<DefaultParams<128>::WithLanes<2>>::kPassClocks, 8531);
  EXPECT_EQ(PassEngine<DefaultParams<128>::WithLanes<4>>::kPassClocks, 4435);
  EXPECT_EQ(PassEngine<DefaultParams<128>::WithLanes<8>>::kPassClocks, 2387);
  EXPECT_EQ(PassEngine<DefaultParams<128>::WithLanes<16>>::kPassClocks, 1363);
  EXPECT_EQ(PassEngine<VariantParams<128>>::kPassClocks, 16731);
  EXPECT_EQ(PassEngine<VariantParams<128>::WithLanes<16>>::kPassClocks, 1371);
}

}  // namespace
}  // namespace hls
}  // namespace nlcwfs
