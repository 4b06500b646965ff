// The relaxed amplitude of the tail's replace mode (issue 9; the double
// model's relax_amplitude in model/gs.cpp; docs/numerics.md, "Relaxed
// replacement"): the amplitude the CORDIC rotation replays instead of the
// stored A' = A / K_n,
//
//   R = max(0, y + r (A' - y)),   y = |U| / K_n,
//
// so that the rotation (gain K_n) gives |U| + r (A - |U|) along the phase of
// U. The vectoring already gives m = K_n |U| in Data's LSB; y = m / K_n^2.
// Datapath (the RTL has the same registers, Params::kRelaxLatency):
//   y   = m * g2 rounded to MagAmp (Amp's LSB + kRelaxGuard bits), g2 the
//         1/K_n^2 word (InvGain2, round(2^18 / K_n^2))
//   d   = A' - y                    exact (the multiplier's pre-adder)
//   s   = y + r d                   exact, r the Q1.16 word of KernelConfig
//   R   = s rounded (AP_RND_CONV) into Amp; s < 0 is 0 (the model's max(0,
//         .), not an overflow, not counted); above Amp's range it saturates
//         and counts.
// With r = 1 (the word 2^16) R = A' exactly: the plain projection, bit for bit.
#pragma once

#include <cstdint>

#include "fixedpoint/cordic.hpp"
#include "fixedpoint/cordic_table.hpp"
#include "fixedpoint/saturation.hpp"
#include "fixedpoint/types.hpp"
#include "hls/params.hpp"

namespace nlcwfs {
namespace hls {

// round(2^18 / K_n^2) for the CORDIC depth of P (the generator writes the
// same word into <cfg>_cordic.mem for the RTL).
template <class P>
constexpr std::int64_t inv_gain2_raw() {
  return fx::cordic_inv_gain2_raw(P::kCordicIters, kInvGain2Frac);
}

template <class P>
typename P::Amp relaxed_amplitude(const fx::CordicMagnitude<typename P::Data>& m, const typename P::Amp& a,
                                  std::uint32_t relax, SaturationCounter& sat) {
  NLCWFS_HLS_INLINE
  using Data = typename P::Data;
  using MagAmp = typename P::MagAmp;
  constexpr int kMagW = fixed_traits<fx::CordicMagnitude<Data>>::width;
  constexpr int kMagI = fixed_traits<fx::CordicMagnitude<Data>>::iwidth;
  static_assert(fixed_traits<typename P::InvGain2>::width - fixed_traits<typename P::InvGain2>::iwidth == kInvGain2Frac,
                "relaxed_amplitude: the 1/K_n^2 word has 18 fraction bits");
  // m >= 0 (a vectoring magnitude): its bits read as unsigned are m.
  using MagU = unsigned_fixed_like<Data, kMagW - 1, kMagI - 1>;
  const MagU mu = nlcwfs::from_raw<MagU>(nlcwfs::raw_bits(m));
  const typename P::InvGain2 g2 = nlcwfs::from_raw<typename P::InvGain2>(inv_gain2_raw<P>());
  const MagAmp y = nlcwfs::quantise<MagAmp>(mu * g2, &sat);
  // Exact integer arithmetic in y's LSB (F fraction bits) times r's.
  constexpr int F = P::Wa + P::kRelaxGuard;
  const std::int64_t yr = static_cast<std::int64_t>(nlcwfs::raw_bits(y));
  const std::int64_t ar = static_cast<std::int64_t>(nlcwfs::raw_bits(a)) * (std::int64_t(1) << P::kRelaxGuard);
  const std::int64_t s =
      yr * (std::int64_t(1) << KernelConfig::kRelaxFrac) + static_cast<std::int64_t>(relax) * (ar - yr);
  // |s| < 2^(F + 18): F + KernelConfig::kRelaxFrac fraction bits, 2 integer bits.
  using Sum = unsigned_fixed_like<Data, F + KernelConfig::kRelaxFrac + 2, 2>;
  return nlcwfs::quantise<typename P::Amp>(nlcwfs::from_raw<Sum>(s < 0 ? 0 : s), &sat);
}

}  // namespace hls
}  // namespace nlcwfs
