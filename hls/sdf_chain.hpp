// The forward and inverse transforms of a pass as chains of SDF stages
// (hls/fft.hpp), each stage followed by its extra pipeline depth
// (SdfStage::kExtraLatency: the twiddle multiplier's, 0 for trivial stages)
// and by a Link, the register the next process reads one clock later. Every
// word carries its tag (hls/token.hpp); a stage takes a token every clock it
// is given one and puts one out, junk included.
//
//   DifChain<P, 0>  forward DIF, stages 0 .. log2 N - 1; in: Data, out: Spectrum
//   DitChain<P, 0>  inverse DIT, stages 0 .. log2 N - 1; in: Spectrum, out: InvOut
//
// A chain is a template recursion over the stage index (C++14, no tuple of
// stages): chain S holds stage S's input link, the stage, its latency line
// and chain S + 1; the terminal chain (S = log2 N) holds only the link the
// next unit reads (out()). step() steps the stages from the last back to the
// first, so a word put into a link in clock t is taken in clock t + 1: every
// stage is one register, as in the RTL (rtl/nlcwfs_fft_dif.sv,
// rtl/nlcwfs_ifft_dit.sv). The recursion is resolved at compile time and
// inlined: a synthesis tool sees straight-line code.
#pragma once

#include "fixedpoint/complex.hpp"
#include "fixedpoint/pragma.hpp"
#include "fixedpoint/saturation.hpp"
#include "hls/fft.hpp"
#include "hls/latency_line.hpp"
#include "hls/params.hpp"
#include "hls/stream.hpp"
#include "hls/token.hpp"

namespace nlcwfs {
namespace hls {

template <class P, template <class, int> class Stage, int S, bool End = (S == P::kLog2N)>
struct SdfChain {
  using St = Stage<P, S>;
  using In = typename St::In;
  using Next = SdfChain<P, Stage, S + 1>;
  using Out = typename Next::Out;

  Link<Tagged<In>> in;
  St stage;
  LatencyLine<Tagged<typename St::Out>, St::kExtraLatency> line;
  Next next;

  // A stage's saturation events go to the slot of the token it takes.
  void step(const CoefC<P>* twiddle, const SlotCounters& sat) {
    NLCWFS_HLS_INLINE
    next.step(twiddle, sat);  // downstream first: it takes what this stage put last clock
    Tagged<typename St::Out> y;
    bool v = false;
    if (in.valid()) {
      const Tagged<In> x = in.take();
      stage.process(x.v, x.tag, twiddle, y.v, y.tag, &sat.of(x.tag));
      v = true;
    }
    Tagged<typename St::Out> o;
    if (line.shift(v, y, o)) next.in.put(o);
  }
  void reset() {
    in.clear();
    stage.reset();
    line.reset();
    next.reset();
  }
  Link<Tagged<Out>>& out() { return next.out(); }
  // Clocks from taking a word from `in` to putting it into out(), stage by stage.
  static constexpr int latency() { return 1 + St::kExtraLatency + Next::latency(); }
};

// Terminal: the link after the last stage.
template <class P, template <class, int> class Stage, int S>
struct SdfChain<P, Stage, S, true> {
  using Out = typename Stage<P, S - 1>::Out;
  Link<Tagged<Out>> in;
  void step(const CoefC<P>*, const SlotCounters&) {}
  void reset() { in.clear(); }
  Link<Tagged<Out>>& out() { return in; }
  static constexpr int latency() { return 0; }
};

template <class P>
using DifChain = SdfChain<P, DifStage, 0>;
template <class P>
using DitChain = SdfChain<P, DitStage, 0>;

}  // namespace hls
}  // namespace nlcwfs
