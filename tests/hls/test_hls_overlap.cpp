// The overlap analysis of docs/architecture.md section 8, measured on the
// pass engine rather than derived: the clock in which the built pass reads
// and writes each pixel (PassEngine::record_access). Two facts the analysis
// stands on:
//   - a pass is a pure delay: every pixel is written exactly d = pass - S
//     clocks after it was read (tokens enter every clock, flush ones too);
//   - the next pass, in the other direction, could start reading
//     G = d - 2N + 2L clocks after this one's last read, not d: G is the
//     largest (write clock of a pixel) - (its read clock in the next pass)
//     - S + 1 over all pixels, both for a row pass followed by a column pass
//     and for the reverse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "hls/cycles.hpp"
#include "hls/pass.hpp"

namespace nlcwfs {
namespace hls {
namespace {

struct Recorded {
  std::vector<long> read, write;
  long clocks = 0;
};

// One pass on a zero buffer with every pixel's read and write clock.
template <class P>
Recorded record(bool columns) {
  auto tab = std::make_unique<Tables<P>>();
  tab->config.crop_lo = 0;
  tab->config.crop_hi = P::N;
  auto mem = std::make_unique<Memories<P>>();
  auto engine = std::make_unique<PassEngine<P>>();
  Recorded r;
  r.read.assign(P::kPixels, -1);
  r.write.assign(P::kPixels, -1);
  typename PassEngine<P>::AccessClocks access{r.read.data(), r.write.data()};
  engine->record_access(&access);
  SaturationCounter sat;
  PassSpec spec;
  spec.columns = columns;
  std::uint64_t metric = 0;
  r.clocks = engine->run(spec, pass_inputs(*tab, 0), *mem, sat, metric);
  return r;
}

// The smallest G for which `next`, started G clocks after `first`'s last
// read, reads every pixel in a clock after `first` wrote it.
template <class P>
long smallest_gap(const Recorded& first, const Recorded& next) {
  const long s = long(P::kPixels) / P::kLanes;
  long worst = 0;
  for (int a = 0; a < P::kPixels; ++a) worst = std::max(worst, first.write[a] - next.read[a]);
  return worst - s + 1;
}

template <class P>
void overlap_gap_is_derived_one() {
  const long n = P::N, lanes = P::kLanes, s = long(P::kPixels) / P::kLanes;
  const long d = CycleModel::of<P>(4).pass() - s;
  const Recorded rows = record<P>(false), cols = record<P>(true);
  ASSERT_EQ(rows.clocks, s + d);
  for (int a = 0; a < P::kPixels; ++a) {
    ASSERT_GE(rows.read[a], 1) << "pixel " << a << " never read";
    ASSERT_EQ(rows.write[a] - rows.read[a], d) << "row pass, pixel " << a;
    ASSERT_EQ(cols.write[a] - cols.read[a], d) << "column pass, pixel " << a;
  }
  const long derived = d - 2 * n + 2 * lanes;
  EXPECT_EQ(smallest_gap<P>(rows, cols), derived) << "N " << n << ", L " << lanes;
  EXPECT_EQ(smallest_gap<P>(cols, rows), derived) << "N " << n << ", L " << lanes;
  std::printf("N %ld, L %ld: d %ld, smallest gap between passes %ld (%.4f of the bound, %.4f as built)\n", n, lanes,
              d, derived, double(s + derived) / double(s), double(s + d) / double(s));
}

TEST(HlsOverlap, NextPassCanStartDMinus2NPlus2LAfterTheLastRead) {
  overlap_gap_is_derived_one<DefaultParams<32>>();
  overlap_gap_is_derived_one<DefaultParams<32>::WithLanes<4>>();
  overlap_gap_is_derived_one<DefaultParams<128>>();
  overlap_gap_is_derived_one<DefaultParams<128>::WithLanes<2>>();
  overlap_gap_is_derived_one<DefaultParams<128>::WithLanes<4>>();
  overlap_gap_is_derived_one<DefaultParams<128>::WithLanes<8>>();
  overlap_gap_is_derived_one<DefaultParams<128>::WithLanes<16>>();
  overlap_gap_is_derived_one<VariantParams<128>::WithLanes<16>>();
}

}  // namespace
}  // namespace hls
}  // namespace nlcwfs
