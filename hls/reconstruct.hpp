// The kernel: one frame of the multi-plane GS loop (docs/architecture.md,
// "The GS loop" and "Hardware architecture"; the fixed-point twin of
// model/gs.cpp), clock-stepped in every phase so that the clocks it counts are
// the RTL's (hls/cycles.hpp):
//
//   check:  a configuration outside KernelConfig's rules stops the frame
//           before any word is read: status bad_config.
//   load:   P intensity planes of N^2 16-bit detector words (row-major, in the
//           plane order of the tables, TLAST on each plane's last word), L =
//           Params::kLanes words per clock, each into a square-root
//           pipeline of kSqrtLatency:
//           A = sqrt(word) 2^-9 / K_n (fixedpoint/sqrt.hpp, CORDIC gain
//           folded in) into the amplitude memory. The words of plane 1 inside
//           the detector window are summed, and the phase memory is cleared,
//           as plane 1 streams in. A TLAST before a plane's last word (short
//           plane) stops the frame at once; a plane's last word without TLAST
//           (long plane) stops it after the rest of the frame, up to the next
//           TLAST, has been read and dropped. Either way the status holds only
//           the error bit and no phase word is written.
//   a0:     the start amplitude a0 = sqrt(sum / n_pupil) 2^-9, the model's
//           "plane-1 energy spread over the pupil": a serial multiply by the
//           1/n_pupil word (one bit per clock, kMeanLatency) and a serial
//           square root (one root bit per clock, kA0Latency). With the
//           variant units (Params::kVariantUnits) also a0 / K_n for the
//           pupil-amplitude reset: a serial multiply by the 1/K_n word (one
//           bit per clock) and a rounding, kA0GainLatency.
//   tilt:   with tilt_start (variant units), the slopes of the planes'
//           intensity centroids, from moment sums the load keeps per plane
//           (hls/tilt.hpp): 2 P kTiltStepClocks.
//   loop:   for it < max_iter:
//             for k < P: row pass (step k), column pass (step k, replace
//                        the amplitude with plane k's inside the window)
//             row pass (step P), column pass (step P, pupil support, angle,
//                        metric = sum over the pupil of (angle - previous)^2;
//                        with pupil_amplitude, a0 along the angle on the pupil)
//             metric -> metric stream; stop when metric < tol_sq_n
//           The first row pass of the frame reads a0 on the pupil (flat
//           phase) instead of the buffer; with tilt_start a0 e^{i tilt}
//           through the rotator, kTiltLatency clocks more in that pass.
//           Each pass is given the one after it; with Params::
//           kOverlapPasses the engine begins it before this one has drained
//           (hls/pass.hpp), and drops it when the frame stops.
//   unload: the last loop's pupil angles (16-bit turns, 0 outside the pupil),
//           row-major, L per clock after one read clock, TLAST on the last.
// Memories: L banks each (hls/banks.hpp); the lanes change the clocks, never
// a value (docs/architecture.md, "Lanes").
//   status: the 64-bit word of hls/params.hpp Status.
//
// Interfaces: the three streams (AXI4-Stream in hardware), the tables (ROM or
// memory ports, hls/top.cpp) and the working memories, all passed in; the
// clocks go to an optional Probe (host instrumentation; the synthesis top
// passes none, NoProbe compiles to nothing).
#pragma once

#include <cstdint>

#include "fixedpoint/saturation.hpp"
#include "fixedpoint/sqrt.hpp"
#include "fixedpoint/types.hpp"
#include "hls/banks.hpp"
#include "hls/latency_line.hpp"
#include "hls/params.hpp"
#include "hls/pass.hpp"
#include "hls/stream.hpp"
#include "hls/tables.hpp"
#include "hls/tilt.hpp"

namespace nlcwfs {
namespace hls {

// Depths of the C model's streams: deep enough for a whole frame, since the
// host fills the input before calling and drains the outputs after. (In
// synthesis the streams are the top's AXI4-Stream ports.)
template <class P>
using IntensityStream = Stream<AxisWord, P::kMaxPlanes * P::kPixels + 1>;
template <class P>
using PhaseStream = Stream<AxisWord, P::kPixels>;
template <class P>
using MetricStream = Stream<std::uint64_t, P::kMaxIterations>;

// Receives the clock counts of each phase (hls/cycles.hpp CycleCount).
struct NoProbe {
  void load(long) {}
  void pass(long) {}
  void unload(long) {}
};

// Everything the kernel reads besides the streams and working memories.
template <class P>
struct KernelTables {
  const KernelConfig* config = nullptr;
  const CoefC<P>* twiddle = nullptr;                // N/2
  const CoefC<P> (*transfer)[P::N] = nullptr;       // kMaxPlanes + 1 steps
  const std::uint8_t* pupil = nullptr;              // N^2
  typename P::Gain inv_gain = typename P::Gain(0);  // 1/K_n
};

template <class P>
KernelTables<P> kernel_tables(const Tables<P>& t) {
  KernelTables<P> k;
  k.config = &t.config;
  k.twiddle = t.twiddle;
  k.transfer = t.transfer;
  k.pupil = t.pupil;
  k.inv_gain = t.inv_gain;
  return k;
}

namespace detail {

// One amplitude on its way through the square-root pipeline.
template <class P>
struct AmpWrite {
  int plane = 0;
  int addr = 0;
  typename P::Amp amp = typename P::Amp(0);
};

// The load: returns false (and sets the status bit) on a framing error.
// L = Params::kLanes words a clock, each into its own square-root pipeline
// and its own amplitude bank: L consecutive words of one row are L distinct
// banks (hls/banks.hpp). N^2 is a multiple of L, so a plane ends on a clock
// boundary.
template <class P, class InStream, class Probe>
bool load_planes(InStream& intensity, const KernelTables<P>& t, Memories<P>& mem, SaturationCounter& sat,
                 std::uint64_t& sum, TiltSums& tilt, Status& st, Probe& probe) {
  constexpr int kL = P::kLanes;
  const KernelConfig& cfg = *t.config;
  LatencyLine<AmpWrite<P>, P::kSqrtLatency> sqrt_line[kL];
  long clocks = 0;
  int plane = 0, a = 0, written = 0;
  const int total = cfg.planes * P::kPixels;
NLCWFS_HLS_LOOP(load_loop)
  while (written < total) {
    NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
    ++clocks;
    AmpWrite<P> in[kL];
    const bool valid = plane < cfg.planes;
    if (valid) {
      for (int l = 0; l < kL; ++l) {
        const AxisWord w = intensity.read();
        const std::uint16_t word = static_cast<std::uint16_t>(w.data);
        const bool last_of_plane = a == P::kPixels - 1;
        if (w.last && !last_of_plane) {
          st.short_plane = true;
          return false;
        }
        if (!w.last && last_of_plane) {
          st.long_plane = true;
        NLCWFS_HLS_LOOP(drain_loop)
          while (!intensity.read().last) {
            NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
          }
          return false;
        }
        const int y = a >> P::kLog2N, x = a & (P::N - 1);
        in[l].plane = plane;
        in[l].addr = BanksOf<P>::index(y, x);
        in[l].amp = fx::fixed_sqrt_gain<typename P::Amp, P::kSqrtGuard>(
            nlcwfs::from_raw<typename P::Intensity>(word), t.inv_gain, &sat);
        const bool in_window = y >= cfg.crop_lo && y < cfg.crop_hi && x >= cfg.crop_lo && x < cfg.crop_hi;
        if (plane == 0) {
          if (in_window) sum += word;
          mem.phase[in[l].addr] = typename P::Angle(0);
        }
        if (P::kVariantUnits && in_window) tilt.add(plane, word, y - P::N / 2, x - P::N / 2);
        if (++a == P::kPixels) {
          a = 0;
          ++plane;
        }
      }
    }
    for (int l = 0; l < kL; ++l) {
      AmpWrite<P> out;
      if (sqrt_line[l].shift(valid, in[l], out)) {
        mem.amp[out.plane][out.addr] = out.amp;
        ++written;
      }
    }
  }
  probe.load(clocks);
  return true;
}

// a0 = sqrt(sum / n_pupil) 2^-9 in Amp's format (no CORDIC gain: a field
// value, not a rotation input). The mean is sum * (1/n_pupil) with 40
// fraction bits of 1/n (relative error < 2^-40 n <= 2^-22), kept to 24
// fraction bits (the mean is < 2^16 unless it saturates, counted), read with
// the binary point 18 places left (x 2^-18) and rooted.
template <class P, class Probe>
typename P::Amp start_amplitude(std::uint64_t sum, std::uint64_t inv_npupil, SaturationCounter& sat, Probe& probe) {
  using Sum = nlcwfs::ufixed<36, 36>;   // at most 512^2 16-bit words < 2^34
  using Product = nlcwfs::ufixed<77, 37>;  // Sum x ufixed<41, 1>, exact
  using Mean = nlcwfs::ufixed<40, 16, AP_RND_CONV, AP_SAT>;
  using MeanScaled = nlcwfs::ufixed<40, -2>;
  long clocks = 0;
  // Serial multiply: one partial product per clock, LSB first. sum << b is
  // exact in the product's format (its raw word is sum 2^40, shifted right).
  const Product sum40 = nlcwfs::from_raw<Sum>(sum);
  Product acc = Product(0);
NLCWFS_HLS_LOOP(mean_loop)
  for (int b = 0; b < P::kMeanLatency; ++b) {
    NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
    if ((inv_npupil >> b) & 1u) acc = acc + (sum40 >> (KernelConfig::kInvNpupilFrac - b));
    ++clocks;
  }
  const Mean mean = nlcwfs::quantise<Mean>(acc, &sat);
  // Serial square root: one root bit per clock, then the rounding.
  fx::SerialSqrt<typename P::Amp, MeanScaled> root;
  static_assert(fx::SerialSqrt<typename P::Amp, MeanScaled>::kSteps == P::kA0RootBits,
                "start amplitude: root bits differ from Params::kA0RootBits");
  root.start(nlcwfs::from_raw<MeanScaled>(nlcwfs::raw_bits(mean)));
NLCWFS_HLS_LOOP(a0_loop)
  while (!root.done()) {
    NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
    root.step();
    ++clocks;
  }
  const typename P::Amp a0 = root.finish(&sat);
  ++clocks;
  probe.load(clocks);
  return a0;
}

// a0 / K_n in Amp's format, for the pupil-amplitude reset: one partial
// product a0 2^-(b+1) per set bit b of the 1/K_n word per clock (MSB first;
// exact in the product's format), then the rounding (one clock).
template <class P, class Probe>
typename P::Amp start_amplitude_gain(const typename P::Amp& a0, const typename P::Gain& inv_gain,
                                     SaturationCounter& sat, Probe& probe) {
  using Product = nlcwfs::ufixed<P::Wa + P::kGainBits, 0>;  // Amp x Gain, exact
  const std::uint64_t g = static_cast<std::uint64_t>(nlcwfs::raw_bits(inv_gain));
  const Product a = a0;
  Product acc = Product(0);
  long clocks = 0;
NLCWFS_HLS_LOOP(a0_gain_loop)
  for (int b = 0; b < P::kGainBits; ++b) {
    NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
    if ((g >> (P::kGainBits - 1 - b)) & 1u) acc = acc + (a >> (b + 1));
    ++clocks;
  }
  ++clocks;
  probe.load(clocks);
  return nlcwfs::quantise<typename P::Amp>(acc, &sat);
}

// Pass j = 0 .. 2P + 1 of loop `it`: a row pass then a column pass per
// transfer step j / 2; the column pass replaces plane j / 2's amplitude,
// or at step P applies the pupil support; the frame's first pass reads a0.
inline PassSpec pass_spec(int it, int j, int planes) {
  PassSpec s;
  s.columns = (j & 1) != 0;
  s.step = j >> 1;
  const bool back = s.step == planes;
  s.mode = !s.columns ? TailMode::plain : back ? TailMode::support : TailMode::replace;
  s.plane = s.columns && !back ? s.step : 0;
  s.from_init = it == 0 && j == 0;
  return s;
}

// L phase words a clock, row-major: L consecutive columns of one row, L
// distinct banks (hls/banks.hpp).
template <class P, class OutStream, class Probe>
void unload_phase(OutStream& phase_out, const Memories<P>& mem, Probe& probe) {
  constexpr int kL = P::kLanes;
  Link<std::uint16_t> rd[kL];  // the phase banks' read registers
  long clocks = 0;
  int issued = 0, sent = 0;
NLCWFS_HLS_LOOP(unload_loop)
  while (sent < P::kPixels) {
    NLCWFS_HLS_PRAGMA(HLS PIPELINE II = 1)
    ++clocks;
    if (rd[0].valid()) {
      for (int l = 0; l < kL; ++l) {
        AxisWord w;
        w.data = rd[l].take();
        w.last = sent == P::kPixels - 1;
        phase_out.write(w);
        ++sent;
      }
    }
    if (issued < P::kPixels) {
      for (int l = 0; l < kL; ++l) {
        rd[l].put(static_cast<std::uint16_t>(nlcwfs::raw_bits(mem.phase[BanksOf<P>::index_of_pixel(issued)]) & 0xffff));
        ++issued;
      }
    }
  }
  probe.unload(clocks);
}

}  // namespace detail

// InStream, OutStream: Stream<AxisWord, depth>; MetricOut: Stream<uint64_t, depth>.
template <class P, class InStream, class OutStream, class MetricOut, class Probe>
std::uint64_t reconstruct(InStream& intensity, OutStream& phase_out, MetricOut& metric_out, const KernelTables<P>& t,
                          Memories<P>& mem, Probe& probe) {
  const KernelConfig& cfg = *t.config;
  Status st;
  if (cfg.check_for<P>() != ConfigRule::ok) {
    st.bad_config = true;
    return st.pack();
  }
  SaturationCounter sat;
  std::uint64_t sum = 0;
  TiltSums tilt_sums;
  if (!detail::load_planes<P>(intensity, t, mem, sat, sum, tilt_sums, st, probe)) return st.pack();
  const typename P::Data a0 = detail::start_amplitude<P>(sum, cfg.inv_npupil, sat, probe);  // exact: same LSB, < 1/2

  PassEngine<P> engine;
  PassInputs<P> in;
  in.twiddle = t.twiddle;
  in.pupil = t.pupil;
  in.crop_lo = cfg.crop_lo;
  in.crop_hi = cfg.crop_hi;
  in.a0 = a0;
  in.pupil_amplitude = cfg.pupil_amplitude;
  in.relax = cfg.relax;
  if (P::kVariantUnits) in.a0_gain = detail::start_amplitude_gain<P>(typename P::Amp(a0), t.inv_gain, sat, probe);
  if (P::kVariantUnits && cfg.tilt_start) {
    in.tilt = true;
    in.tilt_slope = tilt_slope<P>(tilt_sums, cfg, probe);
  }
  std::uint64_t m1 = 0, m2 = 0;  // the metrics of the last two loops, for the escape relaxation
  const int passes = 2 * (cfg.planes + 1);
NLCWFS_HLS_LOOP(frame_loop)
  for (int it = 0; it < cfg.max_iter; ++it) {
    NLCWFS_HLS_PRAGMA(HLS LOOP_TRIPCOUNT min = 1 max = 20)
    // The escape relaxation (KernelConfig::relax_escape): loop it >= 2 runs at
    // the escape word when the last metric failed to fall by 2^-escape_shift.
    in.relax = cfg.relax_escape != 0 && it >= 2 && m1 > (m2 >> cfg.escape_shift) ? cfg.relax_escape : cfg.relax;
  NLCWFS_HLS_LOOP(passes_loop)
    for (int j = 0; j < passes; ++j) {
      NLCWFS_HLS_PRAGMA(HLS LOOP_TRIPCOUNT min = 10 max = 10)
      const bool back = j == passes - 1;
      const PassSpec cur = detail::pass_spec(it, j, cfg.planes);
      in.transfer = t.transfer[cur.step];
      // The pass after this one, which the engine may begin before this one
      // ends (Params::kOverlapPasses): the next of this loop, or the next
      // loop's first, dropped if the frame stops here. That row pass runs
      // in plain mode, so the relaxation word chosen at this loop's end is
      // not one it needs.
      const PassSpec nx = detail::pass_spec(back ? it + 1 : it, back ? 0 : j + 1, cfg.planes);
      PassInputs<P> nx_in = in;
      nx_in.transfer = t.transfer[nx.step];
      const bool has_next = !back || it + 1 < cfg.max_iter;
      std::uint64_t metric = 0;
      probe.pass(engine.run(cur, in, mem, sat, metric, has_next ? &nx : nullptr, has_next ? &nx_in : nullptr));
      if (back) {
        m2 = m1;
        m1 = metric;
        metric_out.write(metric);
        st.iterations = it + 1;
        st.converged = metric < cfg.tol_sq_n;
      }
    }
    if (st.converged) break;
  }
  engine.abort();  // the pass begun after the last one, if the frame stopped early

  detail::unload_phase<P>(phase_out, mem, probe);
  st.saturations = sat.count();
  return st.pack();
}

template <class P, class InStream, class OutStream, class MetricOut>
std::uint64_t reconstruct(InStream& intensity, OutStream& phase_out, MetricOut& metric_out, const KernelTables<P>& t,
                          Memories<P>& mem) {
  NoProbe none;
  return reconstruct<P>(intensity, phase_out, metric_out, t, mem, none);
}

}  // namespace hls
}  // namespace nlcwfs
