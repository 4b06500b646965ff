// The pass engine: passes over the N x N frame buffer. In a pass every row
// (or every column) is read, forward FFT'd, multiplied by the 1-D transfer
// factor, inverse FFT'd, passed through the tail unit (hls/tail.hpp), and
// written back to the address it was read from. The next pass reads in the
// other order: one corner turn per pass, one buffer (docs/architecture.md,
// "Hardware architecture").
//
// Process chain, one token per clock and lane, one pipeline register (Link)
// between processes:
//   reader -> [ROTATOR ->] DIF_0 .. DIF_{nu-1} -> MUL -> DIT_0 .. DIT_{nu-1} -> TAIL -> writer
// L = Params::kLanes such chains run in lock step (docs/architecture.md,
// "Lanes"): lane l takes lines l, l + L, l + 2L, ... (hls/banks.hpp
// LanePixel, the order of rtl/nlcwfs_pass_seq.sv), and every memory word is
// addressed through the bank map (hls/banks.hpp), in which the L lanes of a
// clock hit L distinct banks. A line is transformed by one lane alone and the
// per-lane sums are integer sums, so L changes the clocks, never the values.
// MUL, the twiddle stages and TAIL have extra pipeline depths (kMulLatency,
// SdfStage::kExtraLatency, kTailLatency in hls/params.hpp), modelled by
// LatencyLine.
//
// Tokens (hls/token.hpp): once a pass has started, the reader puts a token
// into every lane every clock: the pass's N^2 / L pixels, then zero junk
// tokens, which push the last lines out of the SDF delay lines (the flush),
// until the next pass starts. The pipe is then a pure delay: every pixel is
// written d = pass - N^2 / L clocks after it entered. Each token's tag names
// its pass, so each unit takes the pass's settings (direction, transfer
// table, tail mode) from the tag, not from one register, and the reader can
// be in pass k + 1 while the tail and writer are still in pass k.
//
// When the next pass starts (hls/cycles.hpp gap(): G tokens after this
// pass's last pixel entered):
//   Params::kOverlapPasses false: G = d, after this pass's last write (the
//       RTL's schedule, rtl/).
//   Params::kOverlapPasses true: G = max(d - 2 (N - 1) + 2 (L - 1), N / 2),
//       as soon as every pixel the next pass reads has been written
//       (docs/architecture.md section 8, "Overlapped passes"); at most two
//       passes are in flight. The values are the same bits either way: only
//       the start clocks move. A read that would come before the write of
//       the pass before is a schedule error, reported (host only).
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
#include "hls/token.hpp"

#ifndef __SYNTHESIS__
#include <stdexcept>
#include <string>
#include <vector>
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
  // Clocks of a pass run alone, first read to last write: the cycle model's
  // pass at this N, L and these latencies (hls/cycles.hpp), a constant of
  // the template parameters, so the pass loop's LOOP_TRIPCOUNT (HLS accepts
  // a constexpr there) gives the tool's latency report the right count at
  // every L. The tests assert it equals the clocks the loop runs.
  static constexpr int kPassClocks = static_cast<int>(CycleModel::of<P>(1).pass());
  // Junk tokens between a pass's last pixel and the next pass's first
  // (hls/cycles.hpp gap(): the fill d without kOverlapPasses).
  static constexpr int kGap = static_cast<int>(CycleModel::of<P>(1).gap());
  // A pass's clocks in a frame of overlapped passes (every call but the
  // first): the pixels and the gap. Back to back it is kPassClocks.
  static constexpr int kFramePassClocks = static_cast<int>(CycleModel::of<P>(1).pass_in_frame());
  using Banks = BanksOf<P>;

#ifndef __SYNTHESIS__
  // Host only: the clock (1-based, within the call) in which each pixel
  // (row * N + col) is read and written, for the overlap analysis of
  // docs/architecture.md section 8 (tests/hls/test_hls_overlap.cpp).
  struct AccessClocks {
    long* read;   // N^2 entries
    long* write;  // N^2 entries
  };
  void record_access(AccessClocks* a) { access_ = a; }
#endif

  PassEngine() { abort(); }

  // Runs pass `spec` to its last write and returns the clocks from this
  // call's first clock to that write. `spec` starts in the call's first
  // clock unless it is already in flight: announced as `next` to the call
  // before, with the same settings. `next` (optional) is the pass after it:
  // the reader starts it kGap tokens after this pass's last pixel, which with
  // kOverlapPasses is before this call returns. `metric` (support mode)
  // receives the sum over the pupil of the squared angle change, in angle
  // LSB^2.
  long run(const PassSpec& spec, const PassInputs<P>& in, Memories<P>& mem, SaturationCounter& sat_out,
           std::uint64_t& metric, const PassSpec* next = nullptr, const PassInputs<P>* next_in = nullptr) {
    if (in_flight_ == 0) {
      // Nothing in flight: the pass before (if any) has written its last
      // word, d >= G tokens after its last, so this one may start at once.
      announce(spec, in, mem);
      start_queued();
    } else {
#ifndef __SYNTHESIS__
      if (!same(slot_[oldest_].spec, spec))
        throw std::logic_error("hls pass: run() asked for a pass other than the one in flight");
#endif
      // Announced, not yet begun: back to back, its first clock is this one.
      if (queued_ >= 0) start_queued();
    }
    if (next != nullptr) announce(*next, *next_in, mem);
    // One counter and one metric accumulator per lane and slot (registers),
    // summed when the pass's last word is written: 64-bit integer sums that
    // cannot wrap (at most 2^32 events; the metric is < N^2 2^30 <= 2^48),
    // so the sum, and every bit of the result, is the same for every L.
    // Locals for the loop (a counter reached through `this` costs a load and
    // a store per event), the engine's own copies between calls.
    SaturationCounter sat[2][kL];
    std::uint64_t acc[2][kL];
    NLCWFS_HLS_PRAGMA(HLS ARRAY_PARTITION variable = sat complete dim = 0)
    NLCWFS_HLS_PRAGMA(HLS ARRAY_PARTITION variable = acc complete dim = 0)
    for (int s = 0; s < 2; ++s)
      for (int l = 0; l < kL; ++l) {
        sat[s][l] = sat_[s][l];
        acc[s][l] = acc_[s][l];
      }
    const int w = oldest_;  // the slot the writer finishes in this call
    const CoefC<P>* twiddle = in.twiddle;
#ifndef __SYNTHESIS__
    const long budget = kPassClocks + P::kTiltLatency + 16;
#endif
    long clocks = 0;
    bool done = false;
  NLCWFS_HLS_LOOP(pass_loop)
    while (!done) {
      NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
      NLCWFS_HLS_PRAGMA(HLS LOOP_TRIPCOUNT min = kFramePassClocks max = kPassClocks)
      // The writer writes the address a reader read d clocks earlier, and the
      // next pass reads an address only after this one wrote it (the gap):
      // no read of this loop follows a write to the same address too soon.
      NLCWFS_HLS_PRAGMA(HLS DEPENDENCE variable = mem.frame inter false)
      // The tail reads and writes one pupil pixel's angle in the same
      // iteration; the next access to that pixel is in the next support pass.
      NLCWFS_HLS_PRAGMA(HLS DEPENDENCE variable = mem.phase inter false)
#ifndef __SYNTHESIS__
      if (clocks > budget)
        throw std::logic_error("hls pass: not finished after " + std::to_string(clocks) + " clocks (" +
                               std::to_string(wr_j_) + " of " + std::to_string(kSamples) +
                               " written per lane): the process chain is stuck");
#endif
      ++clocks;
#ifndef __SYNTHESIS__
      ++now_;
#endif
      // writer: the pixels of a pass, in the order they were read
      if (lanes_agree(tail_out_)) {
        Tagged<DataC> t[kL];
        for (int l = 0; l < kL; ++l) t[l] = tail_out_[l].take();
        const Tag tg = t[0].tag;
        if (tg.real) {
#ifndef __SYNTHESIS__
          if (tg.slot != w) throw std::logic_error("hls pass: a word of a later pass reached the writer first");
#endif
          if (tg.first) wr_j_ = 0;
          const bool columns = slot_[tg.slot].spec.columns;
          for (int l = 0; l < kL; ++l) {
            mem.frame[index(wr_j_, l, columns)] = t[l].v;
#ifndef __SYNTHESIS__
            written_[pixel(wr_j_, l, columns)] = slot_[tg.slot].seq;
            written_clock_[pixel(wr_j_, l, columns)] = now_;
            if (access_) access_->write[pixel(wr_j_, l, columns)] = clocks;
#endif
          }
          if (++wr_j_ == kSamples) done = true;
        }
      }
      // tail (junk passes through as zero)
      {
        const bool v = lanes_agree_out(dit_);
        Tagged<InvC> x[kL];
        if (v)
          for (int l = 0; l < kL; ++l) x[l] = dit_[l].out().take();
        const Tag tg = x[0].tag;
        const bool real = v && tg.real;
        if (real && tg.first) tail_j_ = 0;
        for (int l = 0; l < kL; ++l) {
          Tagged<DataC> y;
          y.tag = x[l].tag;
          if (real) {
            const Slot& sl = slot_[tg.slot];
            const LanePixel<P> px = LanePixel<P>::of(tail_j_, l, sl.spec.columns);
            y.v = tail_unit<P>(x[l].v, px.row, px.col, sl.tc, sat[tg.slot][l], acc[tg.slot][l]);
          }
          Tagged<DataC> o;
          if (tail_line_[l].shift(v, y, o)) tail_out_[l].put(o);
        }
        if (real) ++tail_j_;
      }
      for (int l = 0; l < kL; ++l) dit_[l].step(twiddle, SlotCounters{{&sat[0][l], &sat[1][l]}});
      // transfer multiply (bins arrive bit-reversed, the table is stored so)
      {
        const bool v = lanes_agree_out(dif_);
        Tagged<SpectrumC> x[kL];
        if (v)
          for (int l = 0; l < kL; ++l) x[l] = dif_[l].out().take();
        const Tag tg = x[0].tag;
        const bool real = v && tg.real;
        if (real && tg.first) mul_j_ = 0;
        for (int l = 0; l < kL; ++l) {
          Tagged<SpectrumC> y;
          y.tag = x[l].tag;
          if (real)
            y.v = fx::quantise_complex<typename P::Spectrum>(
                fx::cmul4(x[l].v, slot_[tg.slot].in.transfer[mul_j_ & (kN - 1)]), &sat[tg.slot][l]);
          Tagged<SpectrumC> o;
          if (mul_line_[l].shift(v, y, o)) dit_[l].in.put(o);
        }
        if (real) ++mul_j_;
      }
      for (int l = 0; l < kL; ++l) dif_[l].step(twiddle, SlotCounters{{&sat[0][l], &sat[1][l]}});
      // reader: lane l reads its line's pixel from its own bank; in the
      // rotator's pass the pixels go through it, and junk waits until it
      // has drained.
      {
        if (queued_ >= 0 && rd_j_ == kSamples && gap_ >= gap_after(rd_slot_)) start_queued();
        const bool reading = rd_slot_ >= 0 && rd_j_ < kSamples;
        const Slot& r = slot_[rd_slot_ < 0 ? 0 : rd_slot_];
        const bool rotator = reading && r.rotator;
        const bool direct = rd_slot_ >= 0 && !rotator;  // a pixel, or junk after a pass
        for (int l = 0; l < kL; ++l) {
          Tagged<DataC> x;
          if (reading) {
            const LanePixel<P> px = LanePixel<P>::of(rd_j_, l, r.spec.columns);
            x.tag.real = true;
            x.tag.first = rd_j_ == 0;
            x.tag.slot = static_cast<std::uint8_t>(rd_slot_);
            if (r.spec.from_init) {
              const bool pupil = r.in.pupil[px.row * kN + px.col] != 0;
              x.v = rotator ? tilt_sample<P>(r.in.tilt_slope, px.row, px.col, pupil, r.in.a0_gain, sat[rd_slot_][l])
                            : pupil ? DataC(r.in.a0, Data(0)) : DataC();
            } else {
              x.v = mem.frame[Banks::index(px.row, px.col)];
#ifndef __SYNTHESIS__
              // A word written in this clock is not readable before the next
              // (the frame buffer's ports, rtl/nlcwfs_banked_ram.sv).
              const int at = px.row * kN + px.col;
              if (r.seq > check_from_ + 1 && (written_[at] != r.seq - 1 || written_clock_[at] >= now_))
                throw std::logic_error("hls pass: pixel (" + std::to_string(px.row) + ", " + std::to_string(px.col) +
                                       ") read before the pass before wrote it: the gap of " +
                                       std::to_string(kGap) + " tokens is too short");
#endif
            }
#ifndef __SYNTHESIS__
            if (access_) access_->read[px.row * kN + px.col] = clocks;
#endif
          }
          Tagged<DataC> o;
          if (P::kTiltLatency > 0 && rotator_line_[l].shift(rotator, x, o)) {
#ifndef __SYNTHESIS__
            if (direct && reading) throw std::logic_error("hls pass: a pass started before the rotator drained");
#endif
            dif_[l].in.put(o);
          } else if (direct) {
            dif_[l].in.put(x);
          }
        }
        if (reading)
          ++rd_j_;
        else if (rd_slot_ >= 0)
          ++gap_;
      }
    }
    std::uint64_t total = 0;
    for (int l = 0; l < kL; ++l) {
      total += acc[w][l];
      sat_out.merge(sat[w][l]);
      sat[w][l].reset();
      acc[w][l] = 0;
    }
    for (int s = 0; s < 2; ++s)
      for (int l = 0; l < kL; ++l) {
        sat_[s][l] = sat[s][l];
        acc_[s][l] = acc[s][l];
      }
    metric = total;
    --in_flight_;
    oldest_ = w ^ 1;
    return clocks;
  }

  // Drops the pass in flight, if any (announced as `next` and never run):
  // it has written nothing, and its saturation events and metric go with
  // it. The pipe is emptied; the next run() starts afresh.
  void abort() {
    for (int l = 0; l < kL; ++l) {
      dif_[l].reset();
      dit_[l].reset();
      mul_line_[l].reset();
      tail_line_[l].reset();
      rotator_line_[l].reset();
      tail_out_[l].clear();
    }
    for (int s = 0; s < 2; ++s)
      for (int l = 0; l < kL; ++l) {
        sat_[s][l].reset();
        acc_[s][l] = 0;
      }
    in_flight_ = 0;
    oldest_ = 0;
    queued_ = -1;
    rd_slot_ = -1;
    rd_j_ = gap_ = 0;
    mul_j_ = tail_j_ = wr_j_ = 0;
#ifndef __SYNTHESIS__
    check_from_ = seq_;
#endif
  }

 private:
  using SpectrumC = fx::complex<typename P::Spectrum>;
  using InvC = fx::complex<typename P::InvOut>;

  // The settings of one pass in flight: what its tokens' tag names.
  struct Slot {
    PassSpec spec;
    PassInputs<P> in;
    TailContext<P> tc;
    bool rotator = false;  // the frame's first pass with the tilt start reads through the rotator
#ifndef __SYNTHESIS__
    long seq = 0;  // the pass's number in this engine (host: the read-after-write check)
#endif
  };

  // A pass the reader starts when the one before is kGap tokens behind.
  void announce(const PassSpec& spec, const PassInputs<P>& in, Memories<P>& mem) {
#ifndef __SYNTHESIS__
    if (in_flight_ == 2 || queued_ >= 0)
      throw std::logic_error("hls pass: a third pass announced while two are in flight");
#endif
    const int s = in_flight_ == 0 ? oldest_ : oldest_ ^ 1;
    Slot& sl = slot_[s];
    sl.spec = spec;
    sl.in = in;
    sl.tc.mode = spec.mode;
    sl.tc.crop_lo = in.crop_lo;
    sl.tc.crop_hi = in.crop_hi;
    sl.tc.amp = mem.amp[spec.plane];
    sl.tc.pupil = in.pupil;
    sl.tc.phase = mem.phase;
    sl.tc.pupil_amplitude = in.pupil_amplitude;
    sl.tc.a0_gain = in.a0_gain;
    sl.tc.relax = in.relax;
    sl.rotator = P::kVariantUnits && spec.from_init && in.tilt;
#ifndef __SYNTHESIS__
    sl.seq = ++seq_;
#endif
    ++in_flight_;
    queued_ = s;
  }

  void start_queued() {
    rd_slot_ = queued_;
    queued_ = -1;
    rd_j_ = 0;
    gap_ = 0;
  }

  // Reader clocks after a pass's last read before the next pass may read:
  // the gap, and in the rotator's pass its pipeline, which the gap's junk
  // follows.
  int gap_after(int slot) const { return kGap + (slot_[slot].rotator ? P::kTiltLatency : 0); }

#ifndef __SYNTHESIS__
  static bool same(const PassSpec& a, const PassSpec& b) {
    return a.columns == b.columns && a.step == b.step && a.mode == b.mode && a.plane == b.plane &&
           a.from_init == b.from_init;
  }
#endif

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

  // One chain per lane: [ROTATOR ->] DIF -> MUL -> DIT -> TAIL.
  LatencyLine<Tagged<DataC>, P::kTiltLatency> rotator_line_[kL];
  DifChain<P> dif_[kL];
  LatencyLine<Tagged<SpectrumC>, P::kMulLatency> mul_line_[kL];
  DitChain<P> dit_[kL];
  LatencyLine<Tagged<DataC>, P::kTailLatency> tail_line_[kL];
  Link<Tagged<DataC>> tail_out_[kL];
  // The passes in flight (at most two) and their sums.
  Slot slot_[2];
  SaturationCounter sat_[2][kL];
  std::uint64_t acc_[2][kL];
  int in_flight_ = 0;
  int oldest_ = 0;   // the slot of the pass the writer is on
  int queued_ = -1;  // a pass announced, not yet started by the reader
  // reader: the pass it reads (or is in the gap after; -1 none yet), its
  // pixel count and the clocks since its last read
  int rd_slot_ = -1;
  long rd_j_ = 0, gap_ = 0;
  // pixel counts of the transfer multiply, the tail and the writer
  long mul_j_ = 0, tail_j_ = 0, wr_j_ = 0;
#ifndef __SYNTHESIS__
  std::vector<long> written_ = std::vector<long>(P::kPixels, 0);        // the pass that last wrote each pixel
  std::vector<long> written_clock_ = std::vector<long>(P::kPixels, 0);  // ... and in which clock
  long seq_ = 0, check_from_ = 0, now_ = 0;                             // now_: clocks since construction
  AccessClocks* access_ = nullptr;
#endif
};

}  // namespace hls
}  // namespace nlcwfs
