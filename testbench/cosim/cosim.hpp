// Cosimulation of the RTL loop (rtl/nlcwfs_top.sv, Verilated) against the
// C model (hls/): the same tables and detector words into both, every output
// word, metric, status and cycle count out of each (docs/usage.md,
// "nlcwfs cosim"; testbench/top/ asserts them).
//
//   rtl_sizes()         the grid sizes N for which an RTL model is built
//   rtl_variant_units(n, needed)  whether the top that runs a frame of n has
//                       the GS variant units: at N = 128 always (the default
//                       method's top), at N = 32 when the config needs them
//   run_rtl(t, w, opt)  one frame through the RTL: the tables written through
//                       the register block, the configuration, start, the
//                       words streamed in (random TVALID gaps if asked), the
//                       phase words taken (random TREADY gaps if asked)
//   run_c_model(t, w)   the same frame through hls::reconstruct at the
//                       default widths (the host's kernel instances); with
//                       variant_units, hls::VariantParams (the Vtop32v and
//                       Vtop128 tops); with overlap, its WithOverlap<true>
//                       (the Vtop32vo, Vtop32l4vo, Vtop128o, Vtop128l4o tops)
//   compare(c, r)       bit-exactness: the first differing word, if any
// Bad input (a short or long frame, start while busy, a bad configuration)
// is driven through RtlFrame's fields; every run has a cycle budget and
// reports a hang instead of looping.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hls/gen/table_gen.hpp"

namespace nlcwfs {
namespace cosim {

struct RtlCycles {
  std::uint64_t load = 0, pass_last = 0, pass_min = 0, pass_max = 0, iteration_last = 0, unload = 0, frame = 0;
  std::uint64_t passes = 0;
  std::uint64_t start_to_done = 0;  // counted by the bench: start pulse to done pulse
};

struct RtlOptions {
  double stall_in = 0.0;   // probability that TVALID is low in a cycle
  double stall_out = 0.0;  // probability that TREADY is low in a cycle
  std::uint64_t seed = 1;  // of the stall patterns
  std::string trace_fst;   // a waveform of the run, if set
  bool variant_units = false;  // the top with the GS variant units (n = 32: Vtop32v or Vtop32l4v; n = 128: required)
  int lanes = 1;               // the top with this many lanes (rtl_lanes(): built at n = 32)
  // The top with the passes overlapped (OverlapPasses, hls::Params::kOverlapPasses;
  // rtl_overlap_lanes(): built at n = 32, and at n = 128 with NLCWFS_RTL_OVERLAP_128,
  // with the GS variant units, which it requires).
  bool overlap = false;
  // Called every 65536 cycles with (cycles so far, cycle budget).
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

// One frame's stimulus, normally P planes of N^2 words with TLAST on each
// plane's last word; the error tests bend it.
struct RtlFrame {
  std::vector<std::uint16_t> words;
  std::vector<bool> last;             // TLAST per word; empty: on every plane's last
  bool start_while_busy = false;      // pulse start again during the frame
  long long budget = 0;               // cycles before declaring a hang; 0: from the cycle model
};

struct RtlResult {
  std::uint64_t status = 0;
  std::vector<std::uint16_t> phase;
  std::vector<bool> phase_last;       // TLAST of each phase word
  std::vector<std::uint64_t> metrics;
  RtlCycles cycles;
  bool hung = false;                  // the budget ran out before done
  std::uint64_t words_taken = 0;      // input words the RTL accepted
};

struct ModelResult {
  std::uint64_t status = 0;
  std::vector<std::uint16_t> phase;
  std::vector<std::uint64_t> metrics;
  std::uint64_t load = 0, pass = 0, iteration = 0, unload = 0, frame = 0;  // counted by the C model
  std::uint64_t model_pass = 0, model_iteration = 0, model_frame = 0;     // hls/cycles.hpp
  double bound_iteration = 0;                                              // 2 (P + 1) N^2 / L
  std::uint64_t model_latency = 0;  // hls/cycles.hpp latency: last input word to last phase word
  int lanes = 1;
};

struct Comparison {
  bool bit_exact = false;
  std::string first_difference;  // "phase word 123: C model 0x1a2b, RTL 0x1a2c" or ""
};

std::vector<int> rtl_sizes();
bool rtl_built_for(int n);
bool rtl_variant_units(int n, bool needed);
// The lane counts an RTL model is built for at grid size n (1 for every size).
std::vector<int> rtl_lanes(int n);
// The lane counts an RTL model with the passes overlapped is built for at n
// (1 and 4 at n = 32, and at n = 128 with NLCWFS_RTL_OVERLAP_128; none else).
std::vector<int> rtl_overlap_lanes(int n);

// Throws std::invalid_argument when no RTL model is built for t.n.
RtlResult run_rtl(const hls::TableWords& t, const RtlFrame& frame, const RtlOptions& opt = {});
RtlResult run_rtl(const hls::TableWords& t, const std::vector<std::uint16_t>& words, const RtlOptions& opt = {});
// Several frames, one after the other, through one RTL instance (no reset
// in between: what a frame leaves behind must not change the next).
std::vector<RtlResult> run_rtl_frames(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                      const RtlOptions& opt = {});
// lanes: the C model at that many lanes (the same bits, its clocks); built
// for the lane counts of rtl_lanes. overlap: the C model with the passes
// overlapped (the same bits, its clocks), the twins of the overlapped tops.
ModelResult run_c_model(const hls::TableWords& t, const std::vector<std::uint16_t>& words,
                        bool variant_units = false, int lanes = 1, bool overlap = false);
Comparison compare(const ModelResult& c, const RtlResult& r);

}  // namespace cosim
}  // namespace nlcwfs
