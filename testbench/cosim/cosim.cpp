// Dispatch of a frame to the RTL model of its size, the C model's run of the
// same frame, and the bit-exact comparison (cosim.hpp).
#include "cosim.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "hls/cycles.hpp"
#include "hls/host/host_run.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<int> rtl_sizes() { return {32, 128}; }

bool rtl_variant_units(int n, bool needed) { return n == 128 || needed; }

// N = 32: 1 and 4 lanes in every build (CI's), 2, 8 and 16 with
// NLCWFS_RTL_ALL_LANES (testbench/CMakeLists.txt; docs/usage.md, "cosim").
std::vector<int> rtl_lanes(int n) {
#ifdef NLCWFS_RTL_ALL_LANES
  if (n == 32) return {1, 2, 4, 8, 16};
#else
  if (n == 32) return {1, 4};
#endif
  return {1};
}

// N = 32: 1 and 4 lanes in every build, 2, 8 and 16 with NLCWFS_RTL_ALL_LANES;
// N = 128: 1 and 4 with NLCWFS_RTL_OVERLAP_128.
std::vector<int> rtl_overlap_lanes(int n) {
#ifdef NLCWFS_RTL_ALL_LANES
  if (n == 32) return {1, 2, 4, 8, 16};
#else
  if (n == 32) return {1, 4};
#endif
#ifdef NLCWFS_RTL_OVERLAP_128
  if (n == 128) return {1, 4};
#endif
  return {};
}

namespace {

using RtlRun = std::vector<RtlResult> (*)(const hls::TableWords&, const std::vector<RtlFrame>&, const RtlOptions&);

// The N = 32 top with `lanes` lanes, or null if none is built.
RtlRun n32_lane_top(int lanes, bool variant_units) {
  switch (lanes) {
    case 4: return variant_units ? &run_rtl_n32l4v : &run_rtl_n32l4;
#ifdef NLCWFS_RTL_ALL_LANES
    case 2: return variant_units ? &run_rtl_n32l2v : &run_rtl_n32l2;
    case 8: return variant_units ? &run_rtl_n32l8v : &run_rtl_n32l8;
    case 16: return variant_units ? &run_rtl_n32l16v : &run_rtl_n32l16;
#endif
    default: return nullptr;
  }
}

// The C model twin of the N = 32 top with L lanes.
template <int L>
hls::KernelFn n32_kernel(bool variant_units) {
  return variant_units ? &hls::run_kernel<hls::VariantParams<32>::WithLanes<L>>
                       : &hls::run_kernel<hls::DefaultParams<32>::WithLanes<L>>;
}

hls::KernelFn n32_lane_kernel(int lanes, bool variant_units) {
  switch (lanes) {
    case 4: return n32_kernel<4>(variant_units);
#ifdef NLCWFS_RTL_ALL_LANES
    case 2: return n32_kernel<2>(variant_units);
    case 8: return n32_kernel<8>(variant_units);
    case 16: return n32_kernel<16>(variant_units);
#endif
    default: return nullptr;
  }
}

}  // namespace

bool rtl_built_for(int n) {
  const auto s = rtl_sizes();
  return std::find(s.begin(), s.end(), n) != s.end();
}

std::vector<RtlResult> run_rtl_frames(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                      const RtlOptions& opt) {
  if (t.coef_bits != 18 || t.cordic_angles.size() != 16)
    throw std::invalid_argument("cosim: the RTL is built at the default widths (coefficients 18 bits, CORDIC 16)");
  if (opt.overlap) {
    // The overlapped tops: N = 32, 1 and 4 lanes, with the GS variant units
    // (testbench/CMakeLists.txt, NLCWFS_RTL_OVERLAP_TOPS).
    if (!opt.variant_units)
      throw std::invalid_argument("cosim: the overlapped RTL models have the GS variant units; run them with "
                                  "variant_units set, a plain config included");
    if (t.n == 32 && opt.lanes == 1) return run_rtl_n32vo(t, frames, opt);
    if (t.n == 32 && opt.lanes == 4) return run_rtl_n32l4vo(t, frames, opt);
#ifdef NLCWFS_RTL_ALL_LANES
    if (t.n == 32 && opt.lanes == 2) return run_rtl_n32l2vo(t, frames, opt);
    if (t.n == 32 && opt.lanes == 8) return run_rtl_n32l8vo(t, frames, opt);
    if (t.n == 32 && opt.lanes == 16) return run_rtl_n32l16vo(t, frames, opt);
#endif
#ifdef NLCWFS_RTL_OVERLAP_128
    if (t.n == 128 && opt.lanes == 1) return run_rtl_n128o(t, frames, opt);
    if (t.n == 128 && opt.lanes == 4) return run_rtl_n128l4o(t, frames, opt);
#endif
    std::ostringstream s;
    s << "cosim: no RTL model with the passes overlapped and " << opt.lanes << " lanes for n = " << t.n
      << "; built lanes at n = " << t.n << ":";
    for (int l : rtl_overlap_lanes(t.n)) s << " " << l;
    if (rtl_overlap_lanes(t.n).empty()) s << " none";
    throw std::invalid_argument(s.str());
  }
  if (opt.lanes != 1) {
    const RtlRun run = t.n == 32 ? n32_lane_top(opt.lanes, opt.variant_units) : nullptr;
    if (run) return run(t, frames, opt);
    std::ostringstream s;
    s << "cosim: no RTL model with " << opt.lanes << " lanes for n = " << t.n << "; built lanes at n = " << t.n << ":";
    for (int l : rtl_lanes(t.n)) s << " " << l;
    throw std::invalid_argument(s.str());
  }
  // N = 32: a plain top and one with the variant units; N = 128: the
  // default method's top, with them (testbench/CMakeLists.txt).
  if (t.n == 32) return opt.variant_units ? run_rtl_n32v(t, frames, opt) : run_rtl_n32(t, frames, opt);
  if (t.n == 128) {
    if (!opt.variant_units)
      throw std::invalid_argument("cosim: the RTL model of n = 128 has the GS variant units; run it with "
                                  "variant_units set (rtl_variant_units(128, ...)), a plain config included");
    return run_rtl_n128(t, frames, opt);
  }
  std::ostringstream s;
  s << "cosim: no RTL model for n = " << t.n << "; built:";
  for (int n : rtl_sizes()) s << " " << n;
  throw std::invalid_argument(s.str());
}

RtlResult run_rtl(const hls::TableWords& t, const RtlFrame& frame, const RtlOptions& opt) {
  return run_rtl_frames(t, {frame}, opt).front();
}

RtlResult run_rtl(const hls::TableWords& t, const std::vector<std::uint16_t>& words, const RtlOptions& opt) {
  RtlFrame f;
  f.words = words;
  return run_rtl(t, f, opt);
}

ModelResult run_c_model(const hls::TableWords& t, const std::vector<std::uint16_t>& words, bool variant_units,
                        int lanes, bool overlap) {
  hls::FixedWidths w;
  hls::KernelFn fn = nullptr;
  const bool default_widths = t.coef_bits == 18 && t.cordic_angles.size() == 16;
  if (overlap) {
    // The twins of the Vtop32vo and Vtop32l4vo models.
    if (t.n == 32 && default_widths && variant_units && lanes == 1)
      fn = &hls::run_kernel<hls::VariantParams<32>::WithOverlap<true>>;
    if (t.n == 32 && default_widths && variant_units && lanes == 4)
      fn = &hls::run_kernel<hls::VariantParams<32>::WithLanes<4>::WithOverlap<true>>;
#ifdef NLCWFS_RTL_ALL_LANES
    if (t.n == 32 && default_widths && variant_units && lanes == 2)
      fn = &hls::run_kernel<hls::VariantParams<32>::WithLanes<2>::WithOverlap<true>>;
    if (t.n == 32 && default_widths && variant_units && lanes == 8)
      fn = &hls::run_kernel<hls::VariantParams<32>::WithLanes<8>::WithOverlap<true>>;
    if (t.n == 32 && default_widths && variant_units && lanes == 16)
      fn = &hls::run_kernel<hls::VariantParams<32>::WithLanes<16>::WithOverlap<true>>;
#endif
#ifdef NLCWFS_RTL_OVERLAP_128
    if (t.n == 128 && default_widths && variant_units && lanes == 1)
      fn = &hls::run_kernel<hls::VariantParams<128>::WithOverlap<true>>;
    if (t.n == 128 && default_widths && variant_units && lanes == 4)
      fn = &hls::run_kernel<hls::VariantParams<128>::WithLanes<4>::WithOverlap<true>>;
#endif
  } else if (lanes == 1) {
    const hls::KernelInstance* inst = hls::find_instance(t.n, w, variant_units);
    if (inst) fn = inst->fn;
  } else if (t.n == 32 && default_widths) {
    // The twins of the Vtop32l<L> and Vtop32l<L>v models.
    fn = n32_lane_kernel(lanes, variant_units);
  }
  if (!fn)
    throw std::invalid_argument("cosim: no C model instance for n = " + std::to_string(t.n) +
                                (variant_units ? " with the GS variant units" : "") + " at " +
                                std::to_string(lanes) + " lanes" + (overlap ? ", the passes overlapped" : ""));
  hls::KernelRun run;
  run.tables = &t;
  run.words = &words;
  const hls::KernelResult k = fn(run);
  ModelResult m;
  m.status = k.status.pack();
  m.phase = k.phase;
  m.metrics = k.metrics;
  m.load = static_cast<std::uint64_t>(k.cycles.load);
  m.pass = static_cast<std::uint64_t>(k.cycles.pass_last);
  m.iteration = k.status.iterations > 0 ? static_cast<std::uint64_t>(k.cycles.passes / k.status.iterations) : 0;
  m.unload = static_cast<std::uint64_t>(k.cycles.unload);
  m.frame = static_cast<std::uint64_t>(k.cycles.total());
  m.model_pass = static_cast<std::uint64_t>(k.model.pass());
  m.model_iteration = static_cast<std::uint64_t>(k.model.iteration());
  m.model_frame = static_cast<std::uint64_t>(k.model.frame(k.status.iterations));
  m.bound_iteration = k.model.bound();
  m.model_latency = static_cast<std::uint64_t>(k.model.latency(k.status.iterations));
  m.lanes = k.model.lanes;
  return m;
}

namespace {
std::string hex(std::uint64_t v) {
  char b[32];
  std::snprintf(b, sizeof b, "0x%llx", static_cast<unsigned long long>(v));
  return b;
}
}  // namespace

Comparison compare(const ModelResult& c, const RtlResult& r) {
  Comparison cmp;
  if (r.hung) {
    cmp.first_difference = "the RTL did not finish within its cycle budget";
    return cmp;
  }
  if (c.status != r.status) {
    cmp.first_difference = "status word: C model " + hex(c.status) + ", RTL " + hex(r.status);
    return cmp;
  }
  for (std::size_t i = 0; i < c.metrics.size() || i < r.metrics.size(); ++i) {
    if (i >= c.metrics.size() || i >= r.metrics.size() || c.metrics[i] != r.metrics[i]) {
      cmp.first_difference = "metric of loop " + std::to_string(i + 1) + ": C model " +
                             (i < c.metrics.size() ? hex(c.metrics[i]) : "none") + ", RTL " +
                             (i < r.metrics.size() ? hex(r.metrics[i]) : "none");
      return cmp;
    }
  }
  for (std::size_t i = 0; i < c.phase.size() || i < r.phase.size(); ++i) {
    if (i >= c.phase.size() || i >= r.phase.size() || c.phase[i] != r.phase[i]) {
      std::size_t n = 1;
      while (n * n < c.phase.size()) ++n;
      cmp.first_difference = "phase word " + std::to_string(i) + " (row " + std::to_string(i / n) + ", column " +
                             std::to_string(i % n) + "): C model " +
                             (i < c.phase.size() ? hex(c.phase[i]) : "none") + ", RTL " +
                             (i < r.phase.size() ? hex(r.phase[i]) : "none");
      return cmp;
    }
    if (r.phase_last[i] != (i + 1 == r.phase.size())) {
      cmp.first_difference = "TLAST of phase word " + std::to_string(i) + " is " + (r.phase_last[i] ? "1" : "0");
      return cmp;
    }
  }
  cmp.bit_exact = true;
  return cmp;
}

}  // namespace cosim
}  // namespace nlcwfs
