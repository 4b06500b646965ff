// The bench side of rtl/nlcwfs_top.sv, for any Verilated model class V of it
// (one per grid size, testbench/cosim/rtl_n*.cpp): the register block's bus,
// the two AXI4-Stream ports with random stalls, the metric monitor, a cycle
// budget and an optional FST waveform. One cycle of the bench:
//   1. drive this cycle's inputs (TVALID/TDATA/TLAST, TREADY, the bus);
//   2. evaluate with the clock low: combinational outputs (TREADY, TVALID,
//      the read bus) now reflect this cycle;
//   3. sample them: a beat moves where both VALID and READY are high;
//   4. raise the clock: the registers take their next values.
// The register map is rtl/nlcwfs_regs.sv's. Lanes: the top's Lanes, the
// words per AXI4-Stream beat (word k in tdata bits [16k +: 16]; TLAST of a
// beat is that of its last word), packed by tdata_words.hpp into the port's
// integer (L <= 4) or VlWide (L = 8, 16). run_frames: the frames of a
// wrapper (rtl_n*.cpp) through one driver. A model Verilated without
// --trace-fst (the NLCWFS_RTL_ALL_LANES tops, testbench/CMakeLists.txt) has
// no trace(); asking it for a waveform is refused.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cosim.hpp"
#include "hls/params.hpp"
#include "tdata_words.hpp"
#include "verilated.h"
#include "verilated_fst_c.h"

namespace nlcwfs {
namespace cosim {

namespace reg {
constexpr std::uint8_t kCtrl = 0x00, kPlanes = 0x01, kMaxIter = 0x02, kCropLo = 0x03, kCropHi = 0x04,
                       kNPupil = 0x05, kTolLo = 0x06, kTolHi = 0x07, kInvLo = 0x08, kInvHi = 0x09,
                       kStatusLo = 0x0A, kStatusHi = 0x0B, kVariants = 0x0E, kRelax = 0x0F, kCycLoad = 0x10, kCycPassLast = 0x11,
                       kCycPassMin = 0x12, kCycPassMax = 0x13, kCycIterLast = 0x14, kCycUnload = 0x15,
                       kCycFrameLo = 0x16, kCycFrameHi = 0x17, kPasses = 0x18, kRelaxEscape = 0x19, kEscapeShift = 0x1A, kId = 0x1F, kTblAddr = 0x20,
                       kTblRe = 0x21, kTblIm = 0x22, kPupilRow = 0x28, kPupilCommit = 0x29, kPupilWord = 0x30,
                       kTiltW = 0x40;  // TILT_W p at 0x40 + 2p (low), 0x41 + 2p (high)
}  // namespace reg

// Whether model V was Verilated with FST tracing (it then has trace()).
template <class V, class = void>
struct HasFstTrace : std::false_type {};
template <class V>
struct HasFstTrace<V, decltype(std::declval<V&>().trace(static_cast<VerilatedFstC*>(nullptr), 0), void())>
    : std::true_type {};

template <class V, int Lanes = 1>
class RtlDriver {
  static_assert(Lanes == 1 || Lanes == 2 || Lanes == 4 || Lanes == 8 || Lanes == 16,
                "RtlDriver: 1, 2, 4, 8 or 16 lanes (the top's Lanes)");

 public:
  explicit RtlDriver(const RtlOptions& opt) : opt_(opt), rng_(opt.seed) {
    ctx_ = std::make_unique<VerilatedContext>();
    if (!opt.trace_fst.empty()) ctx_->traceEverOn(true);
    model_ = std::make_unique<V>(ctx_.get());
    if (!opt.trace_fst.empty()) open_trace(opt.trace_fst);
    idle_inputs();
    model_->rst_ni = 0;
    for (int i = 0; i < 3; ++i) tick();
    model_->rst_ni = 1;
    tick();
  }
  ~RtlDriver() {
    if (fst_) fst_->close();
    model_->final();
  }

  RtlResult run(const hls::TableWords& t, const RtlFrame& frame) {
    const int n = t.n;
    check_id(n);
    write_tables(t);
    write_config(t.config);
    RtlResult r;
    const long long budget = frame.budget > 0 ? frame.budget : default_budget(t);
    // Start through the register block; the frame's first cycle is the next.
    write_reg(reg::kCtrl, 1);
    std::size_t next_word = 0;
    long long cycles = 0;
    std::bernoulli_distribution gap_in(opt_.stall_in), gap_out(opt_.stall_out);
    bool done = false;
    while (!done) {
      if (cycles >= budget) {
        r.hung = true;
        break;
      }
      if (opt_.progress && (cycles & 0xffff) == 0) opt_.progress(static_cast<std::uint64_t>(cycles), budget);
      // 1. inputs
      const bool offer = next_word < frame.words.size() && !(opt_.stall_in > 0 && gap_in(rng_));
      model_->s_axis_tvalid_i = offer;
      if (offer)
        set_beat(model_->s_axis_tdata_i, frame, next_word);
      else
        clear_tdata(model_->s_axis_tdata_i);
      model_->s_axis_tlast_i = offer ? is_last(frame, last_of_beat(frame, next_word), n) : 0;
      model_->m_axis_tready_i = !(opt_.stall_out > 0 && gap_out(rng_));
      model_->start_i = frame.start_while_busy && cycles == 1000;
      // 2. combinational outputs of this cycle
      model_->clk_i = 0;
      model_->eval();
      dump();
      // 3. sample
      if (offer && model_->s_axis_tready_o) {
        next_word += Lanes;
        r.words_taken += Lanes;
      }
      if (model_->m_axis_tvalid_o && model_->m_axis_tready_i) {
        for (int k = 0; k < Lanes; ++k) {
          r.phase.push_back(tdata_word(model_->m_axis_tdata_o, k));
          r.phase_last.push_back(k == Lanes - 1 && model_->m_axis_tlast_o != 0);
        }
      }
      if (model_->metric_valid_o) r.metrics.push_back(model_->metric_o);
      done = model_->done_o != 0;
      // 4. the clock edge
      rise();
      ++cycles;
    }
    idle_inputs();
    tick();
    r.cycles.start_to_done = static_cast<std::uint64_t>(cycles);
    r.status = (std::uint64_t(read_reg(reg::kStatusHi)) << 32) | read_reg(reg::kStatusLo);
    if (!r.hung && r.status != model_->status_o)
      throw std::logic_error("cosim: the STATUS registers and status_o differ");
    r.cycles.load = read_reg(reg::kCycLoad);
    r.cycles.pass_last = read_reg(reg::kCycPassLast);
    r.cycles.pass_min = read_reg(reg::kCycPassMin);
    r.cycles.pass_max = read_reg(reg::kCycPassMax);
    r.cycles.iteration_last = read_reg(reg::kCycIterLast);
    r.cycles.unload = read_reg(reg::kCycUnload);
    r.cycles.frame = (std::uint64_t(read_reg(reg::kCycFrameHi)) << 32) | read_reg(reg::kCycFrameLo);
    r.cycles.passes = read_reg(reg::kPasses);
    return r;
  }

 private:
  void open_trace(const std::string& path) {
    if constexpr (HasFstTrace<V>::value) {
      fst_ = std::make_unique<VerilatedFstC>();
      model_->trace(fst_.get(), 99);
      fst_->open(path.c_str());
      if (!fst_->isOpen()) throw std::runtime_error("cosim: cannot write the waveform " + path);
    } else {
      throw std::invalid_argument("cosim: the RTL top with " + std::to_string(Lanes) +
                                  " lanes is built without waveforms (NLCWFS_RTL_ALL_LANES); --trace is "
                                  "allowed on the tops with 1 or 4 lanes");
    }
  }

  // The beat from word i: Lanes words, zeros past the frame's end.
  template <class T>
  static void set_beat(T& d, const RtlFrame& f, std::size_t i) {
    clear_tdata(d);
    for (int k = 0; k < Lanes; ++k)
      if (i + k < f.words.size()) set_tdata_word(d, k, f.words[i + k]);
  }
  static std::size_t last_of_beat(const RtlFrame& f, std::size_t i) {
    const std::size_t j = i + Lanes - 1;
    return j < f.words.size() ? j : f.words.size() - 1;
  }
  static bool is_last(const RtlFrame& f, std::size_t i, int n) {
    if (!f.last.empty()) return f.last[i];
    return (i + 1) % (std::size_t(n) * n) == 0;
  }

  long long default_budget(const hls::TableWords& t) const {
    const long long nn = static_cast<long long>(t.n) * t.n;
    const long long pass = nn + 4LL * t.n + 256;
    const long long frame = static_cast<long long>(t.config.planes + 1) * nn + 256 +
                            static_cast<long long>(t.config.max_iter) * 2 * (t.config.planes + 1) * pass;
    const double stall = opt_.stall_in > opt_.stall_out ? opt_.stall_in : opt_.stall_out;
    return static_cast<long long>(2.0 * frame / (1.0 - (stall < 0.9 ? stall : 0.9))) + 10000;
  }

  void idle_inputs() {
    model_->s_axis_tvalid_i = 0;
    clear_tdata(model_->s_axis_tdata_i);
    model_->s_axis_tlast_i = 0;
    model_->m_axis_tready_i = 1;
    model_->reg_we_i = 0;
    model_->reg_addr_i = 0;
    model_->reg_wdata_i = 0;
    model_->start_i = 0;
  }
  void dump() {
    if (fst_) fst_->dump(ctx_->time());
    ctx_->timeInc(1);
  }
  void rise() {
    model_->clk_i = 1;
    model_->eval();
    dump();
  }
  void tick() {
    model_->clk_i = 0;
    model_->eval();
    dump();
    rise();
  }
  void write_reg(std::uint8_t addr, std::uint32_t data) {
    model_->reg_we_i = 1;
    model_->reg_addr_i = addr;
    model_->reg_wdata_i = data;
    tick();
    model_->reg_we_i = 0;
  }
  std::uint32_t read_reg(std::uint8_t addr) {
    model_->reg_addr_i = addr;
    model_->clk_i = 0;
    model_->eval();
    return model_->reg_rdata_o;
  }

  void check_id(int n) {
    const std::uint32_t id = read_reg(reg::kId);
    if ((id >> 8) != 0x4e4c43u || static_cast<int>(1u << (id & 0xffu)) != n)
      throw std::logic_error("cosim: the RTL model's ID register 0x" + std::to_string(id) + " is not that of N = " +
                             std::to_string(n));
  }

  void write_tables(const hls::TableWords& t) {
    const int n = t.n, wc = t.coef_bits;
    const std::uint32_t mask = (1u << wc) - 1;
    write_reg(reg::kTblAddr, 0);
    for (std::size_t s = 0; s < t.transfer_re.size(); ++s)
      for (int i = 0; i < n; ++i) {
        write_reg(reg::kTblRe, static_cast<std::uint32_t>(t.transfer_re[s][i]) & mask);
        write_reg(reg::kTblIm, static_cast<std::uint32_t>(t.transfer_im[s][i]) & mask);
      }
    write_reg(reg::kPupilRow, 0);
    for (int y = 0; y < n; ++y) {
      for (int k = 0; k < (n + 31) / 32; ++k) {
        std::uint32_t w = 0;
        for (int b = 0; b < 32 && 32 * k + b < n; ++b)
          if (t.pupil[std::size_t(y) * n + 32 * k + b]) w |= 1u << b;
        write_reg(static_cast<std::uint8_t>(reg::kPupilWord + k), w);
      }
      write_reg(reg::kPupilCommit, 1);
    }
  }

  void write_config(const hls::KernelConfig& c) {
    write_reg(reg::kPlanes, static_cast<std::uint32_t>(c.planes));
    write_reg(reg::kMaxIter, static_cast<std::uint32_t>(c.max_iter));
    write_reg(reg::kCropLo, static_cast<std::uint32_t>(c.crop_lo));
    write_reg(reg::kCropHi, static_cast<std::uint32_t>(c.crop_hi));
    write_reg(reg::kNPupil, static_cast<std::uint32_t>(c.n_pupil));
    write_reg(reg::kTolLo, static_cast<std::uint32_t>(c.tol_sq_n));
    write_reg(reg::kTolHi, static_cast<std::uint32_t>(c.tol_sq_n >> 32));
    write_reg(reg::kInvLo, static_cast<std::uint32_t>(c.inv_npupil));
    write_reg(reg::kInvHi, static_cast<std::uint32_t>(c.inv_npupil >> 32));
    write_reg(reg::kVariants, (c.pupil_amplitude ? 1u : 0u) | (c.tilt_start ? 2u : 0u));
    for (int p = 0; p < hls::KernelConfig::kTiltWeights; ++p) {
      const std::uint64_t w = static_cast<std::uint64_t>(c.tilt_weight[p]);
      write_reg(static_cast<std::uint8_t>(reg::kTiltW + 2 * p), static_cast<std::uint32_t>(w));
      write_reg(static_cast<std::uint8_t>(reg::kTiltW + 2 * p + 1), static_cast<std::uint32_t>(w >> 32));
    }
    write_reg(reg::kRelax, c.relax);
    write_reg(reg::kRelaxEscape, c.relax_escape);
    write_reg(reg::kEscapeShift, std::uint32_t(c.escape_shift));
  }

  RtlOptions opt_;
  std::mt19937_64 rng_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<V> model_;
  std::unique_ptr<VerilatedFstC> fst_;
};

// The frames one after the other through one driver of model V at Lanes.
template <class V, int Lanes>
std::vector<RtlResult> run_frames(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                  const RtlOptions& opt) {
  RtlDriver<V, Lanes> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
