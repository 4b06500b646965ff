// Host side of one kernel instance: run the C model of Params P on words the
// host prepared, and give back everything in host units. host.cpp dispatches
// a runtime (n, widths) to one of the instances compiled in the
// hls/host/instances_*.cpp files (each instantiates a few Params, so the
// compile spreads over translation units: ctest/cmake -j2).
#pragma once

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "hls/cycles.hpp"
#include "hls/gen/table_gen.hpp"
#include "hls/host/host.hpp"
#include "hls/host/cycle_probe.hpp"
#include "hls/host/load_tables.hpp"
#include "hls/reconstruct.hpp"

namespace nlcwfs::hls {

// Inputs of one run, already in kernel units.
struct KernelRun {
  const TableWords* tables = nullptr;
  const std::vector<std::uint16_t>* words = nullptr;  // P frames of N^2, row-major
};

// Outputs in kernel units, plus what the host needs to convert.
struct KernelResult {
  Status status;
  std::vector<std::uint16_t> phase;    // N^2 angle words
  std::vector<std::uint64_t> metrics;  // one per iteration
  std::vector<double> field_re, field_im;  // frame buffer at the end (Data values)
  CycleCount cycles;
  CycleModel model;
};

// The detector words as the kernel's input stream: one AXI4-Stream beat per
// word, TLAST on the last word of every plane.
template <class P, class S>
void push_planes(const std::vector<std::uint16_t>& words, S& stream) {
  for (std::size_t i = 0; i < words.size(); ++i) {
    AxisWord w;
    w.data = words[i];
    w.last = (i + 1) % P::kPixels == 0;
    stream.write(w);
  }
}

template <class P>
KernelResult run_kernel(const KernelRun& in) {
  auto tab = std::make_unique<Tables<P>>();
  load_tables(*in.tables, *tab);
  auto mem = std::make_unique<Memories<P>>();
  auto is = std::make_unique<IntensityStream<P>>("intensity");
  auto ps = std::make_unique<PhaseStream<P>>("phase");
  auto ms = std::make_unique<MetricStream<P>>("metric");
  const std::size_t need = std::size_t(tab->config.planes) * P::kPixels;
  if (in.words->size() != need)
    throw std::invalid_argument("hls kernel: " + std::to_string(in.words->size()) + " detector words, need " +
                                std::to_string(need));
  push_planes<P>(*in.words, *is);
  KernelResult r;
  CycleProbe probe;
  r.status = Status::unpack(reconstruct<P>(*is, *ps, *ms, kernel_tables(*tab), *mem, probe));
  r.cycles = probe.count;
  if (r.status.bad_config || r.status.framing_error())
    throw std::logic_error("hls kernel: the frame stopped with status word " + std::to_string(r.status.pack()) +
                           " on inputs the host had checked");
  r.phase.resize(P::kPixels);
  for (int a = 0; a < P::kPixels; ++a) {
    const AxisWord w = ps->read();
    if (w.last != (a == P::kPixels - 1))
      throw std::logic_error("hls kernel: TLAST of phase word " + std::to_string(a) + " is wrong");
    r.phase[a] = w.data;
  }
  while (!ms->empty()) r.metrics.push_back(ms->read());
  r.field_re.resize(P::kPixels);
  r.field_im.resize(P::kPixels);
  for (int a = 0; a < P::kPixels; ++a) {
    const auto& v = mem->frame[BanksOf<P>::index_of_pixel(a)];  // row-major from the banks
    r.field_re[a] = v.re.to_double();
    r.field_im[a] = v.im.to_double();
  }
  r.model = CycleModel::of<P>(tab->config.planes).with_tilt(tab->config.tilt_start);
  return r;
}

using KernelFn = KernelResult (*)(const KernelRun&);

struct KernelInstance {
  int n;
  int data_bits, coef_bits, cordic_iters;
  KernelFn fn;
  bool variant_units;  // Params::kVariantUnits
};

// Defined in the hls/host/instances_*.cpp files.
std::vector<KernelInstance> host_instances_default();
std::vector<KernelInstance> host_instances_sweep64();
std::vector<KernelInstance> host_instances_sweep128();
std::vector<KernelInstance> host_instances_variant();

template <class P>
constexpr KernelInstance instance_of() {
  return KernelInstance{P::N, P::W, P::Wc, P::kCordicIters, &run_kernel<P>, P::kVariantUnits};
}

// Host conversions, shared by host.cpp and the tests.
// Gain (words per photon) so the brightest pixel inside the window is 3/4 of
// full scale; words = round(I gain) clamped to 0..65535 (clamps counted).
double auto_gain(const SensorSetup& setup, const std::vector<Image>& intensities);
std::vector<std::uint16_t> to_detector_words(const SensorSetup& setup, const std::vector<Image>& intensities,
                                             double gain, long* clamped);
TableSpec table_spec(const SensorSetup& setup, const GsConfig& config, const FixedWidths& widths);
// The tilt start's weights, turns per pixel^2 per pixel of centroid, in the
// setup's plane order: dx^2 (z_p - z_mean) / (lambda sum (z - z_mean)^2),
// so that sum_p w_p centroid_p is the centroid line's slope as a phase
// gradient (model/tilt_start.cpp). Throws for one distance.
std::vector<double> tilt_weights(const SensorSetup& setup);
// The generator's tables with the GS variant words of `config` in their
// KernelConfig (pupil_amplitude, the Q1.16 relax word, the escape words;
// an escape ratio other than 2^(-s/2) is refused by name): what a kernel runs
// `config` from. tables.config.variant_in_use() then says whether it needs
// the variant units (the default GsConfig does: docs/results.md, "What
// became default, and what did not").
TableWords host_tables(const SensorSetup& setup, const GsConfig& config, const FixedWidths& widths);

// Whether `config` runs only on a kernel with the GS variant units: the
// pupil-amplitude reset, a relax word other than 1, the escape relaxation or
// the tilt start (docs/architecture.md section 5, "The GS variant units").
bool needs_variant_units(const GsConfig& config);

// Find the instance for n and widths, with or without the GS variant units, or nullptr.
const KernelInstance* find_instance(int n, const FixedWidths& w, bool variant_units = false);

}  // namespace nlcwfs::hls
