// The tail unit behind the IFFT (docs/architecture.md, "The tail unit"), one
// sample per call; the pass engine (hls/pass.hpp) delays its result by
// kTailLatency clocks, the depth of the RTL's pipeline (rtl/nlcwfs_tail.sv).
//
// Input: the IFFT output, N x in InvOut's format; its raw bits read as Data
// are x itself (the 1/N of the inverse transform is the binary point). Then
// by mode:
//   plain    x unchanged (the row pass of every propagation);
//   replace  inside the detector window [crop_lo, crop_hi)^2: the direction
//            bits of a CORDIC vectoring of x, replayed on (A, 0) with A the
//            stored amplitude of this plane and pixel (1/K_n already folded
//            into A): A e^{i arg x}. Outside the window x unchanged (nothing
//            was measured there). With the variant units (Params::
//            kVariantUnits) the rotation replays the relaxed amplitude
//            R = max(0, |x|/K_n + r (A - |x|/K_n)) instead (hls/relax.hpp),
//            which is A itself at r = 1;
//   support  outside the pupil 0; inside, x unchanged, and the angle of x in
//            16-bit turns replaces the previous loop's angle in the phase
//            memory, its change (wrapped: 2 pi is no change) squared and
//            added to the convergence metric. With the pupil-amplitude reset
//            on, inside the pupil the output is a0 e^{i arg x} instead (the
//            rotation of a0 / K_n by the same direction bits).
// The amplitude and phase memories are L banks (hls/banks.hpp), indexed by
// the bank map of (row, column); the pupil table by row N + column. Each
// pixel occurs once per pass, so the phase read and the phase write of one
// pixel never meet another pixel's.
#pragma once

#include <cstdint>

#include "fixedpoint/complex.hpp"
#include "fixedpoint/cordic.hpp"
#include "fixedpoint/pragma.hpp"
#include "fixedpoint/saturation.hpp"
#include "fixedpoint/types.hpp"
#include "hls/banks.hpp"
#include "hls/params.hpp"
#include "hls/relax.hpp"

namespace nlcwfs {
namespace hls {

enum class TailMode { plain, replace, support };

template <class P>
struct TailContext {
  TailMode mode = TailMode::plain;
  int crop_lo = 0, crop_hi = 0;
  const typename P::Amp* amp = nullptr;     // this pass's amplitude plane (replace)
  const std::uint8_t* pupil = nullptr;      // support
  typename P::Angle* phase = nullptr;       // previous loop's angles (support)
  // Variant units only (Params::kVariantUnits):
  bool pupil_amplitude = false;                    // support: output a0 e^{i arg x} on the pupil
  typename P::Amp a0_gain = typename P::Amp(0);    // a0 / K_n
  std::uint32_t relax = KernelConfig::kRelaxOne;   // replace: Q1.16 relaxation r
};

template <class P>
fx::complex<typename P::Data> tail_unit(const fx::complex<typename P::InvOut>& xin, int row, int col,
                                        const TailContext<P>& c, SaturationCounter& sat, std::uint64_t& metric) {
  NLCWFS_HLS_INLINE
  using Data = typename P::Data;
  using DataC = fx::complex<Data>;
  const DataC u(nlcwfs::from_raw<Data>(nlcwfs::raw_bits(xin.re)), nlcwfs::from_raw<Data>(nlcwfs::raw_bits(xin.im)));
  if (c.mode == TailMode::plain) return u;
  const int a = BanksOf<P>::index(row, col);
  if (c.mode == TailMode::replace) {
    if (row < c.crop_lo || row >= c.crop_hi || col < c.crop_lo || col >= c.crop_hi) return u;
    const auto v = fx::cordic_vector<P::kCordicIters, P::kCordicGuard>(u.re, u.im);
    const typename P::Amp r = P::kVariantUnits ? relaxed_amplitude<P>(v.magnitude, c.amp[a], c.relax, sat) : c.amp[a];
    return fx::cordic_rotate<P::kCordicIters, P::kCordicGuard, Data>(r, v.dirs, &sat);
  }
  if (!c.pupil[row * P::N + col]) return DataC();
  using Angle = typename P::Angle;
  const auto dirs = fx::cordic_vector<P::kCordicIters, P::kCordicGuard>(u.re, u.im).dirs;
  const Angle ang = fx::cordic_angle<Angle, P::kCordicIters, P::kAngleGuard>(dirs);
  const Angle d = ang - c.phase[a];  // exact difference, wrapped into 16 bits
  const std::int64_t dr = static_cast<std::int64_t>(nlcwfs::raw_bits(d));
  metric += static_cast<std::uint64_t>(dr * dr);
  c.phase[a] = ang;
  if (P::kVariantUnits && c.pupil_amplitude)
    return fx::cordic_rotate<P::kCordicIters, P::kCordicGuard, Data>(c.a0_gain, dirs, &sat);
  return u;
}

}  // namespace hls
}  // namespace nlcwfs
