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
// The reader emits N^2 samples then 2 (N - 1) zero flush tokens, the total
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
#include "hls/cycles.hpp"
#include "hls/latency_line.hpp"
#include "hls/params.hpp"
#include "hls/sdf_chain.hpp"
#include "hls/stream.hpp"
#include "hls/tables.hpp"
#include "hls/tail.hpp"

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

  // Runs one pass; returns its clock count. `metric` (support mode) receives
  // the sum over the pupil of the squared angle change, in angle LSB^2.
  long run(const PassSpec& spec, const PassInputs<P>& in, Memories<P>& mem, SaturationCounter& sat_out,
           std::uint64_t& metric) {
    reset();
    SaturationCounter sat;  // merged into sat_out at the end (kept in a register)
    const long tokens = long(P::kPixels) + 2 * (kN - 1);
    long read = 0, written = 0, clocks = 0, mul_count = 0, tail_count = 0;
    std::uint64_t acc = 0;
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
#ifndef __SYNTHESIS__
    const long budget = CycleModel::of<P>(1).pass() + 16;
#endif
  NLCWFS_HLS_LOOP(pass_loop)
    while (written < P::kPixels) {
      NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
      NLCWFS_HLS_PRAGMA(HLS LOOP_TRIPCOUNT min = 16723 max = 16723)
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
                               std::to_string(written) + " of " + std::to_string(P::kPixels) +
                               " written): the process chain is stuck");
#endif
      ++clocks;
      // writer
      if (tail_out_.valid()) {
        mem.frame[address(written, spec.columns)] = tail_out_.take();
        ++written;
      }
      // tail
      {
        DataC y;
        bool v = false;
        if (dit_.out().valid()) {
          const int a = address(tail_count++, spec.columns);
          y = tail_unit<P>(dit_.out().take(), a >> kNu, a & (kN - 1), tc, sat, acc);
          v = true;
        }
        DataC o;
        if (tail_line_.shift(v, y, o)) tail_out_.put(o);
      }
      dit_.step(in.twiddle, sat);
      // transfer multiply (bins arrive bit-reversed, the table is stored so)
      {
        SpectrumC y;
        bool v = false;
        if (dif_.out().valid()) {
          y = fx::quantise_complex<typename P::Spectrum>(
              fx::cmul4(dif_.out().take(), in.transfer[mul_count & (kN - 1)]), &sat);
          ++mul_count;
          v = true;
        }
        SpectrumC o;
        if (mul_line_.shift(v, y, o)) dit_.in.put(o);
      }
      dif_.step(in.twiddle, sat);
      // reader
      if (read < tokens) {
        DataC x;
        if (read < P::kPixels) {
          const int a = address(read, spec.columns);
          if (spec.from_init)
            x = in.pupil[a] ? DataC(in.a0, Data(0)) : DataC();
          else
            x = mem.frame[a];
        }
        dif_.in.put(x);
        ++read;
      }
    }
    metric = acc;
    sat_out.merge(sat);
    return clocks;
  }

 private:
  using SpectrumC = fx::complex<typename P::Spectrum>;

  static int address(long j, bool columns) {
    const int line = static_cast<int>(j >> kNu), pos = static_cast<int>(j & (kN - 1));
    return columns ? pos * kN + line : line * kN + pos;
  }

  void reset() {
    dif_.reset();
    dit_.reset();
    mul_line_.reset();
    tail_line_.reset();
  }

  DifChain<P> dif_;
  LatencyLine<SpectrumC, P::kMulLatency> mul_line_;
  DitChain<P> dit_;
  LatencyLine<DataC, P::kTailLatency> tail_line_;
  Link<DataC> tail_out_;
};

}  // namespace hls
}  // namespace nlcwfs
