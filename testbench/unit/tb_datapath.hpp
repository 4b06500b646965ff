// Shared pieces of the datapath benches (tb_sdf_stage, tb_fft_chain,
// tb_transfer_mul): a clocked driver for a Verilated stream module, the
// C model's SDF stages (hls/fft.hpp) wrapped as cycle-accurate reference
// stages, the twiddle table, and the pass-like token streams.
//
// Cycle convention (the brief's and hls/pass.hpp's): the inputs set before
// the clock edge that ends cycle c are "visible in cycle c"; the module's
// output registers read after that edge are visible in cycle c + 1. A
// reference stage of latency D returns in cycle c the output of the input it
// was given in cycle c + 1 - D: the C model's process() (one register), then
// for a twiddle stage its LatencyLine(kMulLatency).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "fixedpoint/complex.hpp"
#include "fixedpoint/saturation.hpp"
#include "fixedpoint/types.hpp"
#include "hls/fft.hpp"
#include "hls/gen/table_gen.hpp"
#include "hls/params.hpp"
#include "verilated.h"

#ifndef NLCWFS_TB_GEN_DIR
#error "NLCWFS_TB_GEN_DIR (the generated tables folder) must be defined by the build"
#endif

namespace tbdp {

using nlcwfs::fx::SaturationCounter;

// ------------------------------------------------------------ raw words ----
inline std::int64_t sext(std::uint64_t v, int bits) {
  const std::uint64_t m = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
  v &= m;
  if (bits < 64 && ((v >> (bits - 1)) & 1u)) v |= ~m;
  return static_cast<std::int64_t>(v);
}
inline std::uint64_t bits_of(std::int64_t v, int bits) {
  return static_cast<std::uint64_t>(v) & (bits >= 64 ? ~0ull : ((1ull << bits) - 1));
}
inline std::int64_t max_raw(int bits) { return (std::int64_t(1) << (bits - 1)) - 1; }
inline std::int64_t min_raw(int bits) { return -(std::int64_t(1) << (bits - 1)); }

// An exact value v (raw, `drop` bits below the target LSB) is a rounding tie.
inline bool is_tie(std::int64_t v, int drop) {
  if (drop <= 0) return false;
  const std::uint64_t m = (1ull << drop) - 1;
  return (static_cast<std::uint64_t>(v) & m) == (1ull << (drop - 1));
}

inline std::string gen_path(const std::string& name) { return std::string(NLCWFS_TB_GEN_DIR) + "/" + name; }

// Complex {im, re} words of a generator .mem file (hls/gen/table_gen.cpp:
// each part ceil(coef_bits / 4) hex digits, im first).
inline std::vector<std::pair<std::int64_t, std::int64_t>> read_mem_complex(const std::string& path, int coef_bits) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  const int hex_w = 4 * ((coef_bits + 3) / 4);
  std::vector<std::pair<std::int64_t, std::int64_t>> words;  // (re, im)
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line.rfind("//", 0) == 0) continue;
    const std::uint64_t v = std::stoull(line, nullptr, 16);
    words.emplace_back(sext(v, coef_bits), sext(v >> hex_w, coef_bits));
  }
  return words;
}

// The twiddle table of P from the generator's words (hls::twiddle_words),
// checked against the .mem file the RTL ROM loads.
template <class P>
std::vector<nlcwfs::hls::CoefC<P>> twiddles(const std::string& mem_file) {
  using Coef = typename P::Coef;
  std::vector<std::int64_t> re, im;
  nlcwfs::hls::twiddle_words(P::N, P::Wc, re, im);
  const auto file = read_mem_complex(gen_path(mem_file), P::Wc);
  EXPECT_EQ(file.size(), re.size()) << mem_file;
  std::vector<nlcwfs::hls::CoefC<P>> t;
  for (std::size_t k = 0; k < re.size(); ++k) {
    if (k < file.size() && (file[k].first != re[k] || file[k].second != im[k]))
      ADD_FAILURE() << mem_file << ": word " << k << " is (" << file[k].first << ", " << file[k].second
                    << "), twiddle_words gives (" << re[k] << ", " << im[k] << ")";
    t.emplace_back(nlcwfs::from_raw<Coef>(re[k]), nlcwfs::from_raw<Coef>(im[k]));
  }
  // The trivial stages' assumption (rtl/nlcwfs_sdf_dif.sv, nlcwfs_sdf_dit.sv):
  // W^0 = (1, 0) and W^(N/4) = (0, -1) exactly.
  const std::int64_t one = std::int64_t(1) << (P::Wc - 2);
  EXPECT_TRUE(re[0] == one && im[0] == 0) << "W_N^0 is not exactly 1";
  EXPECT_TRUE(re[P::N / 4] == 0 && im[P::N / 4] == -one) << "W_N^(N/4) is not exactly -i";
  return t;
}

// ------------------------------------------------------------- streams ----
struct Token {
  bool clear = false;
  bool valid = false;
  std::int64_t re = 0, im = 0;
};
struct Out {
  bool valid = false;
  std::int64_t re = 0, im = 0;
};

// ------------------------------------------------------ reference stage ----
class RefStage {
 public:
  explicit RefStage(int latency) : latency_(latency) { clear_line(); }
  virtual ~RefStage() = default;
  int latency() const { return latency_; }
  SaturationCounter sat;

  // The stage's reset() (clear_i) and the pipeline emptied.
  void clear() {
    reset_stage();
    clear_line();
  }
  // One cycle: `in` is visible now; returns the output visible next cycle.
  Out step(const Out& in) {
    Out r;
    if (in.valid) r.valid = process(in.re, in.im, r.re, r.im);
    line_.push_back(r);
    const Out o = line_.front();
    line_.pop_front();
    return o;
  }

 protected:
  virtual void reset_stage() = 0;
  virtual bool process(std::int64_t re, std::int64_t im, std::int64_t& yre, std::int64_t& yim) = 0;

 private:
  void clear_line() { line_.assign(static_cast<std::size_t>(latency_ - 1), Out{}); }
  int latency_;
  std::deque<Out> line_;
};

// hls::DifStage / DitStage fed raw words. Latency: 1 + kMulLatency when the
// stage multiplies by non-trivial twiddles (delay L >= 4), else 1.
template <class P, class Stage>
class RefStageT final : public RefStage {
 public:
  explicit RefStageT(const nlcwfs::hls::CoefC<P>* tw)
      : RefStage(1 + (Stage::L >= 4 ? P::kMulLatency : 0)), tw_(tw), st_(new Stage()) {
    st_->reset();
  }

 protected:
  void reset_stage() override { st_->reset(); }
  bool process(std::int64_t re, std::int64_t im, std::int64_t& yre, std::int64_t& yim) override {
    using InW = typename Stage::InW;
    const typename Stage::In x(nlcwfs::from_raw<InW>(re), nlcwfs::from_raw<InW>(im));
    typename Stage::Out y;
    const bool v = st_->process(x, tw_, y, &sat);
    yre = static_cast<std::int64_t>(nlcwfs::raw_bits(y.re));
    yim = static_cast<std::int64_t>(nlcwfs::raw_bits(y.im));
    return v;
  }

 private:
  const nlcwfs::hls::CoefC<P>* tw_;
  std::unique_ptr<Stage> st_;
};

template <class P, int s>
std::unique_ptr<RefStage> dif_stage(const nlcwfs::hls::CoefC<P>* tw) {
  return std::unique_ptr<RefStage>(new RefStageT<P, nlcwfs::hls::DifStage<P, s>>(tw));
}
template <class P, int s>
std::unique_ptr<RefStage> dit_stage(const nlcwfs::hls::CoefC<P>* tw) {
  return std::unique_ptr<RefStage>(new RefStageT<P, nlcwfs::hls::DitStage<P, s>>(tw));
}

// Stages in order, with the link registers between them.
class RefChain {
 public:
  void add(std::unique_ptr<RefStage> s) {
    stages_.push_back(std::move(s));
    links_.emplace_back();
  }
  void clear() {
    for (auto& s : stages_) s->clear();
    for (auto& l : links_) l = Out{};
  }
  // One cycle; returns the chain output visible next cycle.
  Out step(const Out& in) {
    std::vector<Out> next(stages_.size());
    for (std::size_t k = 0; k < stages_.size(); ++k) next[k] = stages_[k]->step(k == 0 ? in : links_[k - 1]);
    links_ = next;
    return links_.back();
  }
  std::uint64_t sat_total() const {
    std::uint64_t n = 0;
    for (const auto& s : stages_) n += s->sat.count();
    return n;
  }
  int latency() const {
    int d = 0;
    for (const auto& s : stages_) d += s->latency();
    return d;
  }

 private:
  std::vector<std::unique_ptr<RefStage>> stages_;
  std::vector<Out> links_;
};

// ------------------------------------------------------------ RTL driver ----
// Verilator ports are references to the model's storage (CData, IData, QData).
template <class Port>
void set_port(Port& port, std::uint64_t v) {
  port = static_cast<std::remove_reference_t<Port>>(v);
}

// Asynchronous reset: a real falling edge of rst_ni (the initial value of
// the input is random), two clocks in reset, release.
template <class M>
void reset(M& m) {
  m.clk_i = 0;
  m.rst_ni = 1;
  m.eval();
  m.rst_ni = 0;
  m.eval();
  for (int i = 0; i < 2; ++i) {
    m.clk_i = 1;
    m.eval();
    m.clk_i = 0;
    m.eval();
  }
  m.rst_ni = 1;
  m.eval();
}

// A module's first_i (the SDF stages and chains), if it has one.
template <class M, class = void>
struct HasFirst : std::false_type {};
template <class M>
struct HasFirst<M, std::void_t<decltype(std::declval<M&>().first_i)>> : std::true_type {};

// A Verilated stream module with the chain ports (clk_i, rst_ni, clear_i,
// valid_i, x_re_i, x_im_i, valid_o, y_re_o, y_im_o, sat_cnt_o; first_i held
// low: passes start with clear_i, tb_sdf_tokens drives the tokens). Memories and
// registers start with random bits (--x-initial unique, randReset(2)), so
// that a stale word that leaked into a valid output would show.
template <class M>
class Rtl {
 public:
  explicit Rtl(int data_bits, std::uint64_t seed = 1) : w_(data_bits) {
    ctx_.reset(new VerilatedContext);
    ctx_->randReset(2);
    ctx_->randSeed(static_cast<int>(seed));
    m_.reset(new M(ctx_.get()));
    m_->clear_i = 0;
    m_->valid_i = 0;
    m_->x_re_i = 0;
    m_->x_im_i = 0;
    if constexpr (HasFirst<M>::value) m_->first_i = 0;
    reset(*m_);
  }
  ~Rtl() { m_->final(); }
  M& m() { return *m_; }

  // One cycle; returns the outputs visible next cycle, adds the events.
  Out cycle(const Token& t, std::uint64_t& sat) {
    m_->clear_i = t.clear;
    m_->valid_i = t.valid;
    set_port(m_->x_re_i, bits_of(t.re, w_));
    set_port(m_->x_im_i, bits_of(t.im, w_));
    m_->clk_i = 1;
    m_->eval();
    m_->clk_i = 0;
    m_->eval();
    sat += m_->sat_cnt_o;
    Out o;
    o.valid = m_->valid_o != 0;
    o.re = sext(m_->y_re_o, w_);
    o.im = sext(m_->y_im_o, w_);
    return o;
  }

 private:
  int w_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<M> m_;
};

// ------------------------------------------------------------- a pass ----
// A clear cycle, the tokens, then idle cycles until everything drained.
struct PassResult {
  long outputs = 0;
  long first_in = -1, first_out = -1;  // cycles, from the clear cycle = 0
  std::uint64_t sat_rtl = 0, sat_ref = 0;
  bool ok = true;
};

// Runs `tokens` (valid or idle; no clear) as one pass through the RTL and the
// reference; compares every cycle's valid and every valid output. Stops at
// the first mismatch with a message naming the cycle, the output index, the
// input that entered latency cycles earlier, expected and actual.
template <class M>
PassResult run_pass(Rtl<M>& rtl, RefChain& ref, const std::vector<Token>& tokens, const std::string& what) {
  PassResult r;
  const std::uint64_t sat0 = ref.sat_total();
  ref.clear();
  std::vector<Token> seq;
  seq.push_back(Token{true, false, 0, 0});
  seq.insert(seq.end(), tokens.begin(), tokens.end());
  const int drain = ref.latency() + 4;
  for (int i = 0; i < drain; ++i) seq.push_back(Token{});
  for (std::size_t c = 0; c < seq.size(); ++c) {
    const Token& t = seq[c];
    if (t.valid && r.first_in < 0) r.first_in = static_cast<long>(c);
    const Out want = ref.step(Out{t.valid, t.re, t.im});
    const Out got = rtl.cycle(t, r.sat_rtl);
    const bool same = want.valid == got.valid && (!want.valid || (want.re == got.re && want.im == got.im));
    if (!same) {
      const long src = static_cast<long>(c) + 1 - ref.latency();
      std::ostringstream s;
      s << what << ": first mismatch in cycle " << c + 1 << " (output #" << r.outputs << " of the pass)";
      if (src >= 0 && src < static_cast<long>(seq.size()))
        s << ", input of cycle " << src << " (" << (seq[src].valid ? "valid" : "idle") << ", re " << seq[src].re
          << ", im " << seq[src].im << ")";
      s << ": expected " << (want.valid ? "valid" : "not valid") << " (" << want.re << ", " << want.im << "), RTL "
        << (got.valid ? "valid" : "not valid") << " (" << got.re << ", " << got.im << ")";
      ADD_FAILURE() << s.str();
      r.ok = false;
      return r;
    }
    if (got.valid) {
      if (r.first_out < 0) r.first_out = static_cast<long>(c) + 1;
      ++r.outputs;
    }
  }
  r.sat_ref = ref.sat_total() - sat0;
  return r;
}

// ------------------------------------------------------------ stimulus ----
class Stim {
 public:
  Stim(int bits, std::uint64_t seed) : w_(bits), rng_(seed) {}
  std::int64_t uniform(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng_);
  }
  std::int64_t full() { return uniform(min_raw(w_), max_raw(w_)); }
  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }
  // A point in the disk of radius `frac` of full scale.
  void disk(double frac, std::int64_t& re, std::int64_t& im) {
    const double r = frac * static_cast<double>(max_raw(w_));
    for (;;) {
      const double a = std::uniform_real_distribution<double>(-1, 1)(rng_);
      const double b = std::uniform_real_distribution<double>(-1, 1)(rng_);
      if (a * a + b * b <= 1.0) {
        re = static_cast<std::int64_t>(a * r);
        im = static_cast<std::int64_t>(b * r);
        return;
      }
    }
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  int w_;
  std::mt19937_64 rng_;
};

inline void push(std::vector<Token>& v, std::int64_t re, std::int64_t im) { v.push_back(Token{false, true, re, im}); }
inline void idle(std::vector<Token>& v, int n) {
  for (int i = 0; i < n; ++i) v.push_back(Token{});
}
inline void zeros(std::vector<Token>& v, int n) {
  for (int i = 0; i < n; ++i) push(v, 0, 0);
}
// Directed lines of n samples: full scale (max, min, most negative both
// parts, alternating), zero, an impulse, a DC line.
inline void directed_lines(std::vector<Token>& v, int n, int bits) {
  const std::int64_t mx = max_raw(bits), mn = min_raw(bits);
  for (int i = 0; i < n; ++i) push(v, mx, mx);
  for (int i = 0; i < n; ++i) push(v, mn, mn);
  for (int i = 0; i < n; ++i) push(v, mn, mx);
  for (int i = 0; i < n; ++i) push(v, (i & 1) ? mn : mx, (i & 2) ? mn : mx);
  for (int i = 0; i < n; ++i) push(v, 0, 0);
  for (int i = 0; i < n; ++i) push(v, i == 0 ? mx : 0, i == 0 ? mn : 0);
  for (int i = 0; i < n; ++i) push(v, mx / 2 + 1, -(mx / 2 + 1));
}

}  // namespace tbdp
