// The SDF stages and chains in token mode (Tokens = 1: the overlapped passes
// of docs/architecture.md, "Overlapped passes") against the C model's tagged
// stages (hls/fft.hpp SdfStage::process with a Tag) and chains
// (hls/sdf_chain.hpp), cycle by cycle, at N = 32.
//
// A run is a frame of passes with no clear_i between them: each pass is
// whole lines of pixels, its first tagged `first`, then a gap of zero junk
// tokens of a random length from the stage's delay L (a chain: N / 2, the
// longest delay) up to 3 N, so that every restart falls at another position
// of the group; the last pass is followed by a flush of junk. Some runs have
// random bubbles (valid low) inside passes and gaps. Compared in every
// cycle: valid, and for valid outputs the word and first_o against the C
// model's output tag. Saturation events are compared per pass parity
// ("slot"): the C model counts a stage's events into the slot of the token
// it takes; the RTL stage counts at its output, so the bench attributes
// them by the parity that first_o flips, and a chain reports its odd
// passes' events itself (sat_odd_o).
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "Vdif32t_s0.h"
#include "Vdif32t_s2.h"
#include "Vdif32t_s4.h"
#include "Vdif32t.h"
#include "Vdit32t.h"
#include "Vdit32t_s1.h"
#include "Vdit32t_s3.h"
#include "Vdit32t_s4.h"
#include "hls/latency_line.hpp"
#include "hls/sdf_chain.hpp"
#include "hls/token.hpp"
#include "tb_datapath.hpp"

namespace {

using namespace tbdp;
namespace hls = nlcwfs::hls;

using P32 = hls::Params<32>;
using PKeep = hls::Params<32, 18, 18, 16, 0b00011, 0b11100>;  // DIF 2..4 keep their LSB: saturating
constexpr int kW = 18;
constexpr int kN = 32;
const char* kTwiddles = "default_dr4_twiddle.mem";

struct Tok {
  bool valid = false, first = false;
  int pass = -1;  // -1: junk
  std::int64_t re = 0, im = 0;
};
struct TokOut {
  bool valid = false, first = false;
  std::int64_t re = 0, im = 0;
  std::uint64_t sat = 0, sat_odd = 0;
};

// A frame: `passes` passes of `lines` lines each, gaps of gap_min .. 3 N
// junk tokens, a flush of `flush` junk at the end; bubbles with probability
// `bubble` before any token.
std::vector<Tok> frame(Stim& st, int passes, int lines, int gap_min, int flush, double bubble, bool full_scale) {
  std::vector<Tok> v;
  auto put = [&](Tok t) {
    while (bubble > 0 && st.chance(bubble)) v.push_back(Tok{});
    t.valid = true;
    v.push_back(t);
  };
  for (int p = 0; p < passes; ++p) {
    for (int i = 0; i < lines * kN; ++i) {
      Tok t;
      t.first = i == 0;
      t.pass = p;
      if (full_scale) {
        t.re = st.full();
        t.im = st.full();
      } else {
        st.disk(0.7, t.re, t.im);
      }
      put(t);
    }
    const int gap = p + 1 < passes ? static_cast<int>(st.uniform(gap_min, 3 * kN)) : flush;
    for (int i = 0; i < gap; ++i) put(Tok{});
  }
  for (int i = 0; i < 8; ++i) v.push_back(Tok{});
  return v;
}

// A Verilated stage or chain with the token ports.
template <class M, bool Chain>
class RtlTok {
 public:
  explicit RtlTok(std::uint64_t seed) {
    ctx_.reset(new VerilatedContext);
    ctx_->randReset(2);
    ctx_->randSeed(static_cast<int>(seed));
    m_.reset(new M(ctx_.get()));
    m_->clear_i = 0;
    m_->valid_i = 0;
    m_->first_i = 0;
    reset(*m_);
    // A clear with nothing in flight, as at a frame start.
    m_->clear_i = 1;
    clock();
    m_->clear_i = 0;
  }
  ~RtlTok() { m_->final(); }
  TokOut cycle(const Tok& t) {
    m_->valid_i = t.valid;
    m_->first_i = t.first;
    set_port(m_->x_re_i, bits_of(t.re, kW));
    set_port(m_->x_im_i, bits_of(t.im, kW));
    clock();
    TokOut o;
    o.valid = m_->valid_o != 0;
    o.first = m_->first_o != 0;
    o.re = sext(m_->y_re_o, kW);
    o.im = sext(m_->y_im_o, kW);
    o.sat = m_->sat_cnt_o;
    o.sat_odd = odd(*m_);
    return o;
  }

 private:
  template <class T>
  static std::uint64_t odd_of(T& m, std::true_type) { return m.sat_odd_o; }
  template <class T>
  static std::uint64_t odd_of(T&, std::false_type) { return 0; }
  static std::uint64_t odd(M& m) { return odd_of(m, std::integral_constant<bool, Chain>()); }
  void clock() {
    m_->clk_i = 1;
    m_->eval();
    m_->clk_i = 0;
    m_->eval();
  }
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<M> m_;
};

// What both references share: the tag of an input token (its slot the
// parity of its pass; junk after a pass belongs to it, as the C model's
// reader tags it), the events of each slot, and the raw output words.
class RefTokens {
 public:
  std::uint64_t sat(int slot) const { return sat_[slot].count(); }

 protected:
  hls::Tag tag_of(const Tok& t) {
    if (t.first) slot_ = static_cast<std::uint8_t>(t.pass & 1);
    hls::Tag tag;
    tag.real = t.pass >= 0;
    tag.first = t.first;
    tag.slot = slot_;
    return tag;
  }
  hls::SlotCounters counters() { return hls::SlotCounters{{&sat_[0], &sat_[1]}}; }
  template <class T>
  static bool out(const hls::Tagged<T>& o, std::int64_t& yre, std::int64_t& yim, hls::Tag& ty) {
    yre = static_cast<std::int64_t>(nlcwfs::raw_bits(o.v.re));
    yim = static_cast<std::int64_t>(nlcwfs::raw_bits(o.v.im));
    ty = o.tag;
    return true;
  }

 private:
  SaturationCounter sat_[2];
  std::uint8_t slot_ = 0;
};

// The C model's tagged stage with its latency line: one call per cycle.
template <class P, class Stage>
class RefTagged : public RefTokens {
 public:
  explicit RefTagged(const hls::CoefC<P>* tw) : tw_(tw) { stage_.reset(); }
  // Returns true with the output visible next cycle.
  bool step(const Tok& t, std::int64_t& yre, std::int64_t& yim, hls::Tag& ty) {
    hls::Tagged<typename Stage::Out> y;
    if (t.valid) {
      using InW = typename Stage::InW;
      const typename Stage::In x(nlcwfs::from_raw<InW>(t.re), nlcwfs::from_raw<InW>(t.im));
      const hls::Tag tag = tag_of(t);
      stage_.process(x, tag, tw_, y.v, y.tag, &counters().of(tag));
    }
    hls::Tagged<typename Stage::Out> o;
    return line_.shift(t.valid, y, o) && out(o, yre, yim, ty);
  }

 private:
  const hls::CoefC<P>* tw_;
  Stage stage_;
  hls::LatencyLine<hls::Tagged<typename Stage::Out>, Stage::kExtraLatency> line_;
};

// The C model's chain (hls/sdf_chain.hpp).
template <class P, class Chain>
class RefChainTagged : public RefTokens {
 public:
  explicit RefChainTagged(const hls::CoefC<P>* tw) : tw_(tw) { chain_.reset(); }
  bool step(const Tok& t, std::int64_t& yre, std::int64_t& yim, hls::Tag& ty) {
    if (t.valid) {
      hls::Tagged<typename Chain::In> x;
      using InW = std::decay_t<decltype(std::declval<typename Chain::In>().re)>;
      x.v = typename Chain::In(nlcwfs::from_raw<InW>(t.re), nlcwfs::from_raw<InW>(t.im));
      x.tag = tag_of(t);
      chain_.in.put(x);
    }
    chain_.step(tw_, counters());
    return chain_.out().valid() && out(chain_.out().take(), yre, yim, ty);
  }

 private:
  const hls::CoefC<P>* tw_;
  Chain chain_;
};

struct RunStats {
  long real = 0, firsts = 0;
  std::uint64_t sat[2] = {0, 0};
};

// Drives one frame through both; checks every cycle; returns the counts.
template <class R, class Ref>
RunStats run(R& rtl, Ref& ref, const std::vector<Tok>& toks, bool chain_odd, const std::string& what) {
  RunStats s;
  const std::uint64_t ref0[2] = {ref.sat(0), ref.sat(1)};
  int parity = 1;  // the RTL stage's pass parity at its output (flipped by first_o)
  for (std::size_t c = 0; c < toks.size(); ++c) {
    std::int64_t re = 0, im = 0;
    hls::Tag ty;
    const bool want = ref.step(toks[c], re, im, ty);
    const TokOut got = rtl.cycle(toks[c]);
    std::ostringstream where;
    where << what << ", cycle " << c + 1;
    if (got.valid != want) {
      ADD_FAILURE() << where.str() << ": RTL valid " << got.valid << ", C model " << want;
      return s;
    }
    // A chain's events are its stages' in this cycle, whatever its own
    // output; a stage's come with its output.
    if (chain_odd) {
      s.sat[1] += got.sat_odd;
      s.sat[0] += got.sat - got.sat_odd;
    }
    if (!want) {
      if (!chain_odd && got.sat != 0) ADD_FAILURE() << where.str() << ": events without an output";
      continue;
    }
    if (got.re != re || got.im != im || got.first != ty.first) {
      ADD_FAILURE() << where.str() << ": RTL (" << got.re << ", " << got.im << ") first " << got.first
                    << ", C model (" << re << ", " << im << ") first " << ty.first << (ty.real ? " real" : " junk");
      return s;
    }
    if (!ty.real && (re != 0 || im != 0)) {
      ADD_FAILURE() << where.str() << ": a junk word is not zero";
      return s;
    }
    if (got.first) parity ^= 1;
    s.real += ty.real ? 1 : 0;
    s.firsts += got.first ? 1 : 0;
    if (!chain_odd) s.sat[parity] += got.sat;
  }
  for (int k = 0; k < 2; ++k)
    EXPECT_EQ(s.sat[k], ref.sat(k) - ref0[k]) << what << ": saturation events of the " << (k ? "odd" : "even") << " passes";
  return s;
}

struct Case {
  int gap_min;
  double bubble;
  bool full_scale;
};

template <class M, class Ref, bool Chain>
void token_test(const std::string& name, Ref& ref, int gap_min, std::uint64_t seed, bool expect_sat) {
  const int passes = 6, lines = 3;
  const Case cases[] = {{gap_min, 0.0, true}, {gap_min, 0.3, true}, {gap_min, 0.0, false}};
  std::uint64_t sat_all = 0;
  Stim st(kW, seed);
  RtlTok<M, Chain> rtl(seed);
  for (const Case& k : cases) {
    // One RTL and one reference across the cases: a frame starts wherever
    // the one before left its stages.
    const auto toks = frame(st, passes, lines, k.gap_min, 3 * kN, k.bubble, k.full_scale);
    const RunStats s = run(rtl, ref, toks, Chain, name);
    EXPECT_EQ(s.firsts, passes) << name << ": first_o once a pass";
    EXPECT_EQ(s.real, passes * lines * kN) << name << ": every pixel out, once";
    sat_all += s.sat[0] + s.sat[1];
  }
  if (expect_sat) {
    EXPECT_GT(sat_all, 0u) << name << ": full scale must saturate this schedule";
  }
  std::printf("[ %s ] %d frames of %d passes, %llu saturation events\n", name.c_str(), 3, passes,
              static_cast<unsigned long long>(sat_all));
}

template <class M, class P, int s, bool Dif>
void stage_case(const std::string& name, std::uint64_t seed, bool expect_sat) {
  const auto tw = twiddles<P>(kTwiddles);
  using St = std::conditional_t<Dif, hls::DifStage<P, s>, hls::DitStage<P, s>>;
  RefTagged<P, St> ref(tw.data());
  token_test<M, RefTagged<P, St>, false>(name, ref, St::L, seed, expect_sat);
}

TEST(RtlSdfTokens, DifStage0L16) { stage_case<Vdif32t_s0, P32, 0, true>("dif s0 L16", 31, false); }
TEST(RtlSdfTokens, DifStage2L4Keep) { stage_case<Vdif32t_s2, PKeep, 2, true>("dif s2 L4 keep", 32, true); }
TEST(RtlSdfTokens, DifStage4L1Keep) { stage_case<Vdif32t_s4, PKeep, 4, true>("dif s4 L1 keep", 33, true); }
TEST(RtlSdfTokens, DitStage1L2) { stage_case<Vdit32t_s1, P32, 1, false>("dit s1 L2 keep", 34, true); }
TEST(RtlSdfTokens, DitStage3L8) { stage_case<Vdit32t_s3, P32, 3, false>("dit s3 L8 keep", 35, true); }
TEST(RtlSdfTokens, DitStage4L16) { stage_case<Vdit32t_s4, P32, 4, false>("dit s4 L16 keep", 36, true); }

TEST(RtlSdfTokens, ForwardChain) {
  const auto tw = twiddles<P32>(kTwiddles);
  RefChainTagged<P32, hls::DifChain<P32>> ref(tw.data());
  token_test<Vdif32t, decltype(ref), true>("fft chain", ref, kN / 2, 41, false);
}
TEST(RtlSdfTokens, InverseChain) {
  const auto tw = twiddles<P32>(kTwiddles);
  RefChainTagged<P32, hls::DitChain<P32>> ref(tw.data());
  token_test<Vdit32t, decltype(ref), true>("ifft chain", ref, kN / 2, 42, true);
}

}  // namespace
