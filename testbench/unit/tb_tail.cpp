// rtl/nlcwfs_tail.sv against the C model's tail unit, hls::tail_unit<P>
// (hls/tail.hpp; PassEngine<P> of hls/pass.hpp calls it for every sample:
// fx::cordic_vector, cordic_rotate, cordic_angle, the metric).
//
// The bench drives whole passes (every pixel address once, in column, row or
// random order) with seeded random and directed samples, random valid gaps
// and junk on idle inputs, and serves the three read ports from memories
// with one cycle of read latency (junk on the data when no read was asked
// for), the phase write port into the RTL's phase memory. Checked, at the
// first mismatch printing the sample, the inputs, expected and actual:
//   - every output exactly Latency cycles after its input (36 at the
//     defaults, 28 at 12 iterations), valid_o nowhere else, y bit-exact;
//   - sat_cnt_o with the output: the model's saturation events of that
//     sample (the rotation's two conversions), 0 without an output;
//   - metric_o equal to the model's sum no later than the cycle the pass's
//     last output is visible, held after it, zeroed by clear_i;
//   - the phase memory after each support pass equal to the model's.
// Directed samples: every pair of {0, +-1, max, min, min + 1, +-2^(W-2), ...}
// (zero input, the most negative value, full scale, the flip, the axes,
// every normalising shift), amplitudes 0 and full scale (saturation). The
// narrow set (hls::Params<32, 10, 10, 12>) is swept over every 10-bit
// (re, im) pair in replace and support mode. Coverage counters (a replica of
// the rotation's and angle's last rounding, for counting only) make sure
// rounding ties, saturations, flips and zero inputs were exercised.
// The GS variant units (VariantUnits = 1, hls::VariantParams<128>): replace
// passes at several relaxations r (the relaxed amplitude, hls/relax.hpp),
// support passes with the pupil-amplitude reset, and a mode sequence, with
// the same checks; the variant inputs are junk for the plain model (ignored).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <deque>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "Vtail_d10_i12.h"
#include "Vtail_d18_i16.h"
#include "Vtail_v_d18_i16.h"
#include "fixedpoint/complex.hpp"
#include "fixedpoint/cordic.hpp"
#include "hls/params.hpp"
#include "hls/tail.hpp"
#include "verilated.h"

namespace {

namespace fx = nlcwfs::fx;

// mode_i encoding of the RTL (mapped onto the C model's hls::TailMode).
enum class Mode : int { plain = 0, replace = 1, support = 2 };
const char* mode_name(Mode m) { return m == Mode::plain ? "plain" : (m == Mode::replace ? "replace" : "support"); }

// ------------------------------------------------------------- golden ----
// The C model's tail unit itself, hls::tail_unit<P> (hls/tail.hpp, called by
// PassEngine<P> in hls/pass.hpp for every sample), on the bench's copies of
// the amplitude plane, pupil and phase memory.
template <class P>
struct Golden {
  using Data = typename P::Data;
  using DataC = fx::complex<Data>;
  using Amp = typename P::Amp;
  using Angle = typename P::Angle;
  static constexpr int kNu = P::kLog2N;
  static constexpr int kN = P::N;

  std::vector<Amp> amp;
  std::vector<std::uint8_t> pupil;
  std::vector<Angle> phase;
  int crop_lo = 0, crop_hi = 0;
  bool pupil_amplitude = false;
  std::uint32_t relax = nlcwfs::hls::KernelConfig::kRelaxOne;
  Amp a0_gain = Amp(0);

  // re, im: the IFFT output's raw bits; a = row N + col.
  DataC tail(std::int64_t re, std::int64_t im, int a, Mode mode, nlcwfs::SaturationCounter* sat, std::uint64_t& acc) {
    using InvOut = typename P::InvOut;
    nlcwfs::hls::TailContext<P> c;
    c.mode = mode == Mode::plain ? nlcwfs::hls::TailMode::plain
                                 : (mode == Mode::replace ? nlcwfs::hls::TailMode::replace : nlcwfs::hls::TailMode::support);
    c.crop_lo = crop_lo;
    c.crop_hi = crop_hi;
    c.amp = amp.data();
    c.pupil = pupil.data();
    c.phase = phase.data();
    c.pupil_amplitude = pupil_amplitude;
    c.relax = relax;
    c.a0_gain = a0_gain;
    const fx::complex<InvOut> x(nlcwfs::from_raw<InvOut>(re), nlcwfs::from_raw<InvOut>(im));
    return nlcwfs::hls::tail_unit<P>(x, a >> kNu, a & (kN - 1), c, *sat, acc);
  }
};

// ----------------------------------------------------- coverage only ----
// Whether the rotation's pre-conversion value of either component is an
// exact rounding tie, and whether the angle accumulator's rounding is one:
// replicas of the last lines of cordic_rotate / cordic_angle, used to count
// what the vectors exercise, never to compute an expected value.
template <class P>
bool rotation_has_tie(std::int64_t amp_raw, const fx::CordicDirections<P::kCordicIters>& dirs) {
  constexpr int G = P::kCordicGuard;
  constexpr int kDrop = P::Wa + G - (P::W - 1);
  std::int64_t x = amp_raw << G, y = 0;
  for (int i = 0; i < P::kCordicIters; ++i) {
    const std::int64_t dx = fx::detail::cordic_shift(y, i), dy = fx::detail::cordic_shift(x, i);
    if (dirs.d(i)) {
      x -= dx;
      y += dy;
    } else {
      x += dx;
      y -= dy;
    }
  }
  const std::int64_t mask = (std::int64_t(1) << kDrop) - 1, half = std::int64_t(1) << (kDrop - 1);
  return ((x & mask) == half) || ((y & mask) == half);  // the sign flip keeps a tie a tie
}
template <class P>
bool angle_has_tie(const fx::CordicDirections<P::kCordicIters>& dirs) {
  constexpr int B = P::kAngleBits + P::kAngleGuard;
  constexpr auto table = fx::cordic_angle_table<P::kCordicIters, B>();
  std::int64_t z = dirs.flip ? -(std::int64_t(1) << (B - 1)) : 0;
  for (int i = 0; i < P::kCordicIters; ++i) z += dirs.d(i) ? table[std::size_t(i)] : -table[std::size_t(i)];
  const std::int64_t mask = (std::int64_t(1) << P::kAngleGuard) - 1;
  return (z & mask) == (std::int64_t(1) << (P::kAngleGuard - 1));
}

struct Coverage {
  long samples = 0, zero_in = 0, flips = 0, sat_events = 0, rot_ties = 0, ang_ties = 0, outside = 0, off_pupil = 0;
  long max_shift = 0;
};

void report(const char* what, const Coverage& c) {
  std::printf("%s: %ld samples, %ld zero inputs, %ld flips, max shift %ld, %ld saturation events, %ld rotation ties, "
              "%ld angle ties, %ld outside the window, %ld off the pupil\n",
              what, c.samples, c.zero_in, c.flips, c.max_shift, c.sat_events, c.rot_ties, c.ang_ties, c.outside,
              c.off_pupil);
}

// ---------------------------------------------------------- the bench ----
struct Sample {
  std::uint32_t re, im;  // raw DataW-bit words
  int a;                 // row * N + col
};

template <class P, class Model, int kLatency>
class TailBench {
 public:
  static constexpr int kN = P::N;
  static constexpr int kNu = P::kLog2N;
  static constexpr int kPix = P::kPixels;
  static constexpr int kW = P::W;
  static constexpr std::uint32_t kMaskW = (1u << kW) - 1;
  static constexpr std::uint32_t kMaskA = (1u << P::Wa) - 1;
  static constexpr int kAngleBits = P::kAngleBits;
  static_assert(kLatency == P::kTailLatency + 1, "the tail's latency is kTailLatency + 1");

  explicit TailBench(std::uint32_t seed) : m_(&ctx_), rng_(seed) {
    amp_raw_.assign(kPix, 0);
    pupil_.assign(kPix, 0);
    phase_rtl_.assign(kPix, 0);
    gold_.amp.assign(kPix, typename P::Amp());
    gold_.pupil.assign(kPix, 0);
    gold_.phase.assign(kPix, typename P::Angle());
    m_.clk_i = 0;
    m_.rst_ni = 0;
    m_.inv_gain2_i = static_cast<std::uint32_t>(nlcwfs::hls::inv_gain2_raw<P>());
    if (P::kVariantUnits) {
      set_variants(false, nlcwfs::hls::KernelConfig::kRelaxOne, 0);
    } else {  // junk: the plain tail ignores them
      m_.pupamp_i = 1;
      m_.relax_i = 0x1d3c7;
      m_.a0g_i = 0x0abcd;
      m_.inv_gain2_i = 0x15555;
    }
    idle_inputs();
    m_.eval();
    for (int i = 0; i < 3; ++i) clock();
    m_.rst_ni = 1;
    clock();
  }

  // Memories (the same contents for the RTL side and the model).
  void set_amp(int a, std::uint32_t raw) {
    amp_raw_[a] = raw & kMaskA;
    gold_.amp[a] = nlcwfs::from_raw<typename P::Amp>(raw & kMaskA);
  }
  void set_pupil(int a, bool on) { pupil_[a] = gold_.pupil[a] = on ? 1 : 0; }
  // The GS variants' per-frame inputs (held for a pass; ignored without the units).
  void set_variants(bool pupamp, std::uint32_t relax, std::uint32_t a0g_raw) {
    gold_.pupil_amplitude = pupamp;
    gold_.relax = relax;
    gold_.a0_gain = nlcwfs::from_raw<typename P::Amp>(a0g_raw & kMaskA);
    m_.pupamp_i = pupamp;
    m_.relax_i = relax;
    m_.a0g_i = a0g_raw & kMaskA;
  }
  void set_phase(int a, std::uint32_t raw) {
    phase_rtl_[a] = raw & 0xffffu;
    gold_.phase[a] = nlcwfs::from_raw<typename P::Angle>(raw & 0xffffu);
  }
  void randomise_memories() {
    for (int a = 0; a < kPix; ++a) {
      // Amplitudes over the whole Amp range (the top third saturates the
      // rotation: K_n A > 1), a few special ones.
      const std::uint32_t r = rng_();
      std::uint32_t amp = r % 8 == 0 ? (r % 16 == 0 ? kMaskA : 0u) : static_cast<std::uint32_t>(rng_()) & kMaskA;
      set_amp(a, amp);
      set_pupil(a, rng_() % 10 < 7);
      set_phase(a, rng_());
    }
  }

  // One clear cycle (no sample in flight).
  void clear() {
    idle_inputs();
    m_.clear_i = 1;
    m_.clk_i = 0;
    m_.eval();
    m_.clk_i = 1;
    m_.eval();
    ++cycle_;
    m_.clear_i = 0;
    acc_ = 0;
    serve_reads_junk();
  }

  // Streams `samples` in `mode` with the detector window [lo, hi); valid gaps
  // with probability gap. False at the first mismatch (reported).
  bool pass(Mode mode, int lo, int hi, const std::vector<Sample>& samples, double gap, Coverage& cov) {
    gold_.crop_lo = lo;
    gold_.crop_hi = hi;
    std::bernoulli_distribution idle(gap);
    std::deque<Expect> q;
    std::size_t next = 0;
    long last_due = -1;
    while (next < samples.size() || !q.empty()) {
      const bool send = next < samples.size() && !idle(rng_);
      m_.mode_i = static_cast<int>(mode);
      m_.crop_lo_i = static_cast<std::uint32_t>(lo);
      m_.crop_hi_i = static_cast<std::uint32_t>(hi);
      m_.clear_i = 0;
      if (send) {
        const Sample& s = samples[next];
        m_.valid_i = 1;
        m_.x_re_i = s.re & kMaskW;
        m_.x_im_i = s.im & kMaskW;
        m_.row_i = static_cast<std::uint32_t>(s.a >> kNu);
        m_.col_i = static_cast<std::uint32_t>(s.a & (kN - 1));
        q.push_back(expect(s, mode, next, cov));
        last_due = q.back().cycle;
        ++next;
      } else {
        junk_sample_inputs();
      }
      m_.clk_i = 0;
      m_.eval();
      if (!check_outputs(q, mode, lo, hi)) return false;
      if (cycle_ == last_due && next == samples.size() && m_.metric_o != acc_) {
        ADD_FAILURE() << mode_name(mode) << ": metric_o = " << m_.metric_o << " in the cycle of the pass's last output, "
                      << "expected " << acc_;
        return false;
      }
      if (!serve_memories()) return false;
      m_.clk_i = 1;
      m_.eval();
      ++cycle_;
      apply_read_data();
    }
    // Idle afterwards: nothing comes out, the metric holds.
    for (int t = 0; t < kLatency + 4; ++t) {
      idle_inputs();
      m_.clk_i = 0;
      m_.eval();
      if (m_.valid_o || m_.sat_cnt_o != 0 || m_.metric_o != acc_ || m_.phase_we_o) {
        ADD_FAILURE() << mode_name(mode) << ": after the pass, +" << t << " cycles: valid_o " << int(m_.valid_o)
                      << " sat_cnt_o " << int(m_.sat_cnt_o) << " phase_we_o " << int(m_.phase_we_o) << " metric_o "
                      << m_.metric_o << " (expected " << acc_ << ")";
        return false;
      }
      if (!serve_memories()) return false;
      m_.clk_i = 1;
      m_.eval();
      ++cycle_;
      apply_read_data();
    }
    return check_phase_memory(mode);
  }

  std::uint64_t metric() const { return acc_; }

 private:
  struct Expect {
    long cycle;
    std::size_t index;
    Sample s;
    std::uint32_t re, im;
    unsigned sat;
    std::uint64_t acc_after;
  };

  Expect expect(const Sample& s, Mode mode, std::size_t index, Coverage& cov) {
    nlcwfs::SaturationCounter sat;
    const auto y = gold_.tail(sign_extend(s.re), sign_extend(s.im), s.a, mode, &sat, acc_);
    Expect e{cycle_ + kLatency, index, s, static_cast<std::uint32_t>(nlcwfs::raw_bits(y.re)) & kMaskW,
             static_cast<std::uint32_t>(nlcwfs::raw_bits(y.im)) & kMaskW, sat.count(), acc_};
    // coverage
    ++cov.samples;
    cov.sat_events += sat.count();
    const auto u_re = nlcwfs::from_raw<typename P::Data>(sign_extend(s.re));
    const auto u_im = nlcwfs::from_raw<typename P::Data>(sign_extend(s.im));
    const auto v = fx::cordic_vector<P::kCordicIters, P::kCordicGuard>(u_re, u_im);
    cov.zero_in += (s.re & kMaskW) == 0 && (s.im & kMaskW) == 0;
    cov.flips += v.dirs.flip;
    cov.max_shift = std::max<long>(cov.max_shift, v.shift);
    const int row = s.a >> kNu, col = s.a & (kN - 1);
    const bool inside = row >= gold_.crop_lo && row < gold_.crop_hi && col >= gold_.crop_lo && col < gold_.crop_hi;
    if (mode == Mode::replace) {
      if (inside)
        cov.rot_ties += rotation_has_tie<P>(amp_raw_[s.a], v.dirs);
      else
        ++cov.outside;
    }
    if (mode == Mode::support) {
      if (gold_.pupil[s.a])
        cov.ang_ties += angle_has_tie<P>(v.dirs);
      else
        ++cov.off_pupil;
    }
    return e;
  }

  bool check_outputs(std::deque<Expect>& q, Mode mode, int lo, int hi) {
    const bool due = !q.empty() && q.front().cycle == cycle_;
    if (bool(m_.valid_o) != due) {
      ADD_FAILURE() << mode_name(mode) << ": cycle " << cycle_ << ": valid_o = " << int(m_.valid_o) << ", expected "
                    << due
                    << (q.empty() ? std::string(" (nothing in flight)")
                                  : " (sample " + std::to_string(q.front().index) + " is due exactly " +
                                        std::to_string(kLatency) + " cycles after its input, in cycle " +
                                        std::to_string(q.front().cycle) + ")");
      return false;
    }
    if (!due) {
      if (m_.sat_cnt_o != 0) {
        ADD_FAILURE() << mode_name(mode) << ": cycle " << cycle_ << ": sat_cnt_o = " << int(m_.sat_cnt_o)
                      << " without an output";
        return false;
      }
      return true;
    }
    const Expect e = q.front();
    q.pop_front();
    if (m_.y_re_o != e.re || m_.y_im_o != e.im || m_.sat_cnt_o != e.sat) {
      const int a = e.s.a;
      ADD_FAILURE() << mode_name(mode) << " [" << lo << ", " << hi << "): first mismatch at sample " << e.index
                    << " (address " << a << " = row " << (a >> kNu) << " col " << (a & (kN - 1)) << "): input re 0x"
                    << std::hex << e.s.re << " im 0x" << e.s.im << ", amp 0x" << amp_raw_[a] << ", pupil "
                    << int(pupil_[a]) << ": expected y 0x" << e.re << " 0x" << e.im << " sat " << e.sat
                    << ", RTL y 0x" << m_.y_re_o << " 0x" << m_.y_im_o << " sat " << int(m_.sat_cnt_o);
      return false;
    }
    return true;
  }

  // Reads of this cycle (data in the next), then the phase write (read-first).
  bool serve_memories() {
    next_amp_ = m_.amp_re_o ? amp_raw_.at(m_.amp_addr_o) : (static_cast<std::uint32_t>(rng_()) & kMaskA);
    next_pupil_ = m_.pupil_re_o ? pupil_.at(m_.pupil_addr_o) : static_cast<std::uint8_t>(rng_() & 1u);
    next_phase_ = m_.phase_re_o ? phase_rtl_.at(m_.phase_raddr_o) : (static_cast<std::uint32_t>(rng_()) & 0xffffu);
    if (m_.pupil_re_o != m_.phase_re_o || (m_.phase_re_o && m_.pupil_addr_o != m_.phase_raddr_o)) {
      ADD_FAILURE() << "cycle " << cycle_ << ": pupil and phase reads differ";
      return false;
    }
    if (m_.phase_we_o) phase_rtl_.at(m_.phase_waddr_o) = m_.phase_wdata_o & 0xffffu;
    return true;
  }
  void apply_read_data() {
    m_.amp_rdata_i = next_amp_;
    m_.pupil_rdata_i = next_pupil_;
    m_.phase_rdata_i = next_phase_;
  }
  void serve_reads_junk() {
    next_amp_ = static_cast<std::uint32_t>(rng_()) & kMaskA;
    next_pupil_ = static_cast<std::uint8_t>(rng_() & 1u);
    next_phase_ = static_cast<std::uint32_t>(rng_()) & 0xffffu;
    apply_read_data();
  }

  bool check_phase_memory(Mode mode) {
    for (int a = 0; a < kPix; ++a) {
      const std::uint32_t want = static_cast<std::uint32_t>(nlcwfs::raw_bits(gold_.phase[a])) & 0xffffu;
      if (phase_rtl_[a] != want) {
        ADD_FAILURE() << mode_name(mode) << ": phase memory at address " << a << ": RTL 0x" << std::hex
                      << phase_rtl_[a] << ", model 0x" << want;
        return false;
      }
    }
    return true;
  }

  void junk_sample_inputs() {
    m_.valid_i = 0;
    m_.x_re_i = static_cast<std::uint32_t>(rng_()) & kMaskW;
    m_.x_im_i = static_cast<std::uint32_t>(rng_()) & kMaskW;
    m_.row_i = static_cast<std::uint32_t>(rng_() % kN);
    m_.col_i = static_cast<std::uint32_t>(rng_() % kN);
  }
  void idle_inputs() {
    m_.clear_i = 0;
    junk_sample_inputs();
  }
  void clock() {
    m_.clk_i = 0;
    m_.eval();
    m_.clk_i = 1;
    m_.eval();
    ++cycle_;
  }
  static std::int64_t sign_extend(std::uint32_t raw) {
    const std::uint32_t r = raw & kMaskW;
    return (r >> (kW - 1)) ? static_cast<std::int64_t>(r) - (std::int64_t(1) << kW) : static_cast<std::int64_t>(r);
  }

  VerilatedContext ctx_;
  Model m_;
  std::mt19937_64 rng_;
  Golden<P> gold_;
  std::vector<std::uint32_t> amp_raw_;
  std::vector<std::uint8_t> pupil_;
  std::vector<std::uint32_t> phase_rtl_;
  std::uint32_t next_amp_ = 0, next_phase_ = 0;
  std::uint8_t next_pupil_ = 0;
  std::uint64_t acc_ = 0;
  long cycle_ = 0;
};

// ------------------------------------------------------ sample streams ----
template <class P>
std::vector<int> addresses(int order, std::mt19937_64& rng) {
  std::vector<int> v(P::kPixels);
  for (int j = 0; j < P::kPixels; ++j) {
    const int line = j >> P::kLog2N, pos = j & (P::N - 1);
    v[j] = order == 0 ? pos * P::N + line : j;  // 0: column pass (hls/pass.hpp address()), 1: row pass
  }
  if (order == 2) std::shuffle(v.begin(), v.end(), rng);
  return v;
}

// Every pair of the special values first, then a random mixture: full
// range, small magnitudes (every normalising shift), near an axis.
template <class P>
std::vector<Sample> samples(const std::vector<int>& addr, std::mt19937_64& rng) {
  constexpr int W = P::W;
  const std::int64_t mx = (std::int64_t(1) << (W - 1)) - 1, mn = -(std::int64_t(1) << (W - 1));
  const std::int64_t q = std::int64_t(1) << (W - 2);
  const std::int64_t special[] = {0, 1, -1, 2, -2, mx, mn, mx - 1, mn + 1, q, -q, q - 1, -q - 1, 3, -3};
  std::vector<std::pair<std::int64_t, std::int64_t>> vals;
  for (std::int64_t a : special)
    for (std::int64_t b : special) vals.push_back({a, b});
  const std::uint32_t mask = (1u << W) - 1;
  std::vector<Sample> s;
  s.reserve(addr.size());
  for (std::size_t j = 0; j < addr.size(); ++j) {
    std::int64_t re, im;
    if (j < vals.size()) {
      re = vals[j].first;
      im = vals[j].second;
    } else {
      auto small = [&]() {  // |v| < 2^b, b = 0 .. W-1: every normalising shift
        const int b = static_cast<int>(rng() % W);
        const std::int64_t v = static_cast<std::int64_t>(rng() & ((std::uint64_t(1) << b) - 1));
        return (rng() & 1u) ? -v - 1 : v;
      };
      auto full = [&]() { return static_cast<std::int64_t>(rng() & mask) + mn; };
      switch (rng() % 5) {
        case 0:
        case 1: re = full(); im = full(); break;
        case 2: re = small(); im = small(); break;
        case 3: re = full(); im = small() >> (rng() % W); break;
        default: re = special[rng() % 15]; im = rng() % 2 ? full() : special[rng() % 15]; break;
      }
      if (re > mx) re = mx;
      if (re < mn) re = mn;
      if (im > mx) im = mx;
      if (im < mn) im = mn;
      if (rng() % 2) std::swap(re, im);
    }
    s.push_back({static_cast<std::uint32_t>(re) & mask, static_cast<std::uint32_t>(im) & mask, addr[j]});
  }
  return s;
}

// ------------------------------------------------------------- tests ----
using PDefault = nlcwfs::hls::Params<128>;
using BenchDefault = TailBench<PDefault, Vtail_d18_i16, 36>;
using PNarrow = nlcwfs::hls::Params<32, 10, 10, 12>;
using BenchNarrow = TailBench<PNarrow, Vtail_d10_i12, 28>;
using PVariant = nlcwfs::hls::VariantParams<128>;
using BenchVariant = TailBench<PVariant, Vtail_v_d18_i16, 44>;

TEST(RtlTail, DefaultPlainPass) {
  BenchDefault b(1);
  std::mt19937_64 rng(11);
  b.randomise_memories();
  Coverage cov;
  ASSERT_TRUE(b.pass(Mode::plain, 32, 96, samples<PDefault>(addresses<PDefault>(0, rng), rng), 0.2, cov));
  ASSERT_TRUE(b.pass(Mode::plain, 0, 128, samples<PDefault>(addresses<PDefault>(1, rng), rng), 0.0, cov));
  report("DefaultPlainPass", cov);
}

TEST(RtlTail, DefaultReplacePasses) {
  BenchDefault b(2);
  std::mt19937_64 rng(12);
  b.randomise_memories();
  // The directed samples sit at the first addresses of a row pass: give them
  // full-scale and zero amplitudes too.
  for (int a = 0; a < 225; ++a) b.set_amp(a, a % 3 == 0 ? 0x1ffffu : (a % 3 == 1 ? 0u : 0x9b74u));
  Coverage cov;
  ASSERT_TRUE(b.pass(Mode::replace, 0, 128, samples<PDefault>(addresses<PDefault>(1, rng), rng), 0.0, cov));
  ASSERT_TRUE(b.pass(Mode::replace, 32, 96, samples<PDefault>(addresses<PDefault>(0, rng), rng), 0.15, cov));
  ASSERT_TRUE(b.pass(Mode::replace, 127, 128, samples<PDefault>(addresses<PDefault>(2, rng), rng), 0.05, cov));
  ASSERT_TRUE(b.pass(Mode::replace, 0, 1, samples<PDefault>(addresses<PDefault>(0, rng), rng), 0.05, cov));
  EXPECT_GT(cov.rot_ties, 100) << "rounding ties of the rotation output";
  EXPECT_GT(cov.sat_events, 100);
  EXPECT_GT(cov.flips, 1000);
  EXPECT_GT(cov.zero_in, 0);
  EXPECT_EQ(cov.max_shift, PDefault::W - 1);
  EXPECT_GT(cov.outside, 1000);
  report("DefaultReplacePasses", cov);
}

TEST(RtlTail, DefaultSupportPassesAndMetric) {
  BenchDefault b(3);
  std::mt19937_64 rng(13);
  b.randomise_memories();
  Coverage cov;
  b.clear();
  ASSERT_TRUE(b.pass(Mode::support, 0, 128, samples<PDefault>(addresses<PDefault>(0, rng), rng), 0.1, cov));
  EXPECT_GT(b.metric(), 0u);
  b.clear();
  // Second loop: the phase memory now holds the first pass's angles.
  ASSERT_TRUE(b.pass(Mode::support, 0, 128, samples<PDefault>(addresses<PDefault>(1, rng), rng), 0.0, cov));
  // Without a clear the metric keeps summing.
  ASSERT_TRUE(b.pass(Mode::support, 0, 128, samples<PDefault>(addresses<PDefault>(2, rng), rng), 0.3, cov));
  EXPECT_GT(cov.ang_ties, 100) << "rounding ties of the angle";
  EXPECT_GT(cov.off_pupil, 1000);
  report("DefaultSupportPassesAndMetric", cov);
}

TEST(RtlTail, DefaultModeSequence) {
  // The loop's order of tail modes in one unit: the state of one pass must
  // not leak into the next.
  BenchDefault b(4);
  std::mt19937_64 rng(14);
  b.randomise_memories();
  Coverage cov;
  const Mode seq[] = {Mode::plain, Mode::replace, Mode::plain, Mode::support, Mode::replace, Mode::support};
  int k = 0;
  for (Mode m : seq) {
    if (m == Mode::support) b.clear();
    ASSERT_TRUE(b.pass(m, 40, 88, samples<PDefault>(addresses<PDefault>(k % 3, rng), rng), 0.05 * k, cov))
        << "pass " << k;
    ++k;
  }
  report("DefaultModeSequence", cov);
}

// Every 10-bit (re, im) pair, replace (full window) and support, with the
// addresses cycling through the 32 x 32 memory (each address once per 1024
// samples: the phase write lands long before the next read of it).
std::vector<Sample> exhaustive_narrow(std::uint32_t offset) {
  constexpr int W = PNarrow::W;
  std::vector<Sample> s;
  s.reserve(std::size_t(1) << (2 * W));
  for (std::uint32_t v = 0; v < (1u << (2 * W)); ++v) {
    const std::uint32_t re = v >> W, im = v & ((1u << W) - 1);
    s.push_back({re, im, static_cast<int>((v + offset) % PNarrow::kPixels)});
  }
  return s;
}

TEST(RtlTail, NarrowExhaustiveReplace) {
  BenchNarrow b(5);
  b.randomise_memories();
  Coverage cov;
  ASSERT_TRUE(b.pass(Mode::replace, 0, 32, exhaustive_narrow(0), 0.0, cov));
  EXPECT_GT(cov.rot_ties, 1000);
  EXPECT_GT(cov.sat_events, 1000);
  EXPECT_EQ(cov.zero_in, 1);
  report("NarrowExhaustiveReplace", cov);
}

TEST(RtlTail, NarrowExhaustiveSupport) {
  BenchNarrow b(6);
  b.randomise_memories();
  Coverage cov;
  b.clear();
  ASSERT_TRUE(b.pass(Mode::support, 0, 32, exhaustive_narrow(17), 0.0, cov));
  EXPECT_GT(cov.ang_ties, 1000);
  report("NarrowExhaustiveSupport", cov);
}

TEST(RtlTail, NarrowPassesWithGaps) {
  BenchNarrow b(7);
  std::mt19937_64 rng(17);
  b.randomise_memories();
  Coverage cov;
  ASSERT_TRUE(b.pass(Mode::plain, 0, 32, samples<PNarrow>(addresses<PNarrow>(0, rng), rng), 0.3, cov));
  ASSERT_TRUE(b.pass(Mode::replace, 8, 24, samples<PNarrow>(addresses<PNarrow>(2, rng), rng), 0.3, cov));
  b.clear();
  ASSERT_TRUE(b.pass(Mode::support, 8, 24, samples<PNarrow>(addresses<PNarrow>(1, rng), rng), 0.3, cov));
  report("NarrowPassesWithGaps", cov);
}

// ------------------------------------------------ GS variant units ----
TEST(RtlTail, VariantRelaxedReplacePasses) {
  BenchVariant b(21);
  std::mt19937_64 rng(31);
  b.randomise_memories();
  for (int a = 0; a < 225; ++a) b.set_amp(a, a % 3 == 0 ? 0x1ffffu : (a % 3 == 1 ? 0u : 0x9b74u));
  Coverage cov;
  // r = 1.3 (the design value), 1 (the plain projection), 0.5, and the
  // largest word (r just below 2: clamps and saturations of R).
  const std::uint32_t words[] = {85197u, 65536u, 32768u, 131071u};
  int k = 0;
  for (std::uint32_t r : words) {
    b.set_variants(k % 2 == 0, r, static_cast<std::uint32_t>(rng()));  // pupamp must not matter here
    ASSERT_TRUE(b.pass(Mode::replace, k == 1 ? 32 : 0, k == 1 ? 96 : 128,
                       samples<PVariant>(addresses<PVariant>(k % 3, rng), rng), 0.1 * k, cov))
        << "relax word " << r;
    ++k;
  }
  EXPECT_GT(cov.sat_events, 100);
  EXPECT_GT(cov.zero_in, 0);
  EXPECT_GT(cov.outside, 1000);
  report("VariantRelaxedReplacePasses", cov);
}

TEST(RtlTail, VariantPupilAmplitudeSupportPasses) {
  BenchVariant b(22);
  std::mt19937_64 rng(32);
  b.randomise_memories();
  Coverage cov;
  b.clear();
  b.set_variants(true, 85197u, 0x09b74u);  // a0 / K_n of a typical frame
  ASSERT_TRUE(b.pass(Mode::support, 0, 128, samples<PVariant>(addresses<PVariant>(0, rng), rng), 0.1, cov));
  EXPECT_GT(b.metric(), 0u);
  b.set_variants(true, 65536u, 0x1ffffu);  // full scale: the rotation saturates
  ASSERT_TRUE(b.pass(Mode::support, 0, 128, samples<PVariant>(addresses<PVariant>(1, rng), rng), 0.0, cov));
  b.clear();
  b.set_variants(false, 85197u, 0x09b74u);  // reset off: u through, as the plain tail
  ASSERT_TRUE(b.pass(Mode::support, 0, 128, samples<PVariant>(addresses<PVariant>(2, rng), rng), 0.2, cov));
  EXPECT_GT(cov.sat_events, 100);
  EXPECT_GT(cov.off_pupil, 1000);
  report("VariantPupilAmplitudeSupportPasses", cov);
}

TEST(RtlTail, VariantModeSequence) {
  BenchVariant b(23);
  std::mt19937_64 rng(33);
  b.randomise_memories();
  b.set_variants(true, 85197u, 0x09b74u);
  Coverage cov;
  const Mode seq[] = {Mode::plain, Mode::replace, Mode::plain, Mode::support, Mode::replace, Mode::support};
  int k = 0;
  for (Mode m : seq) {
    if (m == Mode::support) b.clear();
    ASSERT_TRUE(b.pass(m, 40, 88, samples<PVariant>(addresses<PVariant>(k % 3, rng), rng), 0.05 * k, cov))
        << "pass " << k;
    ++k;
  }
  report("VariantModeSequence", cov);
}

}  // namespace
