// CORDIC constants, generated at compile time from atan and sqrt (see
// fixedpoint/constexpr_math.hpp): the angle table in turns and the gain.
// The single table generator for hls/ and rtl/ ($readmemh) calls these same
// functions, so the C model and the RTL hold the same words.
//
//   cordic_angle_raw(i, B)   round(atan(2^-i) / (2 pi) * 2^B): step i's angle
//                            in turns, two's complement with B fraction bits
//                            (1 turn = 2^B wraps by itself).
//   cordic_angle_table<N, B>()  those N words (AngleTable<N>, constexpr).
//   cordic_gain(n)           K_n = prod_{i<n} sqrt(1 + 2^-2i) (-> 1.6467602...),
//                            the growth of n micro-rotations.
//   cordic_inv_gain_raw(n, F) round(2^F / K_n): 1/K_n with F fraction bits, the
//                            factor folded into the stored amplitude.
#pragma once

#include <cstdint>

#include "fixedpoint/constexpr_math.hpp"

namespace nlcwfs { namespace fx {

constexpr std::int64_t cordic_angle_raw(int i, int frac_bits) {
  return cmath::round_to_int(cmath::atan_pow2(i) / (2 * cmath::pi()) * cmath::pow2(frac_bits));
}

// A fixed-size table filled at compile time. (std::array's element
// assignment is constexpr only from C++17; kernel code is C++14.)
template <int N>
struct AngleTable {
  std::int64_t word[N];
  constexpr std::int64_t operator[](int i) const { return word[i]; }
  static constexpr int size() { return N; }
};

template <int N, int B>
constexpr AngleTable<N> cordic_angle_table() {
  static_assert(N >= 1 && N <= 62, "CORDIC iterations: 1 <= N <= 62");
  static_assert(B >= 2 && B <= 60, "CORDIC angle bits: 2 <= B <= 60");
  AngleTable<N> t{};
  for (int i = 0; i < N; ++i) t.word[i] = cordic_angle_raw(i, B);
  return t;
}

constexpr long double cordic_gain(int n) {
  long double k = 1;
  for (int i = 0; i < n; ++i) k *= cmath::sqrt(1 + cmath::pow2(-2 * i));
  return k;
}

constexpr std::int64_t cordic_inv_gain_raw(int n, int frac_bits) {
  return cmath::round_to_int(cmath::pow2(frac_bits) / cordic_gain(n));
}

// round(2^F / K_n^2): the relaxed replacement's 1/K_n^2 word (hls/relax.hpp).
constexpr std::int64_t cordic_inv_gain2_raw(int n, int frac_bits) {
  return cmath::round_to_int(cmath::pow2(frac_bits) / (cordic_gain(n) * cordic_gain(n)));
}

}}  // namespace nlcwfs::fx
