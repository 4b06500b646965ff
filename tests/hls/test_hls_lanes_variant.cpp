// L parallel lanes on the kernel with the GS variant units (VariantParams:
// pupil-amplitude reset, relaxed replacement), with the units switched on
// (relax 1.3) and off: at L = 2, 4, 8, 16 every output bit equals the one-lane
// kernel's, and the clocks are the cycle model's at L.
#include "lanes_test_util.hpp"

namespace nlcwfs {
namespace hls {
namespace {

constexpr int kIters = 3;

void lanes_match(bool variants_on) {
  using P = VariantParams<32>;
  const KernelResult one = test::run_lanes_case<P>(4.0, 3, kIters, variants_on);
  test::expect_model_clocks<P>(one, kIters);
  test::expect_lanes_match_one_lane<P, 2>(one, 4.0, 3, kIters, variants_on);
  test::expect_lanes_match_one_lane<P, 4>(one, 4.0, 3, kIters, variants_on);
  test::expect_lanes_match_one_lane<P, 8>(one, 4.0, 3, kIters, variants_on);
  test::expect_lanes_match_one_lane<P, 16>(one, 4.0, 3, kIters, variants_on);
}

TEST(HlsLanesVariant, BitIdenticalToOneLaneWithTheUnitsOn) { lanes_match(true); }
TEST(HlsLanesVariant, BitIdenticalToOneLaneWithTheUnitsOff) { lanes_match(false); }

}  // namespace
}  // namespace hls
}  // namespace nlcwfs
