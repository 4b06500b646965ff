// The synthesis top of the fixed-point kernel (hls/top.cpp): one concrete,
// non-template function for the default parameters, TopParams = N 128, at
// most 8 planes, 18-bit data, 18-bit coefficients, 16 CORDIC iterations, with
// the GS variant units (pupil-amplitude reset, relaxed replacement: the
// default method, docs/results.md "What became default, and what did not").
//
// Ports (the INTERFACE pragmas are in hls/top.cpp):
//   intensity  AXI4-Stream in, 16-bit detector words, TLAST on each plane's last
//   phase      AXI4-Stream out, 16-bit pupil phase in turns, TLAST on the last
//   metric     AXI4-Stream out, the 64-bit convergence metric of each loop
//   config     AXI4-Lite: planes, max_iter, crop, tol_sq_n, 1/n_pupil, n_pupil,
//              pupil_amplitude, relax, relax_escape, escape_shift
//   twiddle, transfer, pupil   memory ports (BRAM interfaces) holding the
//              generator's tables (hls/gen/): they depend on the sensor
//              setup, which an instrument changes at run time
//   status     AXI4-Lite, the status word (hls/params.hpp Status)
// The working memories (frame buffer, amplitudes, previous phase) are static
// arrays inside the top. No host instrumentation crosses this interface: the
// cycle counts come from the host's probe (hls/host/cycle_probe.hpp).
//
// Kernel code: C++14, builds against both type families (fixedpoint/types.hpp);
// CMake compiles hls/top.cpp with -std=c++14 -pedantic-errors.
#ifndef NLCWFS_HLS_TOP_HPP
#define NLCWFS_HLS_TOP_HPP

#include <cstdint>

#include "hls/fft.hpp"
#include "hls/params.hpp"
#include "hls/reconstruct.hpp"
#include "hls/stream.hpp"

using TopCoefC = nlcwfs::hls::CoefC<nlcwfs::hls::TopParams>;
using TopIntensityStream = nlcwfs::hls::IntensityStream<nlcwfs::hls::TopParams>;
using TopPhaseStream = nlcwfs::hls::PhaseStream<nlcwfs::hls::TopParams>;
using TopMetricStream = nlcwfs::hls::MetricStream<nlcwfs::hls::TopParams>;

constexpr int kTopN = nlcwfs::hls::TopParams::N;
constexpr int kTopMaxPlanes = nlcwfs::hls::TopParams::kMaxPlanes;

void nlcwfs_top(TopIntensityStream& intensity, TopPhaseStream& phase, TopMetricStream& metric,
                const nlcwfs::hls::KernelConfig& config, const TopCoefC twiddle[kTopN / 2],
                const TopCoefC transfer[kTopMaxPlanes + 1][kTopN], const std::uint8_t pupil[kTopN * kTopN],
                std::uint64_t& status);

#endif  // NLCWFS_HLS_TOP_HPP
