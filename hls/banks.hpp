// The bank map of the kernel's memories with L lanes (docs/architecture.md,
// "Lanes"): the frame buffer, the amplitude planes and the phase memory are
// each L banks of N^2/L words, pixel (r, c) in
//   bank    (r + c) mod L
//   address r (N/L) + c / L
// (rtl/nlcwfs_frame_buffer.sv has the same map). Why it is conflict-free:
// L consecutive rows at one column, or L consecutive columns at one row, have
// L consecutive values of r + c, so L distinct banks; the lanes of a row pass
// read rows lL .. lL + L - 1 at one column in the same clock, those of a
// column pass columns lL .. lL + L - 1 at one row, and the load and unload
// move L consecutive words of one row. Why it is a bijection: for one row r,
// c / L takes N/L values and the L columns sharing one c / L fall in L
// distinct banks; the address gives r and c / L back, the bank then gives
// c mod L = (bank - r) mod L. tests/hls/test_hls_banks.cpp derives both.
//
// The C model stores each memory as one flat array of the L banks one after
// the other (index = bank N^2/L + address); at L = 1 that is r N + c, the
// row-major layout every existing caller reads.
#pragma once

#include "hls/params.hpp"

namespace nlcwfs {
namespace hls {

template <int N, int L>
struct BankMap {
  static_assert(is_pow2(N) && is_pow2(L) && L <= N, "BankMap: N and L must be powers of two with L <= N");
  static constexpr int kDepth = N * N / L;  // words per bank
  static constexpr int bank(int r, int c) { return (r + c) & (L - 1); }
  static constexpr int address(int r, int c) { return r * (N / L) + c / L; }
  // The word's place in the flat array of L banks.
  static constexpr int index(int r, int c) { return bank(r, c) * kDepth + address(r, c); }
  static constexpr int index_of_pixel(int a) { return index(a / N, a % N); }
};

template <class P>
using BanksOf = BankMap<P::N, P::kLanes>;

// The pixel that lane `lane` of a pass touches with its token `j`: line
// (j / N) L + lane, position j mod N (rtl/nlcwfs_pass_seq.sv orders the
// tokens so). A row pass walks lines as rows, a column pass as columns.
template <class P>
struct LanePixel {
  int row, col;
  static constexpr LanePixel of(long j, int lane, bool columns) {
    return columns ? LanePixel{static_cast<int>(j & (P::N - 1)), static_cast<int>(j >> P::kLog2N) * P::kLanes + lane}
                   : LanePixel{static_cast<int>(j >> P::kLog2N) * P::kLanes + lane, static_cast<int>(j & (P::N - 1))};
  }
};

}  // namespace hls
}  // namespace nlcwfs
