// One pass over the N x N frame buffer: every row (or every column) is read,
// forward FFT'd, multiplied by the 1-D transfer factor, inverse FFT'd, passed
// through the tail unit (hls/tail.hpp), and written back to the address it was
// read from. The next pass reads in the other order: one corner turn per
// pass, one buffer (docs/architecture.md, "Hardware architecture"). A write
// never overtakes the read of the same address: each address is read once,
// and written a pipeline delay later.
//
// Process chain, one sample per clock, one pipeline register (Link) between
// processes:
//   reader -> DIF_0 .. DIF_{nu-1} -> MUL -> DIT_0 .. DIT_{nu-1} -> TAIL -> writer
// L = Params::kLanes such chains run in lock step (docs/architecture.md,
// "Lanes"): lane l takes lines l, l + L, l + 2L, ... (hls/banks.hpp
// LanePixel, the order of rtl/nlcwfs_pass_seq.sv), and every memory word is
// addressed through the bank map (hls/banks.hpp), in which the L lanes of a
// clock hit L distinct banks. A line is transformed by one lane alone and the
// per-lane sums are integer sums, so L changes the clocks, never the values.
// Each lane's reader emits N^2/L samples then 2 (N - 1) zero flush tokens, the total
// SDF delay: each SDF stage drops its first L outputs, so the writer gets
// exactly the N^2 results. MUL, the twiddle stages and TAIL have extra
// pipeline depths (kMulLatency, SdfStage::kExtraLatency, kTailLatency in
// hls/params.hpp), modelled by LatencyLine.
//
// Schedule: ONE pipelined loop (II = 1), one iteration per clock, that steps
// every process once, from the writer back to the reader, so a word put in
// clock t is taken in clock t + 1. This is the RTL's structure register for
// register (rtl/), which is why it is not a DATAFLOW region of free-running
// processes: the clock count of a pass is then exact (hls/cycles.hpp has the
// formula; tests/hls and the RTL benches assert the two are equal). A
// schedule error shows up as a link overflow/underflow report (hls/stream.hpp)
// or as a pass that does not finish within its cycle budget, reported instead
// of looping (host only).
#pragma once

#include <cstdint>

#include "fixedpoint/complex.hpp"
#include "fixedpoint/pragma.hpp"
#include "fixedpoint/saturation.hpp"
#include "hls/banks.hpp"
#include "hls/cycles.hpp"
#include "hls/latency_line.hpp"
#include "hls/params.hpp"
#include "hls/sdf_chain.hpp"
#include "hls/stream.hpp"
#include "hls/tables.hpp"
#include "hls/tail.hpp"
#include "hls/tilt.hpp"

#ifndef __SYNTHESIS__
#include <stdexcept>
#include <string>
#endif

namespace nlcwfs {
namespace hls {

struct PassSpec {
  bool columns = false;    // read/write in column order (else row order)
  int step = 0;            // transfer table index
  TailMode mode = TailMode::plain;
  int plane = 0;           // amplitude plane (replace)
  bool from_init = false;  // read the initial field (a0 on the pupil) instead of the buffer
};

// Everything a pass reads besides the frame buffer.
template <class P>
struct PassInputs {
  const CoefC<P>* twiddle = nullptr;   // N/2 words
  const CoefC<P>* transfer = nullptr;  // this step's N words, bit-reversed bins
  const std::uint8_t* pupil = nullptr;
  int crop_lo = 0, crop_hi = 0;
  typename P::Data a0 = typename P::Data(0);
  // The GS variants (Params::kVariantUnits; hls/tail.hpp).
  bool pupil_amplitude = false;
  typename P::Amp a0_gain = typename P::Amp(0);
  std::uint32_t relax = KernelConfig::kRelaxOne;
  bool tilt = false;      // from_init reads a0 e^{i tilt} through the rotator (hls/tilt.hpp)
  TiltSlope tilt_slope;
};

// The pass inputs of transfer step `step` from a whole table set.
template <class P>
PassInputs<P> pass_inputs(const Tables<P>& t, int step, const typename P::Data& a0 = typename P::Data(0)) {
  PassInputs<P> in;
  in.twiddle = t.twiddle;
  in.transfer = t.transfer[step];
  in.pupil = t.pupil;
  in.crop_lo = t.config.crop_lo;
  in.crop_hi = t.config.crop_hi;
  in.a0 = a0;
  in.pupil_amplitude = t.config.pupil_amplitude;
  in.relax = t.config.relax;
  return in;
}

template <class P>
class PassEngine {
 public:
  using Data = typename P::Data;
  using DataC = fx::complex<Data>;
  static constexpr int kNu = P::kLog2N;
  static constexpr int kN = P::N;
  static constexpr int kL = P::kLanes;
  static constexpr long kSamples = long(P::kPixels) / kL;  // tokens per lane that carry a pixel
  // Clocks of one pass, one loop iteration each: the cycle model's pass at
  // this N, L and these latencies (hls/cycles.hpp), a constant of the
  // template parameters, so the pass loop's LOOP_TRIPCOUNT (HLS accepts a
  // constexpr there) gives the tool's latency report the right count at
  // every L. The tests assert it equals the clocks the loop runs.
  static constexpr int kPassClocks = static_cast<int>(CycleModel::of<P>(1).pass());
  using Banks = BanksOf<P>;

#ifndef __SYNTHESIS__
  // Host only: the clock (1-based, within the pass) in which each pixel
  // (row * N + col) is read and written, for the overlap analysis of
  // docs/architecture.md section 8 (tests/hls/test_hls_overlap.cpp).
  struct AccessClocks {
    long* read;   // N^2 entries
    long* write;  // N^2 entries
  };
  void record_access(AccessClocks* a) { access_ = a; }
#endif

  // Runs one pass; returns its clock count. `metric` (support mode) receives
  // the sum over the pupil of the squared angle change, in angle LSB^2.
  long run(const PassSpec& spec, const PassInputs<P>& in, Memories<P>& mem, SaturationCounter& sat_out,
           std::uint64_t& metric) {
    reset();
    // One counter and one metric accumulator per lane (registers), summed at
    // the end of the pass: 64-bit integer sums that cannot wrap (at most 2^32
    // events; the metric is < N^2 2^30 <= 2^48), so the sum, and every bit of
    // the result, is the same for every L.
    SaturationCounter sat[kL];
    std::uint64_t acc[kL];
    NLCWFS_HLS_PRAGMA(HLS ARRAY_PARTITION variable = sat complete)
    NLCWFS_HLS_PRAGMA(HLS ARRAY_PARTITION variable = acc complete)
    for (int l = 0; l < kL; ++l) acc[l] = 0;
    const long tokens = kSamples + 2 * (kN - 1);
    // The lanes run in lock step: one set of token counters drives them all.
    long read = 0, written = 0, clocks = 0, mul_count = 0, tail_count = 0;
    TailContext<P> tc;
    tc.mode = spec.mode;
    tc.crop_lo = in.crop_lo;
    tc.crop_hi = in.crop_hi;
    tc.amp = mem.amp[spec.plane];
    tc.pupil = in.pupil;
    tc.phase = mem.phase;
    tc.pupil_amplitude = in.pupil_amplitude;
    tc.a0_gain = in.a0_gain;
    tc.relax = in.relax;
    // The frame's first pass with the tilt start reads through the rotator.
    const bool rotator = P::kVariantUnits && spec.from_init && in.tilt;
#ifndef __SYNTHESIS__
    const long budget = kPassClocks + (rotator ? P::kTiltLatency : 0) + 16;
#endif
  NLCWFS_HLS_LOOP(pass_loop)
    while (written < kSamples) {
      NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
      NLCWFS_HLS_PRAGMA(HLS LOOP_TRIPCOUNT min = kPassClocks max = kPassClocks)
      // The writer writes the address the reader read about a pass latency
      // earlier, and each address is read once per pass: no read of this
      // loop follows a write to the same address.
      NLCWFS_HLS_PRAGMA(HLS DEPENDENCE variable = mem.frame inter false)
      // The tail reads and writes one pupil pixel's angle in the same
      // iteration; the next access to that pixel is in the next support pass.
      NLCWFS_HLS_PRAGMA(HLS DEPENDENCE variable = mem.phase inter false)
#ifndef __SYNTHESIS__
      if (clocks > budget)
        throw std::logic_error("hls pass: not finished after " + std::to_string(clocks) + " clocks (" +
                               std::to_string(written) + " of " + std::to_string(kSamples) +
                               " written per lane): the process chain is stuck");
#endif
      ++clocks;
      // writer
      if (lanes_agree(tail_out_)) {
        for (int l = 0; l < kL; ++l) {
          mem.frame[index(written, l, spec.columns)] = tail_out_[l].take();
#ifndef __SYNTHESIS__
          if (access_) access_->write[pixel(written, l, spec.columns)] = clocks;
#endif
        }
        ++written;
      }
      // tail
      {
        const bool v = lanes_agree_out(dit_);
        for (int l = 0; l < kL; ++l) {
          DataC y;
          if (v) {
            const LanePixel<P> px = LanePixel<P>::of(tail_count, l, spec.columns);
            y = tail_unit<P>(dit_[l].out().take(), px.row, px.col, tc, sat[l], acc[l]);
          }
          DataC o;
          if (tail_line_[l].shift(v, y, o)) tail_out_[l].put(o);
        }
        if (v) ++tail_count;
      }
      for (int l = 0; l < kL; ++l) dit_[l].step(in.twiddle, sat[l]);
      // transfer multiply (bins arrive bit-reversed, the table is stored so)
      {
        const bool v = lanes_agree_out(dif_);
        for (int l = 0; l < kL; ++l) {
          SpectrumC y;
          if (v)
            y = fx::quantise_complex<typename P::Spectrum>(
                fx::cmul4(dif_[l].out().take(), in.transfer[mul_count & (kN - 1)]), &sat[l]);
          SpectrumC o;
          if (mul_line_[l].shift(v, y, o)) dit_[l].in.put(o);
        }
        if (v) ++mul_count;
      }
      for (int l = 0; l < kL; ++l) dif_[l].step(in.twiddle, sat[l]);
      // reader: lane l reads its line's pixel from its own bank; in the
      // rotator's pass every token (flush ones too) goes through it.
      {
        const bool rv = read < tokens;
        for (int l = 0; l < kL; ++l) {
          DataC x;
          if (rv && read < kSamples) {
            const LanePixel<P> px = LanePixel<P>::of(read, l, spec.columns);
            if (spec.from_init) {
              const bool pupil = in.pupil[px.row * kN + px.col] != 0;
              x = rotator ? tilt_sample<P>(in.tilt_slope, px.row, px.col, pupil, in.a0_gain, sat[l])
                          : pupil ? DataC(in.a0, Data(0)) : DataC();
            } else {
              x = mem.frame[Banks::index(px.row, px.col)];
            }
#ifndef __SYNTHESIS__
            if (access_) access_->read[px.row * kN + px.col] = clocks;
#endif
          }
          if (rotator) {
            DataC o;
            if (rotator_line_[l].shift(rv, x, o)) dif_[l].in.put(o);
          } else if (rv) {
            dif_[l].in.put(x);
          }
        }
        if (rv) ++read;
      }
    }
    std::uint64_t total = 0;
    for (int l = 0; l < kL; ++l) {
      total += acc[l];
      sat_out.merge(sat[l]);
    }
    metric = total;
    return clocks;
  }

 private:
  using SpectrumC = fx::complex<typename P::Spectrum>;

  static int index(long j, int lane, bool columns) {
    const LanePixel<P> px = LanePixel<P>::of(j, lane, columns);
    return Banks::index(px.row, px.col);
  }
  static int pixel(long j, int lane, bool columns) {
    const LanePixel<P> px = LanePixel<P>::of(j, lane, columns);
    return px.row * kN + px.col;
  }

  // Whether the lanes' links hold a word; lock step means they all agree
  // (host: a disagreement is a schedule error, reported).
  template <class T>
  static bool lanes_agree(const Link<T> (&links)[kL]) {
    NLCWFS_HLS_INLINE
    const bool v = links[0].valid();
#ifndef __SYNTHESIS__
    for (int l = 1; l < kL; ++l)
      if (links[l].valid() != v) throw std::logic_error("hls pass: lane " + std::to_string(l) + " out of lock step");
#endif
    return v;
  }
  template <class Chain>
  static bool lanes_agree_out(Chain (&chains)[kL]) {
    NLCWFS_HLS_INLINE
    const bool v = chains[0].out().valid();
#ifndef __SYNTHESIS__
    for (int l = 1; l < kL; ++l)
      if (chains[l].out().valid() != v) throw std::logic_error("hls pass: lane " + std::to_string(l) + " out of lock step");
#endif
    return v;
  }

  void reset() {
    for (int l = 0; l < kL; ++l) {
      dif_[l].reset();
      dit_[l].reset();
      mul_line_[l].reset();
      tail_line_[l].reset();
      rotator_line_[l].reset();
    }
  }

  // One chain per lane: [ROTATOR ->] DIF -> MUL -> DIT -> TAIL.
  LatencyLine<DataC, P::kTiltLatency> rotator_line_[kL];
  DifChain<P> dif_[kL];
  LatencyLine<SpectrumC, P::kMulLatency> mul_line_[kL];
  DitChain<P> dit_[kL];
  LatencyLine<DataC, P::kTailLatency> tail_line_[kL];
  Link<DataC> tail_out_[kL];
#ifndef __SYNTHESIS__
  AccessClocks* access_ = nullptr;
#endif
};

}  // namespace hls
}  // namespace nlcwfs
