// rtl/nlcwfs_cmul3.sv and rtl/nlcwfs_transfer_mul.sv.
//
// cmul3: every cycle a new operand pair (random, and the extremes: most
// negative and largest data, unit coefficients, the largest pre-sums); the
// exact product (re, im) must equal the C model's cmul4 (fixedpoint/complex.hpp)
// exactly Latency cycles later; a coefficient whose pre-sum does not fit must
// trip the assertion.
//
// transfer multiply: against the C model's MUL process (hls/pass.hpp):
// y = quantise_complex<Spectrum>(cmul4(x, h[step][count & (N - 1)])), then
// LatencyLine(kMulLatency): latency 4, every cycle compared. The table is
// written through the write port (random unit-magnitude factors and directed
// ones: 1, i, -1, -i, 1/2, 0, 1/sqrt 2 (1 + i)), or loaded from the
// generator's <cfg>_transfer.mem; passes switch steps, rewrite a step between
// passes (the last word one cycle before clear_i), and have input gaps.
// Directed data: full scale, most negative, zero, odd values (with h = 1/2:
// exact ties of both parities, counted), and saturation (-1 x most negative).
// Token mode (Tokens = 1, the overlapped passes): passes of PassLen = 2.5
// lines follow each other after junk gaps of random length with no clear_i,
// step_i switched to the next pass's step during the gap, as the frame
// control does when the reader starts it; every output and first_o compared.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "Vcmul3.h"
#include "Vcmul3c5.h"
#include "Vtm128f.h"
#include "Vtm32.h"
#include "Vtm32f.h"
#include "Vtm32t.h"
#include "fixedpoint/fixed.hpp"
#include "tb_datapath.hpp"

namespace {

using namespace tbdp;
namespace hls = nlcwfs::hls;
namespace fx = nlcwfs::fx;

constexpr int kW = 18;
constexpr int kWc = 18;
constexpr std::int64_t kOne = std::int64_t(1) << (kWc - 2);  // 1.0 in Coef

// ================================================================ cmul3 ====
// Operands as raw words; the formats only fix the LSBs, and the product of
// raw words is the raw exact product. fixed<AW, 1> x fixed<BW, 2>: cmul4
// gives fixed<AW + BW + 1, 4>, whose raw value is the cmul3 module's output.
template <int AW, int BW>
std::pair<std::int64_t, std::int64_t> cmul4_raw(std::int64_t ar, std::int64_t ai, std::int64_t br, std::int64_t bi,
                                                bool conj_b) {
  using A = fx::fixed<AW, 1>;
  using B = fx::fixed<BW, 2>;
  const fx::complex<A> a(A::from_raw(ar), A::from_raw(ai));
  const fx::complex<B> b(B::from_raw(br), B::from_raw(conj_b ? -bi : bi));
  const auto p = fx::cmul4(a, b);
  return {static_cast<std::int64_t>(p.re.raw()), static_cast<std::int64_t>(p.im.raw())};
}

struct Operands {
  std::int64_t ar, ai, br, bi;
};

// A coefficient of magnitude <= 1 (what twiddles and transfer factors are).
void unit_coef(Stim& st, int bw, std::int64_t& re, std::int64_t& im, double max_mag = 1.0) {
  const double a = std::uniform_real_distribution<double>(-M_PI, M_PI)(st.rng());
  const double m = std::uniform_real_distribution<double>(0.0, max_mag)(st.rng());
  const double one = std::ldexp(1.0, bw - 2);
  re = static_cast<std::int64_t>(std::nearbyint(m * std::cos(a) * one));
  im = static_cast<std::int64_t>(std::nearbyint(m * std::sin(a) * one));
}

template <class M, int AW, int BW>
void cmul3_test(bool conj_b, int latency, std::uint64_t seed) {
  VerilatedContext ctx;
  ctx.randReset(2);
  M m(&ctx);
  m.valid_i = 0;
  reset(m);
  Stim st(AW, seed);
  std::vector<Operands> ops;
  const std::int64_t amax = max_raw(AW), amin = min_raw(AW), one = std::int64_t(1) << (BW - 2);
  // Directed: extremes of the data times unit coefficients and the largest
  // allowed pre-sums (|b_re| + |b_im| just below 2).
  const std::int64_t avals[] = {amax, amin, 0, 1, -1, amax - 1, amin + 1};
  const std::int64_t bvals[][2] = {{one, 0},       {0, one},          {-one, 0},        {0, -one},
                                   {one, one - 1}, {-one, -one},      {one - 1, -one},  {-one, one - 1},
                                   {0, 0},         {one / 2, one / 2}, {1, -1},         {-one, 0}};
  // Boundary words whose pre-sums (b_re +- b_im, or with conj(b) b_re - b_im
  // and -(b_re + b_im)) still fit BW bits; the assertion rejects the others.
  auto fits = [&](std::int64_t v) { return v >= min_raw(BW) && v <= max_raw(BW); };
  for (std::int64_t ar : avals)
    for (std::int64_t ai : avals)
      for (const auto& b : bvals) {
        const std::int64_t p1 = conj_b ? b[0] - b[1] : b[0] + b[1];
        const std::int64_t p2 = conj_b ? -b[1] - b[0] : b[1] - b[0];
        if (fits(p1) && fits(p2)) ops.push_back({ar, ai, b[0], b[1]});
      }
  for (int i = 0; i < 20000; ++i) {
    Operands o{st.full(), st.full(), 0, 0};
    unit_coef(st, BW, o.br, o.bi);
    ops.push_back(o);
  }
  std::vector<Operands> hist;
  const int n = static_cast<int>(ops.size());
  for (int c = 0; c < n + latency; ++c) {
    const Operands o = c < n ? ops[c] : Operands{0, 0, 0, 0};
    hist.push_back(o);
    m.valid_i = c < n;
    set_port(m.a_re_i, bits_of(o.ar, AW));
    set_port(m.a_im_i, bits_of(o.ai, AW));
    set_port(m.b_re_i, bits_of(o.br, BW));
    set_port(m.b_im_i, bits_of(o.bi, BW));
    m.clk_i = 1;
    m.eval();
    m.clk_i = 0;
    m.eval();
    // Visible in cycle c + 1: the operands of cycle c + 1 - latency.
    const int src = c + 1 - latency;
    if ((m.valid_o != 0) != (src >= 0 && src < n)) {
      ADD_FAILURE() << "cmul3: valid_o = " << int(m.valid_o) << " in cycle " << c + 1 << ", expected the valid_i of cycle "
                    << src;
      m.final();
      return;
    }
    if (src < 0 || src >= n) continue;
    const Operands& s = hist[src];
    const auto want = cmul4_raw<AW, BW>(s.ar, s.ai, s.br, s.bi, conj_b);
    const std::int64_t gre = sext(m.p_re_o, AW + BW + 2), gim = sext(m.p_im_o, AW + BW + 2);
    if (gre != want.first || gim != want.second) {
      ADD_FAILURE() << "cmul3" << (conj_b ? " conj" : "") << ": first mismatch at operand " << src << ": a = ("
                    << s.ar << ", " << s.ai << "), b = (" << s.br << ", " << s.bi << "): expected (" << want.first
                    << ", " << want.second << "), RTL (" << gre << ", " << gim << ") in cycle " << c + 1;
      m.final();
      return;
    }
  }
  m.final();
}

TEST(RtlCmul3, ExactLatency3) { cmul3_test<Vcmul3, 19, 18>(false, 3, 41); }
TEST(RtlCmul3, ConjugateLatency5) { cmul3_test<Vcmul3c5, 18, 18>(true, 5, 42); }

// b = (-1, 1): b_im - b_re = 2 does not fit the 18-bit pre-sum. (Verilator
// prints the assertion to stdout; the death test reads stderr.)
TEST(RtlCmul3DeathTest, PreSumOverflowAsserts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        std::fflush(stdout);
        dup2(STDERR_FILENO, STDOUT_FILENO);
        VerilatedContext ctx;
        Vcmul3 m(&ctx);
        reset(m);
        m.valid_i = 1;
        set_port(m.b_re_i, bits_of(-kOne, 18));
        set_port(m.b_im_i, kOne);
        for (int i = 0; i < 4; ++i) {
          m.clk_i = 1;
          m.eval();
          m.clk_i = 0;
          m.eval();
        }
      },
      "pre-sum");
}

// ====================================================== transfer multiply ====
constexpr int kMaxSteps = hls::Params<32>::kMaxPlanes + 1;  // 9
using Table = std::vector<std::vector<std::pair<std::int64_t, std::int64_t>>>;  // [step][bin] (re, im)

// The C model's MUL process as a reference stage (latency 1 + kMulLatency).
template <class P>
class RefMul final : public RefStage {
 public:
  RefMul(const Table* t, const int* step) : RefStage(1 + P::kMulLatency), t_(t), step_(step) {}

 protected:
  void reset_stage() override { count_ = 0; }
  bool process(std::int64_t re, std::int64_t im, std::int64_t& yre, std::int64_t& yim) override {
    using S = typename P::Spectrum;
    using Coef = typename P::Coef;
    const auto& w = (*t_)[*step_][count_ & (P::N - 1)];
    const fx::complex<S> x(nlcwfs::from_raw<S>(re), nlcwfs::from_raw<S>(im));
    const hls::CoefC<P> h(nlcwfs::from_raw<Coef>(w.first), nlcwfs::from_raw<Coef>(w.second));
    const auto y = fx::quantise_complex<S>(fx::cmul4(x, h), &sat);
    ++count_;
    yre = static_cast<std::int64_t>(nlcwfs::raw_bits(y.re));
    yim = static_cast<std::int64_t>(nlcwfs::raw_bits(y.im));
    return true;
  }

 private:
  const Table* t_;
  const int* step_;
  long count_ = 0;
};

template <class M, class P>
class TmBench {
 public:
  explicit TmBench(std::uint64_t seed) : rtl_(kW, seed), st_(kW, seed), table_(kMaxSteps) {
    for (auto& s : table_) s.assign(P::N, {0, 0});
    ref_.add(std::unique_ptr<RefStage>(new RefMul<P>(&table_, &step_)));
    // The table port idle, then a reset with every input defined.
    rtl_.m().tbl_we_i = 0;
    rtl_.m().tbl_addr_i = 0;
    rtl_.m().tbl_wdata_i = 0;
    rtl_.m().step_i = 0;
    reset(rtl_.m());
  }
  Stim& stim() { return st_; }
  Table& table() { return table_; }

  // One write cycle through the port (nothing in flight).
  void write(int step, int bin, std::int64_t re, std::int64_t im) {
    auto& m = rtl_.m();
    m.tbl_we_i = 1;
    set_port(m.tbl_addr_i, step * P::N + bin);
    set_port(m.tbl_wdata_i, (bits_of(im, kWc) << kWc) | bits_of(re, kWc));
    std::uint64_t sat = 0;
    rtl_.cycle(Token{}, sat);
    m.tbl_we_i = 0;
    EXPECT_EQ(sat, 0u);
    table_[step][bin] = {re, im};
  }
  // A whole step of random factors of magnitude <= 1, bin 0 written last.
  void write_random_step(int step) {
    for (int b = P::N - 1; b >= 0; --b) {
      std::int64_t re, im;
      unit_coef(st_, kWc, re, im);
      write(step, b, re, im);
    }
  }
  PassResult pass(int step, const std::vector<Token>& toks, const std::string& what, bool gaps) {
    step_ = step;
    set_port(rtl_.m().step_i, static_cast<std::uint64_t>(step));
    long in = 0;
    for (const auto& t : toks) in += t.valid ? 1 : 0;
    const PassResult r = run_pass(rtl_, ref_, toks, what);
    if (r.ok) {
      EXPECT_EQ(r.outputs, in) << what << ": outputs";
      EXPECT_EQ(r.sat_rtl, r.sat_ref) << what << ": saturation events";
      if (!gaps) {
        EXPECT_EQ(r.first_out - r.first_in, 4) << what << ": latency";
      }
    }
    return r;
  }
  std::vector<Token> random_lines(int lines, bool gaps, int extra = 0) {
    std::vector<Token> t;
    for (int i = 0; i < lines * P::N + extra; ++i) {
      while (gaps && st_.chance(0.3)) idle(t, 1);
      std::int64_t re, im;
      st_.disk(1.0, re, im);
      push(t, re, im);
    }
    return t;
  }

 private:
  Rtl<M> rtl_;
  Stim st_;
  Table table_;
  int step_ = 0;
  RefChain ref_;
};

struct TieCount {
  int floor_even = 0, floor_odd = 0;
  void add(std::int64_t v, int drop) {
    if (!is_tie(v, drop)) return;
    (((v >> drop) & 1) ? floor_odd : floor_even)++;
  }
};

// Directed factors (re, im) in Coef raw: 1, i, -1, -i, 1/2, i/2, 0, (1 + i)/sqrt 2,
// (-1 + i)/sqrt 2, one LSB, minus one LSB, (1 - i)/2.
std::vector<std::pair<std::int64_t, std::int64_t>> directed_factors() {
  const std::int64_t r = static_cast<std::int64_t>(std::nearbyint(kOne / std::sqrt(2.0)));
  return {{kOne, 0}, {0, kOne}, {-kOne, 0}, {0, -kOne}, {kOne / 2, 0}, {0, kOne / 2}, {0, 0},
          {r, r},    {-r, r},   {1, 0},     {-1, 0},    {kOne / 2, -kOne / 2}};
}

TEST(RtlTransferMul, WritePortN32) {
  using P = hls::Params<32>;
  TmBench<Vtm32, P> b(51);
  const int n = P::N;
  const auto dir = directed_factors();
  for (int s = kMaxSteps - 1; s >= 1; --s) b.write_random_step(s);
  // Step 0: the directed factors repeated over the bins, bin 0 last (one
  // cycle before the pass's clear_i).
  for (int bin = n - 1; bin >= 0; --bin) b.write(0, bin, dir[bin % dir.size()].first, dir[bin % dir.size()].second);

  // Directed data, one line each: full scale, most negative, most negative
  // real part, odd small values (ties with h = 1/2), zero, +-1 LSB, random.
  std::vector<Token> t;
  const std::int64_t mx = max_raw(kW), mn = min_raw(kW);
  for (int i = 0; i < n; ++i) push(t, mx, mx);
  for (int i = 0; i < n; ++i) push(t, mn, mn);
  for (int i = 0; i < n; ++i) push(t, mn, 0);
  for (int i = 0; i < n; ++i) push(t, 2 * b.stim().uniform(-100, 100) + 1, 2 * b.stim().uniform(-100, 100) + 1);
  for (int i = 0; i < n; ++i) push(t, 0, 0);
  for (int i = 0; i < n; ++i) push(t, (i & 1) ? 1 : -1, (i & 2) ? 1 : -1);
  for (int i = 0; i < 2 * n; ++i) push(t, b.stim().full(), b.stim().full());
  TieCount ties;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto& h = b.table()[0][i % n];
    ties.add(t[i].re * h.first - t[i].im * h.second, kWc - 2);
    ties.add(t[i].re * h.second + t[i].im * h.first, kWc - 2);
  }
  EXPECT_GT(ties.floor_even, 0);
  EXPECT_GT(ties.floor_odd, 0);
  PassResult r = b.pass(0, t, "N32 step 0 directed", false);
  if (!r.ok) return;
  EXPECT_GT(r.sat_ref, 0u) << "-1 x most negative and (1 + i)/sqrt 2 x full scale must saturate";
  std::printf("[ directed ] ties %d + %d, saturation events %llu\n", ties.floor_even, ties.floor_odd,
              static_cast<unsigned long long>(r.sat_ref));

  if (!b.pass(3, b.random_lines(3, true), "N32 step 3 gaps", true).ok) return;
  if (!b.pass(8, b.random_lines(2, false), "N32 step 8", false).ok) return;
  b.write_random_step(0);  // rewritten between passes
  if (!b.pass(0, b.random_lines(3, false), "N32 step 0 rewritten", false).ok) return;
  if (!b.pass(0, b.random_lines(1, false), "N32 step 0 again", false).ok) return;
  // Passes that end inside a line: clear_i must restart the bin count (a
  // count that only wrapped mod N would be off in the next pass).
  if (!b.pass(5, b.random_lines(1, false, n / 2 + 3), "N32 step 5, 1.5 lines + 3", false).ok) return;
  if (!b.pass(5, b.random_lines(2, false, 1), "N32 step 5, 2 lines + 1", false).ok) return;
  b.pass(2, b.random_lines(2, false), "N32 step 2", false);
}

// Table from the generator's file: unit phase factors (or 0) by construction.
template <class M, class P>
void file_test(const std::string& file, std::uint64_t seed, int lines) {
  TmBench<M, P> b(seed);
  const auto words = read_mem_complex(gen_path(file), kWc);
  ASSERT_EQ(words.size() % P::N, 0u) << file;
  const int steps = static_cast<int>(words.size()) / P::N;
  ASSERT_GE(steps, 2);
  ASSERT_LE(steps, kMaxSteps);
  for (int s = 0; s < steps; ++s)
    for (int i = 0; i < P::N; ++i) {
      const auto w = words[static_cast<std::size_t>(s) * P::N + i];
      const double m = std::hypot(double(w.first), double(w.second)) / double(kOne);
      EXPECT_TRUE(m == 0.0 || std::abs(m - 1.0) < 1e-4) << file << ": step " << s << " bin " << i << " |h| = " << m;
      b.table()[s][i] = w;
    }
  for (int s = 0; s < steps; ++s)
    if (!b.pass(s, b.random_lines(lines, s == 1), file + " step " + std::to_string(s), s == 1).ok) return;
  // Overwrite a loaded step through the port.
  b.write_random_step(1);
  b.pass(1, b.random_lines(lines, false), file + " step 1 rewritten", false);
}

// Token mode: the C model's MUL of hls/pass.hpp (mul_j_ restarted on
// `first`, the step of the token's pass), junk tokens zero.
TEST(RtlTransferMul, TokensN32) {
  using P = hls::Params<32>;
  using S = P::Spectrum;
  using Coef = P::Coef;
  constexpr int kPassLen = 80;  // 2.5 lines: a pass need not end on a line (tilt rows)
  Stim st(kW, 54);
  VerilatedContext ctx;
  ctx.randReset(2);
  ctx.randSeed(54);
  Vtm32t m(&ctx);
  m.clear_i = 0;
  m.valid_i = 0;
  m.first_i = 0;
  m.tbl_we_i = 0;
  m.step_i = 0;
  reset(m);
  auto clock = [&] {
    m.clk_i = 1;
    m.eval();
    m.clk_i = 0;
    m.eval();
  };
  Table table(kMaxSteps);
  for (int k = 0; k < kMaxSteps; ++k) {
    table[k].resize(P::N);
    for (int b = 0; b < P::N; ++b) {
      std::int64_t re, im;
      unit_coef(st, kWc, re, im);
      if (b % 7 == 0) re = -kOne, im = 0;  // -1 x most negative saturates
      table[k][b] = {re, im};
      m.tbl_we_i = 1;
      set_port(m.tbl_addr_i, k * P::N + b);
      set_port(m.tbl_wdata_i, (bits_of(im, kWc) << kWc) | bits_of(re, kWc));
      clock();
    }
  }
  m.tbl_we_i = 0;
  m.clear_i = 1;
  clock();
  m.clear_i = 0;
  std::vector<int> steps;
  for (int p = 0; p < 12; ++p) steps.push_back(static_cast<int>(st.uniform(0, kMaxSteps - 1)));
  // The reader starts the first pass long before its first token reaches
  // the multiply: step_i holds that pass's step from then on.
  set_port(m.step_i, static_cast<std::uint64_t>(steps[0]));
  clock();

  // Reference: the expected output of each cycle's input, 4 cycles later.
  struct Exp {
    bool valid = false, first = false;
    std::int64_t re = 0, im = 0;
  };
  std::deque<Exp> line(3, Exp{});
  SaturationCounter sat_ref;
  std::uint64_t sat_rtl = 0;
  int pass_step = -1, k = 0, firsts = 0;
  const int passes = static_cast<int>(steps.size());
  long cycle = 0;
  bool ok = true;
  auto run = [&](bool valid, bool first, std::int64_t re, std::int64_t im, int step_now) {
    m.valid_i = valid;
    m.first_i = first;
    set_port(m.step_i, static_cast<std::uint64_t>(step_now));
    set_port(m.x_re_i, bits_of(re, kW));
    set_port(m.x_im_i, bits_of(im, kW));
    Exp e;
    if (valid) {
      if (first) {
        pass_step = step_now;
        k = 0;
      }
      const bool real = pass_step >= 0 && k < kPassLen;
      std::pair<std::int64_t, std::int64_t> w{0, 0};
      if (real) w = table[pass_step][k % P::N];
      const fx::complex<S> x(nlcwfs::from_raw<S>(re), nlcwfs::from_raw<S>(im));
      const hls::CoefC<P> h(nlcwfs::from_raw<Coef>(w.first), nlcwfs::from_raw<Coef>(w.second));
      const auto y = fx::quantise_complex<S>(fx::cmul4(x, h), &sat_ref);
      e = Exp{true, first, static_cast<std::int64_t>(nlcwfs::raw_bits(y.re)),
              static_cast<std::int64_t>(nlcwfs::raw_bits(y.im))};
      if (real) ++k;
    }
    line.push_back(e);
    clock();
    ++cycle;
    const Exp want = line.front();
    line.pop_front();
    sat_rtl += m.sat_cnt_o;
    const bool got_valid = m.valid_o != 0, got_first = m.first_o != 0;
    const std::int64_t gre = sext(m.y_re_o, kW), gim = sext(m.y_im_o, kW);
    if (ok && (got_valid != want.valid || (want.valid && (gre != want.re || gim != want.im || got_first != want.first)))) {
      ADD_FAILURE() << "tokens, cycle " << cycle << ": RTL " << got_valid << " (" << gre << ", " << gim << ") first "
                    << got_first << ", C model " << want.valid << " (" << want.re << ", " << want.im << ") first "
                    << want.first;
      ok = false;
    }
    firsts += got_valid && got_first ? 1 : 0;
  };
  int step_now = steps[0];
  for (int p = 0; p < passes && ok; ++p) {
    for (int i = 0; i < kPassLen; ++i) {
      while (p % 3 == 2 && st.chance(0.3)) run(false, false, 0, 0, step_now);
      std::int64_t re, im;
      st.disk(1.0, re, im);
      if (p % 4 == 3 && i < P::N) re = im = min_raw(kW);  // -1 x most negative and friends saturate
      run(true, i == 0, re, im, step_now);
    }
    // The gap: junk; the reader starts the next pass (step_i changes) some
    // clocks before its first token reaches the multiply.
    const int gap = static_cast<int>(st.uniform(P::N / 2, 3 * P::N));
    const int switch_at = static_cast<int>(st.uniform(0, gap - 1));
    for (int i = 0; i < gap; ++i) {
      if (i == switch_at && p + 1 < passes) step_now = steps[p + 1];
      run(true, false, 0, 0, step_now);
    }
  }
  for (int i = 0; i < 6; ++i) run(false, false, 0, 0, step_now);
  EXPECT_EQ(firsts, passes);
  EXPECT_EQ(sat_rtl, sat_ref.count());
  EXPECT_GT(sat_ref.count(), 0u);
  std::printf("[ tokens ] %d passes, %llu saturation events\n", passes,
              static_cast<unsigned long long>(sat_ref.count()));
  m.final();
}

TEST(RtlTransferMul, FileN32) { file_test<Vtm32f, hls::Params<32>>("default_dr4_transfer.mem", 52, 3); }
TEST(RtlTransferMul, FileN128) { file_test<Vtm128f, hls::Params<128>>("default_dr8_transfer.mem", 53, 3); }

}  // namespace
