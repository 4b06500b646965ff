// Every parameter of the fixed-point GS kernel, in one place.
//
//   Params<N, DataBits, CoefBits, CordicIters, FwdGrow, InvGrow, VariantUnits, Lanes, OverlapPasses>
//       compile time: sizes of every array, word widths, the FFT scaling
//       schedule, CORDIC depth, the pipeline depth of every unit, whether
//       the GS variant units are built, the number of parallel lanes L
//       (timing only, never values: hls/pass.hpp, hls/banks.hpp;
//       P::WithLanes<L> is any instance with L lanes), and whether a pass
//       starts before the one before has drained (timing only too:
//       P::WithOverlap<true>, hls/pass.hpp). Bad values fail a
//       static_assert that names the parameter and the allowed range. Named instances
//       (DefaultParams<N>, WordSweepParams<N, B>, CordicSweepParams<N, I>,
//       VariantParams<N>, TopParams) are at the end of the struct.
//   KernelConfig
//       run time (the registers a host writes before a frame): number of
//       planes P (<= Params::kMaxPlanes), maximum iterations, detector
//       window, convergence threshold, 1/n_pupil, and with the variant units
//       the pupil-amplitude reset and the relaxation word. The plane ORDER is the
//       order of the transfer tables and of the intensity frames in the
//       input stream (hls/tables.hpp). check() names the first violated rule.
//   Status
//       the 64-bit status word the kernel returns and the RTL reports.
//
// Number formats (all values are the true mathematical values; a "growth"
// moves the binary point, never rescales silently; docs/numerics.md,
// "The hls/ datapath", has the derivations):
//   Data     fixed<W, 1>   frame buffer, |re|, |im| < 1. Amplitudes are at
//                          most 1/2 (A = sqrt(word) 2^-9, word <= 65535; see
//                          hls/reconstruct.hpp, load), so the propagated
//                          estimate has a factor 2 of headroom (intensity 4x)
//                          before it saturates: room for focusing.
//   FwdData<s>  fixed<W, 1 + g_f(s)>   input of forward FFT stage s, g_f(s)
//                          = stages before s that grow (drop an LSB). The
//                          default grows at every stage (1/N scaling): the
//                          forward FFT cannot overflow for |x| < 1, and its
//                          SQNR is the textbook 6.02 W - 4.3 - 10 log10 N.
//   Spectrum = FwdData<log2 N>: X = DFT(x) unnormalised, X/N in [-1, 1).
//   InvData<s>  fixed<W, 1 + g_f(nu) + g_i(s)>  input of inverse stage s.
//                          Default: no growth in the inverse. Safe: a partial
//                          sum of a radix-2 DIT IFFT is an aliased fold of the
//                          output, bounded by N max|x| (hls/fft.hpp).
//   The IFFT output has 1 + nu integer bits and holds N x: its raw bits read
//   as Data are x exactly (the 1/N is the binary point, free).
//   Coef     fixed<Wc, 2>  twiddles and transfer factors: |w| <= 1, and 1.0
//                          itself is exact (with 1 integer bit it would be
//                          1 - 2^-(Wc-1): a gain error of 2^-(Wc-1) per stage,
//                          -85 dB after 7 stages at Wc = 18, as large as the
//                          18-bit rounding noise). Also: |re +- im| <= sqrt 2
//                          < 2, so the pre-sums of a 3-multiplier product fit
//                          the same Wc bits (rtl/nlcwfs_cmul3.sv).
//   Amp      ufixed<Wa, 0> stored amplitude sqrt(word) 2^-9 / K_n (CORDIC
//                          gain folded in), Wa = W - 1: the LSB of Data.
//   Angle    fixed<16, 0>  turns in [-1/2, 1/2), wraps by itself.
// Quantisation: convergent rounding (AP_RND_CONV) everywhere, one rounding
// per FFT stage output (exact sums and products before it); overflow:
// saturation (AP_SAT), every event counted (fixedpoint/saturation.hpp).
//
// Pipeline depths: the C model steps every unit clock by clock with exactly
// these depths (hls/pass.hpp, hls/reconstruct.hpp), hls/cycles.hpp sums them,
// and the RTL (rtl/) has the same registers; docs/architecture.md, "Cycle
// schedule", lists them per stage.
#pragma once

#include <cstdint>

#include "fixedpoint/types.hpp"

#ifndef __SYNTHESIS__
#include <cmath>
#include <stdexcept>
#include <string>
#endif

namespace nlcwfs { namespace hls {

constexpr int log2_exact(int n) {
  int k = 0;
  while ((1 << k) < n) ++k;
  return k;
}
constexpr bool is_pow2(int n) { return n > 0 && (n & (n - 1)) == 0; }
constexpr int popcount_low(std::uint32_t mask, int bits) {
  int c = 0;
  for (int i = 0; i < bits; ++i) c += static_cast<int>((mask >> i) & 1u);
  return c;
}

// Fraction bits of the 1/K_n^2 word of the relaxed replacement (Params::
// InvGain2, hls/relax.hpp; the generator writes it for the RTL).
constexpr int kInvGain2Frac = 18;

// Sentinel for "every stage grows" (the mask then has log2(N) ones).
constexpr std::uint32_t kAllStages = 0xffffffffu;

template <int N_, int DataBits = 18, int CoefBits = 18, int CordicIters = 16, std::uint32_t FwdGrow = kAllStages,
          std::uint32_t InvGrow = 0, bool VariantUnits = false, int Lanes = 1, bool OverlapPasses = false>
struct Params {
  static_assert(is_pow2(N_) && N_ >= 32 && N_ <= 512, "Params: N must be a power of two from 32 to 512");
  static_assert(DataBits >= 8 && DataBits <= 28, "Params: DataBits must be 8..28 (products stay in 64 bits)");
  static_assert(CoefBits >= 8 && CoefBits <= 27, "Params: CoefBits must be 8..27");
  static_assert(CordicIters >= 4 && CordicIters <= 30, "Params: CordicIters must be 4..30");
  static_assert((Lanes == 1 || Lanes == 2 || Lanes == 4 || Lanes == 8 || Lanes == 16) && Lanes <= N_,
                "Params: Lanes must be 1, 2, 4, 8 or 16, and at most N");

  static constexpr int N = N_;
  static constexpr int kLog2N = log2_exact(N_);
  static constexpr int kPixels = N_ * N_;
  static constexpr int W = DataBits;
  static constexpr int Wc = CoefBits;
  static constexpr int Wa = DataBits - 1;  // amplitude word: the LSB of Data
  static constexpr int kCordicIters = CordicIters;
  static constexpr int kCordicGuard = 4;   // x/y guard bits: 16 iterations + 4 guard bits < 2 LSB (docs/numerics.md)
  static constexpr int kAngleBits = 16;    // output angle word, turns
  static constexpr int kAngleGuard = 4;    // angle accumulator guard bits: N/2 * 2^-4 = 0.5 LSB worst case at 16
  static constexpr int kSqrtGuard = 2;     // root bits below the amplitude LSB before the gain multiply
  static constexpr int kGainBits = 18;     // 1/K_n word, ufixed<18, 0>: 2^-19 relative, below 17-bit data
  static constexpr int kMaxPlanes = 8;
  static constexpr int kMaxIterations = 255;  // 8-bit iteration count in the status word
  // The GS variant units of issue 9 (hls/relax.hpp, docs/architecture.md,
  // "The tail unit"): the pupil-amplitude reset and the relaxed amplitude
  // replacement, switched on per frame by KernelConfig. Without them the
  // kernel is the plain loop, clock for clock.
  static constexpr bool kVariantUnits = VariantUnits;
  static constexpr int kRelaxGuard = 4;  // bits below the amplitude LSB of |U| / K_n and of A - |U| / K_n
  // L lanes in lock step, each a row/column engine of one sample per clock
  // (docs/architecture.md, "Lanes"); the load and unload move L words a clock.
  static constexpr int kLanes = Lanes;
  template <int L>
  using WithLanes = Params<N_, DataBits, CoefBits, CordicIters, FwdGrow, InvGrow, VariantUnits, L, OverlapPasses>;
  // Overlapped passes (hls/pass.hpp, docs/architecture.md section 8): the
  // next pass starts as soon as every pixel it reads has been written,
  // instead of after the last write of the pass before. The RTL top's
  // twin is its OverlapPasses parameter (rtl/nlcwfs_top.sv); both default
  // to back to back, kOverlapPasses false.
  static constexpr bool kOverlapPasses = OverlapPasses;
  template <bool O>
  using WithOverlap = Params<N_, DataBits, CoefBits, CordicIters, FwdGrow, InvGrow, VariantUnits, Lanes, O>;

  static constexpr std::uint32_t kFwdGrow =
      FwdGrow == kAllStages ? ((1u << kLog2N) - 1u) : (FwdGrow & ((1u << kLog2N) - 1u));
  static constexpr std::uint32_t kInvGrow = InvGrow & ((1u << kLog2N) - 1u);
  static_assert(FwdGrow == kAllStages || (FwdGrow >> kLog2N) == 0, "Params: FwdGrow has bits above log2(N) stages");
  static_assert((InvGrow >> kLog2N) == 0, "Params: InvGrow has bits above log2(N) stages");
  static_assert(popcount_low(kFwdGrow, kLog2N) + popcount_low(kInvGrow, kLog2N) == kLog2N,
                "Params: the forward and inverse FFT must grow log2(N) stages in total (scale 1/N per pass)");

  // Integer bits grown before forward stage s (s = 0..kLog2N).
  static constexpr int fwd_grown(int s) { return popcount_low(kFwdGrow, s); }
  static constexpr int inv_grown(int s) { return popcount_low(kInvGrow, s); }

  template <int I>
  using Word = nlcwfs::fixed<W, I, AP_RND_CONV, AP_SAT>;
  using Data = Word<1>;
  template <int s>
  using FwdData = Word<1 + fwd_grown(s)>;
  using Spectrum = FwdData<kLog2N>;
  template <int s>
  using InvData = Word<1 + fwd_grown(kLog2N) + inv_grown(s)>;
  using InvOut = InvData<kLog2N>;  // holds N x: 1 + log2 N integer bits
  static_assert(fixed_traits<InvOut>::iwidth == 1 + kLog2N, "IFFT output must be N x");
  using Coef = nlcwfs::fixed<Wc, 2, AP_RND_CONV, AP_SAT>;
  using Amp = nlcwfs::ufixed<Wa, 0, AP_RND_CONV, AP_SAT>;
  using Gain = nlcwfs::ufixed<kGainBits, 0, AP_RND_CONV, AP_SAT>;
  // 1/K_n^2 = 0.3688 < 1/2: 17 bits with 18 fraction bits (fits the 18-bit
  // signed port of a DSP48E2 multiplier), turns the vectoring magnitude
  // K_n |U| into |U| / K_n, the stored amplitude's units.
  using InvGain2 = nlcwfs::ufixed<17, -1>;
  // |U| / K_n with kRelaxGuard guard bits (< 0.86: no integer bit).
  using MagAmp = nlcwfs::ufixed<Wa + kRelaxGuard, 0, AP_RND_CONV, AP_SAT>;
  using Angle = nlcwfs::fixed<kAngleBits, 0>;  // wraps: 2 pi = 1 turn = 2^16 LSB
  // Detector word read as an intensity in [0, 1/4): word * 2^-18, so that
  // sqrt gives sqrt(word) 2^-9 < 1/2 directly (no scaling step).
  using Intensity = nlcwfs::ufixed<16, -2>;

  // Pipeline depths (clocks) beyond the one register every process has.
  // kMulLatency: a DSP48 multiply with input, product and sum registers; the
  // transfer multiply, every SDF stage with a real twiddle multiplier
  // (has_multiplier below), and the square root's gain multiply have it.
  static constexpr int kMulLatency = 3;
  // SDF stages whose delay length L >= 4 multiply by non-trivial twiddles;
  // L = 2 and L = 1 use only 1 and -i (DIF) or 1 and +i (DIT): a swap and a
  // negation, no multiplier, no extra latency.
  static constexpr bool has_multiplier(int len) { return len >= 4; }
  static constexpr int kTwiddleStages = kLog2N >= 2 ? kLog2N - 2 : 0;  // per transform
  // The tail: normalise + flip, CordicIters vectoring steps, CordicIters
  // rotation steps, output conversion, mode select.
  // With the variant units, the relaxed amplitude adds kRelaxLatency before
  // the rotation (hls/relax.hpp): the magnitude's denormalising shift, the
  // multiply by 1/K_n^2, the multiply by r (A - |U|/K_n on its pre-adder),
  // the sum with its rounding and clamp.
  static constexpr int kRelaxLatency = VariantUnits ? 2 * kMulLatency + 2 : 0;
  static constexpr int kTailLatency = 2 * CordicIters + 3 + kRelaxLatency;
  // Amplitude square root of the load: one non-restoring stage per root bit
  // (a 16-bit word read as ufixed<16,-2>, rooted to Wa + kSqrtGuard bits:
  // radicand 2 (Wa + kSqrtGuard) bits, fixedpoint/sqrt.hpp), then the gain
  // multiply, then the output conversion.
  static constexpr int kSqrtRootBits = Wa + kSqrtGuard;
  static constexpr int kSqrtLatency = kSqrtRootBits + kMulLatency + 1;
  // Start amplitude a0 (once per frame, serial, no DSP): the mean takes one
  // partial product per bit of the 41-bit 1/n_pupil word, the root one cycle
  // per root bit (Wa: the mean's 2 Wa radicand bits) plus one for the
  // remainder test and the rounding.
  static constexpr int kMeanLatency = 41;
  static constexpr int kA0RootBits = Wa;
  static constexpr int kA0Latency = kA0RootBits + 1;
  // With the variant units: a0 / K_n for the pupil-amplitude reset, a serial
  // multiply by the 1/K_n word (one partial product per bit) and a rounding.
  static constexpr int kA0GainLatency = VariantUnits ? kGainBits + 1 : 0;
  // Unload: one clock of phase-memory read before the first word.
  static constexpr int kUnloadLatency = 1;
  // The tilt start (variant units; hls/tilt.hpp, docs/architecture.md
  // section 4, "The tilt start"). After the load, per plane and axis, one
  // serial restoring division of the first moment by the plane's sum (a
  // centroid of kTiltCentroidFrac fraction bits: |c| <= N/2, so
  // kLog2N + kTiltCentroidFrac quotient bits, one a clock), one clock to
  // take the operands and one to multiply by the plane's weight and add:
  // kTiltStepClocks each, 2 P of them. The first row pass of the frame then
  // reads its samples through the rotator: the angle, its rounding and the
  // half-turn choice, kTiltIters rotation steps, the negation and the output
  // conversion, kTiltLatency clocks that pass alone adds. A start needs no
  // more than kTiltIters = CordicIters / 2 steps (an angle within
  // atan(2^-7) = 0.0012 turn at 16, the length K_8 / K_16 = 1 - 1.1e-5 of
  // a0): half the rotator's adders.
  static constexpr int kTiltCentroidFrac = 16;
  static constexpr int kTiltQuotientBits = kLog2N + kTiltCentroidFrac;
  static constexpr int kTiltStepClocks = kTiltQuotientBits + 2;
  static constexpr int kTiltIters = CordicIters / 2 >= 1 ? CordicIters / 2 : 1;
  static constexpr int kTiltLatency = VariantUnits ? kTiltIters + 4 : 0;
};

// Named instances: a positional list such as Params<64, 18, 18, 8> is easy to
// misread; code names what an instance is for.
template <int N>
using DefaultParams = Params<N>;  // 18-bit data and coefficients, 16 CORDIC iterations
template <int N, int Bits>
using WordSweepParams = Params<N, Bits, Bits>;  // data = coefficient width (compare --sweep-bits)
template <int N, int Iters>
using CordicSweepParams = Params<N, 18, 18, Iters>;  // CORDIC depth at the default widths
template <int N, int DataBits, int CoefBits>
using WordParams = Params<N, DataBits, CoefBits>;  // data and coefficient widths chosen apart
// The default widths with the GS variant units (pupil-amplitude reset, relaxed replacement).
template <int N>
using VariantParams = Params<N, 18, 18, 16, kAllStages, 0, true>;
using TopParams = VariantParams<128>;  // the synthesis top, hls/top.cpp: the default method needs the variant units

// ---------------------------------------------------------------- config --
// Convergence threshold and 1/n_pupil are generated words (hls/gen/).
enum class ConfigRule { ok, planes, max_iter, crop, n_pupil, inv_npupil, relax, escape, tilt, no_variant_units };

struct KernelConfig {
  int planes = 0;                // P, 1..kMaxPlanes
  int max_iter = 20;             // 1..kMaxIterations
  int crop_lo = 0, crop_hi = 0;  // detector window: rows and columns [lo, hi)
  std::uint64_t tol_sq_n = 0;    // stop when sum over the pupil of (angle change in LSB)^2 < this
  std::uint64_t inv_npupil = 0;  // 1/n_pupil, kInvNpupilFrac fraction bits (41-bit word)
  int n_pupil = 0;
  // GS variants (issue 9), only on kernels with Params::kVariantUnits:
  // the pupil amplitude reset to a0 in every support pass, and the
  // relaxation r of the amplitude replacement |U| + r (A - |U|), an unsigned
  // Q1.16 word (kRelaxFrac fraction bits, 1..2^17-1: r in (0, 2); 2^16 is
  // r = 1, the plain projection; 1.3 is 85197, 1.30000305).
  bool pupil_amplitude = false;
  std::uint32_t relax = kRelaxOne;
  // The escape relaxation (docs/results.md, "The tilt start and the escape
  // relaxation"; GsConfig::escape_ratio): relax_escape != 0 runs loop k >= 3
  // at this Q1.16 word instead of `relax` when the metric of loop k - 1
  // exceeds the metric of loop k - 2 shifted right by escape_shift (the
  // metric is a sum of squares, so the change ratio q is 2^(-escape_shift/2):
  // 2 is q = 0.5). 0: off. The RTL's registers RELAX_ESC and ESC_SHIFT
  // (rtl/nlcwfs_frame_ctrl.sv).
  std::uint32_t relax_escape = 0;
  int escape_shift = 2;  // 0..63
  // The tilt start (docs/architecture.md section 4, "The tilt start";
  // GsConfig::start, hls/tilt.hpp): the first pass reads a0 e^{i 2 pi
  // (g_x (c - N/2) + g_y (r - N/2))} on the pupil instead of a0, with the
  // slopes g = sum_p tilt_weight[p] centroid_p of the planes' intensity
  // centroids in the detector window. tilt_weight[p], turns per pixel^2
  // with kTiltWeightFrac fraction bits, |word| < 2^kTiltWeightBits (host:
  // dx^2 (z_p - z_mean) / (lambda sum (z - z_mean)^2), tilt_weight_word).
  bool tilt_start = false;
  std::int64_t tilt_weight[8] = {0, 0, 0, 0, 0, 0, 0, 0};

  static constexpr int kInvNpupilFrac = 40;
  static constexpr std::uint64_t kInvNpupilMax = (std::uint64_t(1) << (kInvNpupilFrac + 1)) - 1;
  static constexpr int kRelaxFrac = 16;
  static constexpr std::uint32_t kRelaxOne = std::uint32_t(1) << kRelaxFrac;
  static constexpr std::uint32_t kRelaxMax = (std::uint32_t(1) << (kRelaxFrac + 1)) - 1;
  static constexpr int kTiltWeights = 8;  // >= every Params::kMaxPlanes (hls/tilt.hpp asserts it)
  static constexpr int kTiltWeightFrac = 40;
  static constexpr int kTiltWeightBits = 38;  // |weight| < 2^-2 turn per pixel^2: the product with a centroid fits 63 bits
  static constexpr bool tilt_weight_fits(std::int64_t w) {
    return w < (std::int64_t(1) << kTiltWeightBits) && w > -(std::int64_t(1) << kTiltWeightBits);
  }
  constexpr bool tilt_weights_ok() const {
    for (int p = 0; p < kTiltWeights; ++p)
      if (!tilt_weight_fits(tilt_weight[p])) return false;
    return true;
  }
  constexpr bool variant_in_use() const {
    return pupil_amplitude || relax != kRelaxOne || relax_escape != 0 || tilt_start;
  }

  // The first violated rule (ConfigRule::ok if none). n: the kernel's N;
  // max_planes, max_iters, variant_units: Params::kMaxPlanes /
  // kMaxIterations / kVariantUnits. The kernel turns a violation into the
  // status bit `bad_config` (no frame is run); the host throws the message
  // of validate().
  constexpr ConfigRule check(int n, int max_planes, int max_iters, bool variant_units = false) const {
    return (planes < 1 || planes > max_planes)                 ? ConfigRule::planes
           : (max_iter < 1 || max_iter > max_iters)            ? ConfigRule::max_iter
           : (crop_lo < 0 || crop_hi > n || crop_lo >= crop_hi) ? ConfigRule::crop
           : (n_pupil < 1 || n_pupil > n * n)                  ? ConfigRule::n_pupil
           : (inv_npupil == 0 || inv_npupil > kInvNpupilMax)   ? ConfigRule::inv_npupil
           : (relax == 0 || relax > kRelaxMax)                 ? ConfigRule::relax
           : (relax_escape > kRelaxMax || escape_shift < 0 || escape_shift > 63) ? ConfigRule::escape
           : !tilt_weights_ok()                                ? ConfigRule::tilt
           : (variant_in_use() && !variant_units)              ? ConfigRule::no_variant_units
                                                               : ConfigRule::ok;
  }
  template <class P>
  constexpr ConfigRule check_for() const {
    return check(P::N, P::kMaxPlanes, P::kMaxIterations, P::kVariantUnits);
  }

#ifndef __SYNTHESIS__
  // Throws std::invalid_argument naming the bad value and what is allowed.
  void validate(int n, int max_planes, int max_iters, bool variant_units = false) const {
    switch (check(n, max_planes, max_iters, variant_units)) {
      case ConfigRule::ok: return;
      case ConfigRule::planes:
        throw std::invalid_argument("hls kernel: planes = " + std::to_string(planes) + ": allowed 1.." +
                                    std::to_string(max_planes));
      case ConfigRule::max_iter:
        throw std::invalid_argument("hls kernel: max_iter = " + std::to_string(max_iter) + ": allowed 1.." +
                                    std::to_string(max_iters) + " (8-bit iteration count)");
      case ConfigRule::crop:
        throw std::invalid_argument("hls kernel: detector window [" + std::to_string(crop_lo) + ", " +
                                    std::to_string(crop_hi) + "): allowed 0 <= lo < hi <= N = " + std::to_string(n));
      case ConfigRule::n_pupil:
        throw std::invalid_argument("hls kernel: n_pupil = " + std::to_string(n_pupil) + ": allowed 1..N^2 = " +
                                    std::to_string(n * n));
      case ConfigRule::inv_npupil:
        throw std::invalid_argument("hls kernel: inv_npupil = " + std::to_string(inv_npupil) +
                                    ": the 1/n_pupil word must be 1..2^41-1");
      case ConfigRule::relax:
        throw std::invalid_argument("hls kernel: relax word = " + std::to_string(relax) +
                                    ": allowed 1..2^17-1 (Q1.16, r in (0, 2))");
      case ConfigRule::escape:
        throw std::invalid_argument("hls kernel: escape relax word = " + std::to_string(relax_escape) +
                                    ", escape shift = " + std::to_string(escape_shift) +
                                    ": allowed a word 0 (off) or 1..2^17-1 and a shift 0..63");
      case ConfigRule::tilt:
        for (int p = 0; p < kTiltWeights; ++p)
          if (!tilt_weight_fits(tilt_weight[p]))
            throw std::invalid_argument("hls kernel: tilt weight " + std::to_string(p) + " = " +
                                        std::to_string(tilt_weight[p]) + ": allowed |word| < 2^" +
                                        std::to_string(kTiltWeightBits) + " (" + std::to_string(kTiltWeightFrac) +
                                        " fraction bits: a weight below 1/4 turn per pixel^2)");
        return;
      case ConfigRule::no_variant_units:
        throw std::invalid_argument(std::string("hls kernel: ") +
                                    (pupil_amplitude    ? std::string("pupil_amplitude")
                                     : tilt_start        ? std::string("tilt start")
                                     : relax_escape != 0 ? "escape relax word = " + std::to_string(relax_escape)
                                                         : "relax word = " + std::to_string(relax)) +
                                    ": this kernel has no GS variant units (Params::kVariantUnits); allowed: "
                                    "pupil_amplitude off, relax = 2^16 (r = 1), escape relax word 0 and the "
                                    "flat start");
    }
  }
  template <class P>
  void validate_for() const {
    validate(P::N, P::kMaxPlanes, P::kMaxIterations, P::kVariantUnits);
  }
  // The Q1.16 word of a relaxation r (nearest); throws outside (0, 2) or
  // where r rounds to 0.
  static std::uint32_t relax_word(double r) {
    const double w = std::nearbyint(r * double(kRelaxOne));
    if (!(r > 0.0 && r < 2.0) || w < 1.0 || w > double(kRelaxMax))
      throw std::invalid_argument("hls kernel: amplitude relaxation = " + std::to_string(r) +
                                  ": allowed (0, 2), in steps of 2^-16");
    return static_cast<std::uint32_t>(w);
  }
  // The escape ratio q as the shift s of escape_shift: the metric is a sum
  // of squares, so q^2 = 2^-s; throws unless q = 2^(-s/2), s = 0..63.
  static int escape_shift_of(double q) {
    const double s = -2.0 * std::log2(q), r = std::nearbyint(s);
    if (!(q > 0.0 && q <= 1.0) || std::abs(s - r) > 1e-9 || r > 63.0)
      throw std::invalid_argument("hls kernel: escape ratio = " + std::to_string(q) +
                                  ": the kernel compares the metric with the last one shifted right by s bits; "
                                  "allowed q = 2^(-s/2), s = 0..63 (1, 0.70710678, 0.5, 0.35355339, 0.25, ...)");
    return static_cast<int>(r);
  }
  // The weight word of w turns per pixel^2 (nearest); throws where it does
  // not fit kTiltWeightBits.
  static std::int64_t tilt_weight_word(double w) {
    const double x = std::nearbyint(std::ldexp(w, kTiltWeightFrac));
    if (!(std::abs(x) < std::ldexp(1.0, kTiltWeightBits)))
      throw std::invalid_argument("hls kernel: tilt weight = " + std::to_string(w) +
                                  " turns per pixel^2: allowed |w| < 2^-2 (the planes are too close to the pupil "
                                  "for the centroid slope's word)");
    return static_cast<std::int64_t>(x);
  }
#endif
};

// ---------------------------------------------------------------- status --
// Status word, 64 bits, the same in the C model and the RTL:
//   [7:0]   iterations run
//   [8]     converged (the metric fell below tol_sq_n)
//   [9]     sticky saturation flag (any saturation event in the frame)
//   [10]    short plane: TLAST came before the plane's last word
//   [11]    long plane: the plane's last word came without TLAST
//   [12]    bad configuration: KernelConfig::check failed, no frame was run
//   [13]    start while busy (RTL only: a start pulse during a frame, ignored)
//   [31:14] zero
//   [63:32] saturation count, sticks at 2^32-1
// A frame with a framing or configuration error stops without running the
// loop and writes no phase word; its status holds only the error bits.
struct Status {
  int iterations = 0;
  bool converged = false;
  std::uint32_t saturations = 0;
  bool short_plane = false;
  bool long_plane = false;
  bool bad_config = false;
  bool start_while_busy = false;

  constexpr bool framing_error() const { return short_plane || long_plane; }
  constexpr std::uint64_t pack() const {
    return (std::uint64_t(iterations) & 0xffu) | (std::uint64_t(converged) << 8) |
           (std::uint64_t(saturations != 0) << 9) | (std::uint64_t(short_plane) << 10) |
           (std::uint64_t(long_plane) << 11) | (std::uint64_t(bad_config) << 12) |
           (std::uint64_t(start_while_busy) << 13) | (std::uint64_t(saturations) << 32);
  }
  static constexpr Status unpack(std::uint64_t w) {
    Status s;
    s.iterations = static_cast<int>(w & 0xffu);
    s.converged = ((w >> 8) & 1u) != 0;
    s.short_plane = ((w >> 10) & 1u) != 0;
    s.long_plane = ((w >> 11) & 1u) != 0;
    s.bad_config = ((w >> 12) & 1u) != 0;
    s.start_while_busy = ((w >> 13) & 1u) != 0;
    s.saturations = static_cast<std::uint32_t>(w >> 32);
    return s;
  }
};

}}  // namespace nlcwfs::hls
