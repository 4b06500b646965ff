// The tilt start in the kernel (docs/architecture.md section 4, "The tilt
// start"; the fixed-point twin of model/tilt_start.cpp), with the variant
// units only (Params::kVariantUnits, KernelConfig::tilt_start):
//
//   load:   per plane p, over the detector window, S_p = sum w, X_p = sum w
//           (c - N/2), Y_p = sum w (r - N/2) of the detector words w
//           (exact integer sums: TiltSums::add).
//   slope:  per plane and axis a centroid X_p / S_p with kTiltCentroidFrac
//           fraction bits, a serial restoring division (the quotient's
//           magnitude, truncated, then its sign; 0 for a dark plane), times
//           the host's weight word w_p and rounded to 32 fraction bits of a
//           turn per pixel: g = sum_p round(w_p c_p 2^-24), modulo one turn
//           per pixel (only the angle modulo a turn is used).
//   first pass: on the pupil the rotation of (a0 / K_n, 0) by the angle
//           g_x (c - N/2) + g_y (r - N/2) (32 bits of a turn, rounded to the
//           B = kAngleBits + kAngleGuard bits of the CORDIC angle table),
//           fx::cordic_directions_of then fx::cordic_rotate, kTiltIters
//           steps: a0 e^{i angle} (to 0.0012 turn and 1.1e-5 of a0 at 8).
// Every step is integer arithmetic, so the RTL gives the same bits.
#pragma once

#include <cstdint>

#include "fixedpoint/complex.hpp"
#include "fixedpoint/cordic.hpp"
#include "fixedpoint/pragma.hpp"
#include "fixedpoint/saturation.hpp"
#include "hls/params.hpp"

namespace nlcwfs {
namespace hls {

// The load's moment sums, one set per plane.
struct TiltSums {
  std::uint64_t s[KernelConfig::kTiltWeights] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::int64_t x[KernelConfig::kTiltWeights] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::int64_t y[KernelConfig::kTiltWeights] = {0, 0, 0, 0, 0, 0, 0, 0};

  // Word w of plane p at (row, col), inside the window; dr, dc = row, col - N/2.
  void add(int p, std::uint16_t w, int dr, int dc) {
    NLCWFS_HLS_INLINE
    s[p] += w;
    x[p] += std::int64_t(w) * dc;
    y[p] += std::int64_t(w) * dr;
  }
};

// The slopes, turns per pixel with 32 fraction bits, modulo one turn.
struct TiltSlope {
  std::uint32_t gx = 0, gy = 0;
};

// Centroid m / s with F fraction bits: |m| 2^F / s truncated, then the sign
// of m; Q quotient bits, one a clock (needs |m| <= (N/2) s, as a window
// moment is). s = 0: 0.
template <int Q, int F>
std::int64_t tilt_centroid(std::int64_t m, std::uint64_t s) {
  const bool neg = m < 0;
  const std::uint64_t dividend = (neg ? std::uint64_t(0) - std::uint64_t(m) : std::uint64_t(m)) << F;
  if (s == 0) return 0;
  // Restoring division: the remainder starts at the dividend's bits above
  // the quotient's (< s, since the quotient fits Q bits).
  std::uint64_t rem = dividend >> Q, q = 0;
NLCWFS_HLS_LOOP(tilt_div_loop)
  for (int b = Q - 1; b >= 0; --b) {
    NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
    rem = (rem << 1) | ((dividend >> b) & 1u);
    const bool take = rem >= s;
    if (take) rem -= s;
    q = (q << 1) | std::uint64_t(take);
  }
  return neg ? -std::int64_t(q) : std::int64_t(q);
}

// round(c w 2^-(F + 40 - 32)) for a centroid of F fraction bits and a weight
// of 40: a term of the slope, 32 fraction bits of a turn, modulo a turn.
template <int F>
std::uint32_t tilt_term(std::int64_t c, std::int64_t w) {
  constexpr int kShift = F + KernelConfig::kTiltWeightFrac - 32;
  static_assert(kShift >= 1, "tilt_term: the product has more fraction bits than the slope");
  const std::int64_t prod = c * w;  // |c| < 2^24, |w| < 2^38 (KernelConfig::check)
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>((prod >> kShift) + ((prod >> (kShift - 1)) & 1)));
}

// The slopes after the load: kTiltStepClocks per plane and axis.
template <class P, class Probe>
TiltSlope tilt_slope(const TiltSums& sums, const KernelConfig& cfg, Probe& probe) {
  static_assert(P::kMaxPlanes <= KernelConfig::kTiltWeights, "tilt start: more planes than weight words");
  TiltSlope g;
  long clocks = 0;
NLCWFS_HLS_LOOP(tilt_plane_loop)
  for (int p = 0; p < cfg.planes; ++p) {
    NLCWFS_HLS_PRAGMA(HLS LOOP_TRIPCOUNT min = 4 max = 8)
    const std::int64_t cx = tilt_centroid<P::kTiltQuotientBits, P::kTiltCentroidFrac>(sums.x[p], sums.s[p]);
    const std::int64_t cy = tilt_centroid<P::kTiltQuotientBits, P::kTiltCentroidFrac>(sums.y[p], sums.s[p]);
    g.gx += tilt_term<P::kTiltCentroidFrac>(cx, cfg.tilt_weight[p]);
    g.gy += tilt_term<P::kTiltCentroidFrac>(cy, cfg.tilt_weight[p]);
    clocks += 2 * P::kTiltStepClocks;
  }
  probe.load(clocks);
  return g;
}

// The first pass's sample at (row, col): a0 / K_n rotated by the tilt's
// angle on the pupil, 0 elsewhere.
template <class P>
fx::complex<typename P::Data> tilt_sample(const TiltSlope& g, int row, int col, bool pupil,
                                          const typename P::Amp& a0_gain, SaturationCounter& sat) {
  NLCWFS_HLS_INLINE
  using DataC = fx::complex<typename P::Data>;
  if (!pupil) return DataC();
  constexpr int kB = P::kAngleBits + P::kAngleGuard;
  constexpr int kDrop = 32 - kB;
  // Modulo 2^32: the products' low 32 bits are those of the RTL's.
  const std::uint32_t angle = static_cast<std::uint32_t>(
      std::uint64_t(g.gx) * std::uint64_t(std::int64_t(col - P::N / 2)) +
      std::uint64_t(g.gy) * std::uint64_t(std::int64_t(row - P::N / 2)));
  // Round half up to B bits, modulo a turn, as a signed B-bit word.
  const std::uint32_t rounded = ((angle >> kDrop) + ((angle >> (kDrop - 1)) & 1u)) & ((std::uint32_t(1) << kB) - 1);
  const std::int64_t z = rounded >= (std::uint32_t(1) << (kB - 1)) ? std::int64_t(rounded) - (std::int64_t(1) << kB)
                                                                    : std::int64_t(rounded);
  const auto dirs = fx::cordic_directions_of<P::kTiltIters, kB>(z);
  return fx::cordic_rotate<P::kTiltIters, P::kCordicGuard, typename P::Data>(a0_gain, dirs, &sat);
}

}  // namespace hls
}  // namespace nlcwfs
