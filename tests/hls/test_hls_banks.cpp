// The bank map of the L-lane kernel (hls/banks.hpp), derived by enumeration:
//   - conflict-free: in every clock of a row pass and of a column pass, the
//     L lanes (hls/banks.hpp LanePixel, the pass engine's token order) touch
//     L distinct banks, and so do the L words of one load or unload clock;
//   - the schedule covers the grid: over a pass, each pixel once;
//   - (bank, address) is a bijection from the N x N grid onto L banks of
//     N^2/L words, and at L = 1 the flat index is row-major r N + c.
#include <gtest/gtest.h>

#include <vector>

#include "hls/banks.hpp"
#include "hls/params.hpp"

namespace nlcwfs {
namespace hls {
namespace {

template <class P>
void pass_is_conflict_free(bool columns) {
  using B = BanksOf<P>;
  constexpr int L = P::kLanes;
  std::vector<int> seen(P::kPixels, 0);
  for (long j = 0; j < long(P::kPixels) / L; ++j) {
    std::vector<bool> bank_used(L, false);
    for (int l = 0; l < L; ++l) {
      const LanePixel<P> px = LanePixel<P>::of(j, l, columns);
      ASSERT_TRUE(px.row >= 0 && px.row < P::N && px.col >= 0 && px.col < P::N);
      const int b = B::bank(px.row, px.col);
      ASSERT_FALSE(bank_used[b]) << "N " << P::N << " L " << L << (columns ? " columns" : " rows") << " token " << j
                                 << ": lane " << l << " hits bank " << b << " twice";
      bank_used[b] = true;
      ++seen[px.row * P::N + px.col];
    }
  }
  for (int a = 0; a < P::kPixels; ++a) ASSERT_EQ(seen[a], 1) << "pixel " << a << " N " << P::N << " L " << L;
}

template <class P>
void load_is_conflict_free() {
  using B = BanksOf<P>;
  constexpr int L = P::kLanes;
  for (int a0 = 0; a0 < P::kPixels; a0 += L) {
    std::vector<bool> bank_used(L, false);
    for (int a = a0; a < a0 + L; ++a) {
      const int b = B::bank(a / P::N, a % P::N);
      ASSERT_FALSE(bank_used[b]) << "N " << P::N << " L " << L << ": words " << a0 << ".. share bank " << b;
      bank_used[b] = true;
    }
  }
}

template <class P>
void map_is_a_bijection() {
  using B = BanksOf<P>;
  constexpr int L = P::kLanes;
  static_assert(B::kDepth * L == P::kPixels, "L banks of N^2/L words");
  std::vector<int> hits(P::kPixels, 0);
  for (int r = 0; r < P::N; ++r)
    for (int c = 0; c < P::N; ++c) {
      const int b = B::bank(r, c), ad = B::address(r, c);
      ASSERT_TRUE(b >= 0 && b < L && ad >= 0 && ad < B::kDepth);
      ASSERT_EQ(B::index(r, c), b * B::kDepth + ad);
      ++hits[B::index(r, c)];
      if (L == 1) {
        ASSERT_EQ(B::index(r, c), r * P::N + c);
      }
      // The inverse: address gives r and c / L, the bank then c mod L.
      const int rr = ad / (P::N / L), cl = ad % (P::N / L);
      const int cm = ((b - rr) % L + L) % L;
      ASSERT_EQ(rr, r);
      ASSERT_EQ(cl * L + cm, c);
    }
  for (int i = 0; i < P::kPixels; ++i) ASSERT_EQ(hits[i], 1) << "word " << i << " N " << P::N << " L " << L;
}

template <class P>
void all_properties() {
  pass_is_conflict_free<P>(false);
  pass_is_conflict_free<P>(true);
  load_is_conflict_free<P>();
  map_is_a_bijection<P>();
}

template <int N>
void every_lane_count() {
  all_properties<typename DefaultParams<N>::template WithLanes<1>>();
  all_properties<typename DefaultParams<N>::template WithLanes<2>>();
  all_properties<typename DefaultParams<N>::template WithLanes<4>>();
  all_properties<typename DefaultParams<N>::template WithLanes<8>>();
  all_properties<typename DefaultParams<N>::template WithLanes<16>>();
}

TEST(HlsBanks, ConflictFreeAndBijectiveAtN32) { every_lane_count<32>(); }
TEST(HlsBanks, ConflictFreeAndBijectiveAtN128) { every_lane_count<128>(); }

}  // namespace
}  // namespace hls
}  // namespace nlcwfs
