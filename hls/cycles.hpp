// Cycle model of the kernel: exact clock counts as functions of Params, the
// numbers the C model counts while it steps its loops (tests/hls/
// test_hls_cycles.cpp and test_hls_lanes_*.cpp assert equality) and the RTL
// must reproduce (testbench/ asserts them against the Verilated top).
// L = Params::kLanes lanes run in lock step (docs/architecture.md, "Lanes"):
//
//   pass      = N^2 / L             samples, L per clock (one per lane)
//             + 2 (N - 1)           flush of the SDF delay lines (FFT + IFFT)
//             + 2 log2 N + 3        one register per process: reader -> DIF
//                                   stages, MUL, DIT stages, TAIL -> writer
//             + kMulLatency         the transfer multiply's pipeline
//             + 2 T kMulLatency     the twiddle multipliers of the T =
//                                   log2 N - 2 stages per transform that
//                                   have one (hls/params.hpp has_multiplier)
//             + kTailLatency        the CORDIC tail's pipeline (with the
//                                   variant units: + kRelaxLatency)
//   fill d    = pass - N^2 / L      a pixel's clocks from entering the pipe
//                                   to its write (the pipe is a pure delay)
//   gap G     = d                   junk tokens between a pass's last pixel
//                                   and the next pass's first: back to back,
//                                   the next starts after the last write
//             = max(d - 2 (N - 1) + 2 (L - 1), N / 2)
//                                   with Params::kOverlapPasses: the next
//                                   starts once every pixel it reads is
//                                   written, and the longest SDF line (N / 2)
//                                   has emptied (docs/architecture.md
//                                   section 8, "Overlapped passes")
//   iteration = 2 (P + 1) (N^2 / L + G)   (P propagations to the planes, one
//                                   back; a row pass and a column pass each)
//   load      = P N^2 / L           detector words, L per clock
//             + kSqrtLatency        the last amplitude's square root
//             + kMeanLatency        the serial 1/n_pupil multiply for a0
//             + kA0Latency          the serial square root of the mean
//             + kA0GainLatency      a0 / K_n (variant units only, else 0)
//             + 2 P kTiltStepClocks with the tilt start: the centroid slopes
//   unload    = N^2 / L + kUnloadLatency   phase words out, L per clock, after one read clock
//   frame     = load + iterations * iteration + unload
//             + d - G               the frame's last pass drains (0 back to
//                                   back; overlapped, the pass the reader
//                                   has begun after it is dropped)
//             + kTiltLatency        with the tilt start: the rotator, in the
//                                   frame's first pass (hls/tilt.hpp)
//   latency   = frame - P N^2 / L   from the clock of the last input word to
//                                   that of the last phase word
//   throughput = f / frame          frames per second at clock f: one frame
//                                   at a time (a start during a frame is ignored)
// Lower bound with L lanes of one sample per clock:
//   bound     = 2 (P + 1) N^2 / L per iteration; efficiency = bound / iteration.
// Back to back (the RTL's schedule), the fill d is paid every pass, a share
// d L / N^2 of the bound (2.1% at N = 128, L = 1; 33% at L = 16).
// Overlapped, only G is (0.5% .. 11.2%); what it cannot shorten is the
// pipe's registers and the lanes' skew (docs/architecture.md section 8).
#pragma once

#include <cstdint>

#include "hls/params.hpp"

namespace nlcwfs {
namespace hls {

struct CycleModel {
  int n = 0, log2n = 0, planes = 0;
  int mul_latency = 0, twiddle_stages = 0, tail_latency = 0;
  int sqrt_latency = 0, mean_latency = 0, a0_latency = 0, unload_latency = 0;
  int a0_gain_latency = 0;
  int lanes = 1;
  int tilt_step = 0, tilt_latency = 0;  // the tilt start's (0: a kernel without it)
  bool tilt = false;                    // KernelConfig::tilt_start
  bool overlap = false;                 // Params::kOverlapPasses

  template <class P>
  static constexpr CycleModel of(int planes) {
    return CycleModel{P::N,           P::kLog2N,          planes,          P::kMulLatency,
                      P::kTwiddleStages, P::kTailLatency, P::kSqrtLatency, P::kMeanLatency,
                      P::kA0Latency,  P::kUnloadLatency,  P::kA0GainLatency, P::kLanes,
                      P::kTiltStepClocks, P::kTiltLatency,    false,          P::kOverlapPasses};
  }
  // The same kernel running a frame with the tilt start on or off.
  constexpr CycleModel with_tilt(bool on) const {
    CycleModel m = *this;
    m.tilt = on;
    return m;
  }
  constexpr std::int64_t samples() const { return std::int64_t(n) * n / lanes; }  // clocks of one plane's words
  constexpr std::int64_t pass() const {
    return samples() + 2 * (n - 1) + 2 * log2n + 3 + mul_latency + 2 * twiddle_stages * mul_latency +
           tail_latency;
  }
  constexpr std::int64_t fill() const { return pass() - samples(); }
  constexpr std::int64_t gap() const {
    if (!overlap) return fill();
    const std::int64_t corner = fill() - 2 * (n - 1) + 2 * (lanes - 1);  // what the corner turn needs
    return corner > n / 2 ? corner : n / 2;                              // and the longest delay line
  }
  // A pass's clocks in a frame: from its first read to the next pass's.
  constexpr std::int64_t pass_in_frame() const { return samples() + gap(); }
  constexpr std::int64_t iteration() const { return 2 * (planes + 1) * pass_in_frame(); }
  constexpr std::int64_t load() const {
    return planes * samples() + sqrt_latency + mean_latency + a0_latency + a0_gain_latency +
           (tilt ? 2 * planes * tilt_step : 0);
  }
  constexpr std::int64_t first_pass_extra() const { return tilt ? tilt_latency : 0; }
  constexpr std::int64_t unload() const { return samples() + unload_latency; }
  constexpr std::int64_t frame(int iterations) const {
    return load() + iterations * iteration() + (iterations > 0 ? first_pass_extra() + fill() - gap() : 0) +
           unload();
  }
  constexpr std::int64_t latency(int iterations) const { return frame(iterations) - planes * samples(); }
  constexpr double bound() const { return 2.0 * (planes + 1) * double(n) * n / lanes; }
  constexpr double efficiency() const { return bound() / double(iteration()); }
  constexpr double ratio_to_bound() const { return double(iteration()) / bound(); }
  // At clock f (Hz): the frame latency in microseconds and frames per second.
  static constexpr double kClockHz = 250e6;  // the clock docs/results.md assumes
  constexpr double latency_us(int iterations, double f = kClockHz) const { return 1e6 * double(latency(iterations)) / f; }
  constexpr double frames_per_second(int iterations, double f = kClockHz) const { return f / double(frame(iterations)); }
};

// What the C model counted while it ran (reported through a probe,
// hls/reconstruct.hpp; the synthesis top has none).
struct CycleCount {
  std::int64_t load = 0;
  std::int64_t passes = 0;     // sum of all pass clocks
  std::int64_t pass_last = 0;  // clocks of the last pass
  std::int64_t pass_min = 0, pass_max = 0;
  std::int64_t unload = 0;
  std::int64_t total() const { return load + passes + unload; }
};

}  // namespace hls
}  // namespace nlcwfs
