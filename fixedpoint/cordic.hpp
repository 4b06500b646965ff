// CORDIC, bit-accurate and templated on widths: vectoring (with leading-zero
// pre-normalisation) returning direction bits and magnitude, rotation that
// reuses those direction bits, and the angle of the direction bits in turns
// (atan2), and the direction bits of a rotation by a given angle (rotation
// mode, for the tilt start). This is the amplitude-replacement unit (docs/architecture.md, "The tail unit"):
//     dirs = cordic_vector<N, G>(U).dirs;            // phase of U, as N+1 bits
//     U'   = cordic_rotate<N, G, Out>(A, dirs);      // A e^{i phase(U)}
// with A = sqrt(I) / K_N from fixedpoint/sqrt.hpp (gain folded in), and
//     phase = cordic_angle<Angle, N, GZ>(dirs);      // turns, wraps at 2 pi
// for the on-chip convergence test. No multipliers: shifts and adds only.
//
// Template parameters: N iterations (micro-rotations i = 0..N-1), G guard
// bits below the input LSB in the x/y datapath, GZ guard bits below the
// output LSB of the angle accumulator.
//
// Datapath, identical in the RTL:
//   vectoring, input x, y of a W-bit signed format:
//     s = min(redundant sign bits of x, y)  (0 if x = y = 0)
//     x, y <<= s            exact; now max(|x|,|y|) >= 2^(W-2)
//     (x, y) = (0, 0) is replaced by (2^(W-2), 0): phase 0 by definition
//     x, y <<= G            guard bits, width Wv = W + G + 2 (see below)
//     flip = x < 0;  if flip: x, y = -x, -y     rotation by half a turn
//     for i in 0..N-1:      d_i = (y >= 0)
//       d_i: x, y = x + r(y, i), y - r(x, i)    clockwise by atan(2^-i)
//       else x, y = x - r(y, i), y + r(x, i)    counter-clockwise
//     r(v, i) = floor(v / 2^i + 1/2): shift right rounding half up; in the
//     RTL the bit shifted out last is the adder's carry-in (free).
//   Width Wv: |x|,|y| <= 2^(W-1+G) after the flip (the flip of -2^(W-1+G)
//   needs one bit); the length grows to at most sqrt(2) * K_N * 2^(W-1+G)
//   < 2.33 * 2^(W-1+G) < 2^(W+1+G): W + G + 2 bits signed hold every value.
//   rotation, input amplitude A (W_A bits, F_A fraction bits):
//     x, y = A << G, 0      width Wr = storage bits of A + G + 2
//     for i in 0..N-1:  d_i: x, y = x - r(y, i), y + r(x, i)   (undo)
//                       else x, y = x + r(y, i), y - r(x, i)
//     if flip: x, y = -x, -y
//     out = (x, y) * 2^-(F_A + G) converted into Out (Out's Q and O; the
//     conversion counts saturations into the optional counter).
//   angle, Angle = signed fixed<WA, 0> (turns in [-1/2, 1/2)), B = WA + GZ:
//     z = flip ? -2^(B-1) : 0;  z += d_i ? t_i : -t_i  (mod 2^B)
//     t_i = round(atan(2^-i) / (2 pi) * 2^B)          (cordic_table.hpp)
//     angle = floor(z / 2^GZ + 1/2) mod 2^WA
//
// Error bounds (derived here, computed by CordicBounds below, asserted by
// tests/fixed/test_fixed_cordic.cpp against measured worst cases):
//
// (1) Angle of the direction bits. Let theta be the exact angle of (x, y),
//     z the angle the bits encode (flip*pi + sum d_i ? a_i : -a_i, a_i =
//     atan 2^-i exactly), and phi_i the angle of the *computed* vector before
//     step i. An exact micro-rotation maps phi to phi - sign(phi) a_i; the
//     rounding of the two shifted terms adds a vector e_i with components in
//     (-1/2, 1/2], |e_i| <= sqrt(2)/2 (e_0 = 0: no shift), which turns the
//     vector by at most delta = asin((sqrt(2)/2) / m), m a lower bound of the
//     length: m = 2^(W-2+G) - (sqrt(2)/2) N K_N (normalised start, minus all
//     rounding vectors, each grown by at most K_N). Decisions use the
//     computed y, so |phi_i| never exceeds a_{i-1} + delta and, for the last
//     exact step, |phi_{N-1} -+ a_{N-1}| <= a_{N-1} (a_{i-1} <= 2 a_i). The
//     perturbations do accumulate between theta and z:
//        |theta - z| <= eps_v = a_{N-1} + (N - 2) delta          [rad]
//     (the residual of the last step plus every perturbation but the last).
// (2) atan2 (turns, output LSB 2^-WA): table words are off by <= 1/2 of
//     2^-B each, the final rounding by <= 1/2 LSB:
//        |angle - theta/(2 pi)| <= eps_v/(2 pi) 2^WA + N 2^-GZ / 2 + 1/2  [LSB]
// (3) Rotation of (A, 0) by the direction bits, against the ideal
//     K_N A e^{i theta}: the exact part is K_N A e^{i z}, off by at most
//     K_N A eps_v; the rounding vectors add at most
//        E_r = (sqrt(2)/2) sum_{i=1}^{N-1} prod_{j=i+1}^{N-1} sqrt(1 + 2^-2j)
//     internal LSBs (2^-G input LSB); the output conversion adds 1/2 LSB per
//     component (round to nearest) or 1 (truncation). In output LSB (same
//     fraction bits as A):
//        |out - K_N A e^{i theta}| <= K_N A_lsb eps_v + E_r 2^-G + q_out
//     where A_lsb is A in LSB and q_out = sqrt(2)/2 for the vector norm with
//     round to nearest (1/2 per component).
//     The design point, 16 iterations and 4 guard bits at 16 bits: eps_v =
//     3.05e-5 + 14 * 2.7e-6 = 6.8e-5 rad, so 2^15 eps_v = 2.2 LSB is the
//     worst case over the angle alone; measured worst cases are well under
//     that (docs/numerics.md has the figures).
#pragma once

#include <cmath>
#include <cstdint>

#include "fixedpoint/complex.hpp"
#include "fixedpoint/cordic_table.hpp"
#include "fixedpoint/lzc.hpp"
#include "fixedpoint/pragma.hpp"
#include "fixedpoint/types.hpp"

namespace nlcwfs { namespace fx {

// The N+1 decisions of a vectoring run: enough to rebuild the angle and to
// rotate any other vector by it.
template <int N>
struct CordicDirections {
  static_assert(N >= 1 && N <= 62, "CORDIC iterations: 1 <= N <= 62");
  bool flip = false;        // pre-rotation by half a turn (x was negative)
  std::uint64_t bits = 0;   // bit i set: step i turned clockwise (y was >= 0)
  constexpr bool d(int i) const { return ((bits >> i) & 1u) != 0; }
  constexpr bool operator==(const CordicDirections& o) const { return flip == o.flip && bits == o.bits; }
};

namespace detail {
// floor(v / 2^i + 1/2), i >= 0: the shift with the carry-in of its adder.
constexpr std::int64_t cordic_shift(std::int64_t v, int i) {
  return i == 0 ? v : (v >> i) + ((v >> (i - 1)) & 1);
}
}  // namespace detail

// Magnitude format of a vectoring result: K_N |(x, y)| < 2.33 * 2^(I-1),
// so two more integer bits than the input, same LSB.
template <class T>
using CordicMagnitude = signed_fixed_like<T, fixed_traits<T>::width + 2, fixed_traits<T>::iwidth + 2>;

template <class T, int N>
struct CordicVectorResult {
  CordicDirections<N> dirs;
  CordicMagnitude<T> magnitude;  // K_N |(x, y)|, rounded half up (0 for (0, 0))
  int shift = 0;                 // normalising left shift applied to x and y
};

template <int N, int G, class T>
constexpr CordicVectorResult<T, N> cordic_vector(const T& x_in, const T& y_in) {
  constexpr int W = fixed_traits<T>::width;
  static_assert(fixed_traits<T>::is_signed, "cordic_vector: x and y must be a signed fixed type");
  static_assert(W >= 2, "cordic_vector: W >= 2");
  static_assert(G >= 0, "cordic_vector: G >= 0");
  static_assert(W + G + 2 <= 63, "cordic_vector: W + G + 2 <= 63 (int64 datapath)");
  NLCWFS_HLS_INLINE
  std::int64_t x = static_cast<std::int64_t>(nlcwfs::raw_bits(x_in));
  std::int64_t y = static_cast<std::int64_t>(nlcwfs::raw_bits(y_in));
  const bool zero = x == 0 && y == 0;
  const int s = zero ? 0 : normalise_shift(x_in, y_in);
  x = shl(x, s + G);
  y = shl(y, s + G);
  if (zero) x = shl(std::int64_t(1), W - 2 + G);
  CordicVectorResult<T, N> r;
  r.shift = s;
  r.dirs.flip = x < 0;
  if (r.dirs.flip) {
    x = -x;
    y = -y;
  }
  for (int i = 0; i < N; ++i) {
    NLCWFS_HLS_UNROLL
    const std::int64_t dx = detail::cordic_shift(y, i);
    const std::int64_t dy = detail::cordic_shift(x, i);
    if (y >= 0) {
      x += dx;
      y -= dy;
      r.dirs.bits |= std::uint64_t(1) << i;
    } else {
      x -= dx;
      y += dy;
    }
  }
  // Back to the input LSB: x / 2^(s+G), rounded half up (x > 0 here).
  const int back = s + G;
  const std::int64_t mag = back == 0 ? x : ((x >> back) + ((x >> (back - 1)) & 1));
  r.magnitude = nlcwfs::from_raw<CordicMagnitude<T>>(zero ? 0 : mag);
  return r;
}

template <int N, int G, class T>
constexpr CordicVectorResult<T, N> cordic_vector(const complex<T>& u) {
  return cordic_vector<N, G>(u.re, u.im);
}

template <int N, int G, class Out, class A>
constexpr complex<Out> cordic_rotate(const A& amplitude, const CordicDirections<N>& dirs,
                                     SaturationCounter* counter = nullptr) {
  constexpr int kWr = fx::storage_bits(fixed_traits<A>::width, fixed_traits<A>::is_signed) + G + 2;
  constexpr int kFrac = fixed_traits<A>::width - fixed_traits<A>::iwidth + G;
  static_assert(G >= 0, "cordic_rotate: G >= 0");
  static_assert(kWr <= 63, "cordic_rotate: amplitude width + G + 2 <= 63 (int64 datapath)");
  NLCWFS_HLS_INLINE
  std::int64_t x = shl(static_cast<std::int64_t>(nlcwfs::raw_bits(amplitude)), G);
  std::int64_t y = 0;
  for (int i = 0; i < N; ++i) {
    NLCWFS_HLS_UNROLL
    const std::int64_t dx = detail::cordic_shift(y, i);
    const std::int64_t dy = detail::cordic_shift(x, i);
    if (dirs.d(i)) {
      x -= dx;
      y += dy;
    } else {
      x += dx;
      y -= dy;
    }
  }
  if (dirs.flip) {
    x = -x;
    y = -y;
  }
  using Internal = signed_fixed_like<Out, kWr, kWr - kFrac>;  // Out's family: quantise<Out> converts it
  return {nlcwfs::quantise<Out>(nlcwfs::from_raw<Internal>(x), counter),
          nlcwfs::quantise<Out>(nlcwfs::from_raw<Internal>(y), counter)};
}

// The angle the direction bits encode, in turns (Angle = signed fixed<WA, 0>).
template <class Angle, int N, int GZ>
constexpr Angle cordic_angle(const CordicDirections<N>& dirs) {
  constexpr int WA = fixed_traits<Angle>::width;
  constexpr int B = WA + GZ;
  static_assert(fixed_traits<Angle>::is_signed && fixed_traits<Angle>::iwidth == 0,
                "cordic_angle: Angle must be a signed fixed<WA, 0> (turns in [-1/2, 1/2))");
  static_assert(GZ >= 0 && B <= 60, "cordic_angle: WA + GZ <= 60");
  constexpr auto table = cordic_angle_table<N, B>();
  NLCWFS_HLS_INLINE
  std::int64_t z = dirs.flip ? -(std::int64_t(1) << (B - 1)) : 0;
  for (int i = 0; i < N; ++i) {
    NLCWFS_HLS_UNROLL
    z += dirs.d(i) ? table[i] : -table[i];
  }
  const std::int64_t rounded = GZ == 0 ? z : ((z >> GZ) + ((z >> (GZ - 1)) & 1));
  return nlcwfs::from_raw<Angle>(rounded);  // from_raw keeps WA bits: the turn wraps
}

// The direction bits of a rotation by a given angle (CORDIC rotation mode,
// the angle path only): z, B-bit turns in [-2^(B-1), 2^(B-1)). Outside a
// quarter turn the half-turn pre-rotation is taken (flip, z -= 1/2 turn);
// then step i turns counter-clockwise (d_i = 1) while z >= 0 and subtracts
// its angle atan(2^-i), else the other way. cordic_rotate(A, dirs) is then
// A K_N e^{i angle} to within the residual z of the last step, and
// cordic_angle<Angle, N, B - WA>(dirs) the angle again. Adds only.
template <int N, int B>
constexpr CordicDirections<N> cordic_directions_of(std::int64_t z) {
  static_assert(B >= 3 && B <= 60, "cordic_directions_of: 3 <= B <= 60");
  constexpr auto table = cordic_angle_table<N, B>();
  constexpr std::int64_t kQuarter = std::int64_t(1) << (B - 2), kHalf = std::int64_t(1) << (B - 1);
  NLCWFS_HLS_INLINE
  CordicDirections<N> d;
  d.flip = z >= kQuarter || z < -kQuarter;
  if (d.flip) z += z >= 0 ? -kHalf : kHalf;
  for (int i = 0; i < N; ++i) {
    NLCWFS_HLS_UNROLL
    const bool ccw = z >= 0;
    if (ccw) d.bits |= std::uint64_t(1) << i;
    z += ccw ? -table[i] : table[i];
  }
  return d;
}

// atan2(y, x) / (2 pi) in turns.
template <class Angle, int N, int G, int GZ, class T>
constexpr Angle cordic_atan2(const T& y, const T& x) {
  return cordic_angle<Angle, N, GZ>(cordic_vector<N, G>(x, y).dirs);
}

#ifndef __SYNTHESIS__
// The bounds of the derivation above, for given widths (host code: tests
// and docs use them; nothing in a datapath does).
struct CordicBounds {
  int w;   // input width of vectoring
  int n;   // iterations
  int g;   // guard bits of the x/y datapath

  // (1) |theta - z| in radians.
  double vector_angle_rad() const {
    const double k = static_cast<double>(cordic_gain(n));
    const double m = std::ldexp(1.0, w - 2 + g) - std::sqrt(0.5) * n * k;
    const double delta = std::asin(std::sqrt(0.5) / m);
    return std::atan(std::ldexp(1.0, -(n - 1))) + (n > 2 ? (n - 2) * delta : 0.0);
  }
  // (2) atan2 error in LSB of a WA-bit angle with GZ accumulator guard bits.
  double atan2_lsb(int wa, int gz) const {
    const double pi = static_cast<double>(cmath::pi());
    return vector_angle_rad() / (2 * pi) * std::ldexp(1.0, wa) + n * std::ldexp(0.5, -gz) + 0.5;
  }
  // E_r of (3) in internal LSBs, for the rotation's own guard bits gr.
  double rotate_rounding_internal() const {
    double sum = 0;
    for (int i = 1; i < n; ++i) {
      double p = 1;
      for (int j = i + 1; j < n; ++j) p *= std::sqrt(1 + std::ldexp(1.0, -2 * j));
      sum += p;
    }
    return std::sqrt(0.5) * sum;
  }
  // Magnitude of vectoring, in input LSB: x_N = |v_N| cos(phi_N), |v_N|
  // within E_r of K_N |v| (the same rounding sum, here at the input's guard
  // bits), |phi_N| <= a_{N-1} + delta, plus the final half-up rounding.
  double magnitude_lsb() const {
    const double k = static_cast<double>(cordic_gain(n));
    const double m = std::ldexp(1.0, w - 2 + g) - std::sqrt(0.5) * n * k;
    const double phi = std::atan(std::ldexp(1.0, -(n - 1))) + std::asin(std::sqrt(0.5) / m);
    const double vmax = std::sqrt(2.0) * std::ldexp(1.0, w - 1);
    return rotate_rounding_internal() * std::ldexp(1.0, -g) + k * vmax * (1 - std::cos(phi)) + 0.5;
  }
  // (3) vector-norm error of the rotation output in output LSB, amplitude
  // a_lsb (in output LSB), rotation guard bits gr, round-to-nearest output.
  double rotate_lsb(double a_lsb, int gr) const {
    const double k = static_cast<double>(cordic_gain(n));
    return k * a_lsb * vector_angle_rad() + rotate_rounding_internal() * std::ldexp(1.0, -gr) + std::sqrt(0.5);
  }
};
#endif  // __SYNTHESIS__

}}  // namespace nlcwfs::fx
