// Streaming radix-2 single-path delay-feedback (R2SDF) FFT stages, one
// sample per clock:
//
//   DifStage<P, s>  forward, decimation in frequency, natural-order input,
//                   stage s = 0..nu-1 pairs samples L = N/2^(s+1) apart;
//                   after all nu stages the spectrum comes out BIT-REVERSED.
//   DitStage<P, s>  inverse, decimation in time, BIT-REVERSED input, stage s
//                   pairs samples L = 2^s apart; natural-order output.
//
// Why DIF -> multiply -> DIT with no reorder buffer (docs/architecture.md, "Hardware architecture"): the
// transfer factor H(f) is a pointwise multiply, so it does not care about the
// order of the bins; multiplying the bit-reversed DIF output by a table that
// the generator stores in bit-reversed order (hls/tables.hpp) gives exactly
// what the DIT inverse wants as input. A natural-order pipeline would need an
// N-word reorder buffer and N clocks of latency per transform (two per pass);
// this arrangement needs neither, and its total delay-line memory is the
// SDF's own 2 (N - 1) words.
//
// Each stage (group of 2L samples):
//   first half  (p < L):  store x in the delay line, emit what the line held
//                         (the difference output of the previous group);
//   second half (p >= L): u = stored sample, v = x:
//       DIF: emit Q(u + v),            store Q((u - v) w),  w = W_N^(j 2^s)
//       DIT: t = v w,  emit Q(u + t),  store Q(u - t),      w = conj W_N^(j 2^(nu-1-s))
//   with j = p - L and W_N^k = exp(-2 pi i k / N) from the twiddle table
//   (k < N/2). Latency L samples: the first L outputs of a pass are junk,
//   and at least L zero junk tokens after a pass's last flush the line
//   (hls/pass.hpp). Sums and products are exact (fixedpoint/complex.hpp:
//   full-precision formats); Q is the ONE rounding of the stage: convergent
//   rounding into the stage's output type, saturating, counted.
//
// Bit growth (types from hls/params.hpp, Word<I> = fixed<W, I>):
//   DIF input FwdData<s> = Word<I>; u + v and u - v: Word<I>+Word<I> ->
//   fixed<W+1, I+1> exact; (u - v) w: fixed<W+1+Wc, I+3> exact (Coef has 2
//   integer bits). Output FwdData<s+1> = Word<I + grow_s>: grow_s = 1 keeps
//   the value and drops the LSB (no overflow possible for |u|, |v| below half
//   the range: |u +- v| <= 2 max), grow_s = 0 keeps the LSB and saturates.
//   DIT: t = v w: fixed<W+Wc, I+2>; u +- t: fixed<W+Wc+1, I+3>; output as
//   above. With no growth in the inverse (the default), no partial sum can
//   exceed the output bound: after stage s a DIT value is a 2^(s+1)-point
//   sub-IDFT of the decimated spectrum X[r + m N/2^(s+1)], which equals
//   2^(s+1) times a fold of x over N/2^(s+1) aliases times a phase, so its
//   magnitude is <= N max|x|: the same bound as the final output N x.
// Storage: the delay line holds the stage input in the first half and the
// stored output in the second; in hardware both are W-bit words of one
// L x 2W RAM (or shift register); the C model keeps two typed arrays.
#pragma once

#include "fixedpoint/complex.hpp"
#include "fixedpoint/pragma.hpp"
#include "fixedpoint/types.hpp"
#include "hls/params.hpp"
#include "hls/token.hpp"

namespace nlcwfs { namespace hls {

template <class P>
using CoefC = fx::complex<typename P::Coef>;

// The single-path delay-feedback control both stage kinds share: the L-word
// delay line, the position in the group of 2L samples and the latency count.
// First half: store x, emit what the line held. Second half: the stage's
// butterfly, Stage::butterfly(u, v, j, twiddle, y, stored, sat), emits y and
// leaves `stored` in the line. Only the butterfly tells DIF from DIT.
//
// Tagged tokens (hls/token.hpp): the stage is a pure delay of L tokens, so
// the tag of an output is the tag of the input L tokens earlier, kept beside
// the word in the delay line. A token tagged `first` restarts the group
// count: a pass's lines start a group wherever the pass before ended, which
// lets the next pass follow after a gap that is not a multiple of the line
// (docs/architecture.md, "Overlapped passes"). The first L outputs after a
// restart are junk, emitted as zero: the line may still hold words of the
// pass before that were already emitted, and a junk word must be zero so
// that it can never saturate downstream. The pass before must have left
// the line by then: at least L tokens between its last and the next pass's
// first.
template <class P, class Stage, class InC, class OutC, int Len>
class SdfStage {
 public:
  static constexpr int L = Len;
  using In = InC;
  using Out = OutC;
  // Pipeline depth behind this stage beyond its one register: the twiddle
  // multiplier's (hls/params.hpp has_multiplier; the RTL keeps the multiply
  // out of the delay-line feedback, rtl/nlcwfs_sdf_dif.sv, so it pipelines).
  static constexpr int kExtraLatency = P::has_multiplier(Len) ? P::kMulLatency : 0;

  void reset() {
    pos_ = 0;
    seen_ = 0;
  }

  // Consume one tagged token, emit one: `ty` is the output's tag (junk, not
  // real, for the first L outputs after a restart).
  void process(const In& x, const Tag& t, const CoefC<P>* twiddle, Out& y, Tag& ty, SaturationCounter* sat) {
    NLCWFS_HLS_INLINE
    if (t.first) reset();
    if (pos_ < L) {
      if (seen_ >= L) {
        y = dly_d_[pos_];
        ty = tag_d_[pos_];
      } else {
        y = Out();
        ty = Tag();
      }
      dly_u_[pos_] = x;
      tag_u_[pos_] = t;
    } else {
      const int j = pos_ - L;
      const In u = dly_u_[j];
      Stage::butterfly(u, x, j, twiddle, y, dly_d_[j], sat);
      ty = tag_u_[j];
      tag_d_[j] = t;
    }
    pos_ = (pos_ + 1) & (2 * L - 1);
    if (seen_ < L) ++seen_;
  }

  // Untagged use (one line or one pass from reset, tests and host tools):
  // consume one sample; returns true when `y` is a valid output.
  bool process(const In& x, const CoefC<P>* twiddle, Out& y, SaturationCounter* sat) {
    NLCWFS_HLS_INLINE
    Tag t;
    t.real = true;
    Tag ty;
    process(x, t, twiddle, y, ty, sat);
    return ty.real;
  }

 private:
  In dly_u_[L];
  Out dly_d_[L];
  Tag tag_u_[L];
  Tag tag_d_[L];
  int pos_ = 0;
  int seen_ = 0;
};

template <class P, int s>
class DifStage : public SdfStage<P, DifStage<P, s>, fx::complex<typename P::template FwdData<s>>,
                                 fx::complex<typename P::template FwdData<s + 1>>, (P::N >> (s + 1))> {
 public:
  static constexpr int L = P::N >> (s + 1);
  static_assert(s >= 0 && s < P::kLog2N, "DifStage: 0 <= s < log2 N");
  using InW = typename P::template FwdData<s>;
  using OutW = typename P::template FwdData<s + 1>;
  using In = fx::complex<InW>;
  using Out = fx::complex<OutW>;

  // u = stored sample, v = x, j = p - L: y = Q(u + v), stored = Q((u - v) w).
  static void butterfly(const In& u, const In& v, int j, const CoefC<P>* twiddle, Out& y, Out& stored,
                        SaturationCounter* sat) {
    NLCWFS_HLS_INLINE
    const auto sum = u + v;
    const auto diff = u - v;
    // w = W_N^0 = 1 exactly (Coef holds 1.0): the product is diff itself
    // (the same bits the multiplier would give, without it). L = 1: j = 0.
    if (L == 1 || j == 0)
      stored = fx::quantise_complex<OutW>(diff, sat);
    else
      stored = fx::quantise_complex<OutW>(fx::cmul4(diff, twiddle[j << s]), sat);
    y = fx::quantise_complex<OutW>(sum, sat);
  }
};

template <class P, int s>
class DitStage : public SdfStage<P, DitStage<P, s>, fx::complex<typename P::template InvData<s>>,
                                 fx::complex<typename P::template InvData<s + 1>>, (1 << s)> {
 public:
  static constexpr int L = 1 << s;
  static_assert(s >= 0 && s < P::kLog2N, "DitStage: 0 <= s < log2 N");
  using InW = typename P::template InvData<s>;
  using OutW = typename P::template InvData<s + 1>;
  using In = fx::complex<InW>;
  using Out = fx::complex<OutW>;

  // u = stored sample, v = x, j = p - L: t = v w, y = Q(u + t), stored = Q(u - t).
  static void butterfly(const In& u, const In& v, int j, const CoefC<P>* twiddle, Out& y, Out& stored,
                        SaturationCounter* sat) {
    NLCWFS_HLS_INLINE
    if (L == 1 || j == 0) {  // w = 1 exactly
      y = fx::quantise_complex<OutW>(u + v, sat);
      stored = fx::quantise_complex<OutW>(u - v, sat);
    } else {
      const auto t = fx::cmul4(v, fx::conj(twiddle[j << (P::kLog2N - 1 - s)]));
      y = fx::quantise_complex<OutW>(u + t, sat);
      stored = fx::quantise_complex<OutW>(u - t, sat);
    }
  }
};

}}  // namespace nlcwfs::hls
