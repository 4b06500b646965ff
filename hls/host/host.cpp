// Host entry to the fixed-point C model (hls/host.hpp): detector words from
// the model's photon images, tables from the generator at run time (the same
// functions the build-time generator uses), dispatch of the runtime n and
// widths to a compiled kernel instance, and conversion of the results back
// to host units (radians, metres, sqrt(photons) field).
#include "hls/host/host.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hls/host/host_run.hpp"
#include "model/constants.hpp"
#include "model/pupil.hpp"

namespace nlcwfs::hls {

namespace {

const std::vector<KernelInstance>& all_instances() {
  static const std::vector<KernelInstance> all = [] {
    std::vector<KernelInstance> v = host_instances_default();
    for (const auto& i : host_instances_sweep64()) v.push_back(i);
    for (const auto& i : host_instances_sweep128()) v.push_back(i);
    for (const auto& i : host_instances_variant()) v.push_back(i);
    return v;
  }();
  return all;
}

}  // namespace

std::string widths_text(const FixedWidths& w) {
  return "data " + std::to_string(w.data_bits) + ", coef " + std::to_string(w.coef_bits) + ", CORDIC " +
         std::to_string(w.cordic_iters);
}

const KernelInstance* find_instance(int n, const FixedWidths& w, bool variant_units) {
  for (const auto& i : all_instances())
    if (i.n == n && i.data_bits == w.data_bits && i.coef_bits == w.coef_bits && i.cordic_iters == w.cordic_iters &&
        i.variant_units == variant_units)
      return &i;
  return nullptr;
}

std::vector<int> supported_sizes() {
  std::vector<int> v;
  for (const auto& i : all_instances())
    if (std::find(v.begin(), v.end(), i.n) == v.end()) v.push_back(i.n);
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<FixedWidths> supported_widths() {
  std::vector<FixedWidths> v;
  for (const auto& i : all_instances()) {
    FixedWidths w;
    w.data_bits = i.data_bits;
    w.coef_bits = i.coef_bits;
    w.cordic_iters = i.cordic_iters;
    const bool seen = std::any_of(v.begin(), v.end(), [&](const FixedWidths& o) {
      return o.data_bits == w.data_bits && o.coef_bits == w.coef_bits && o.cordic_iters == w.cordic_iters;
    });
    if (!seen) v.push_back(w);
  }
  return v;
}

bool supported(int n, const FixedWidths& w) { return find_instance(n, w) != nullptr; }

double auto_gain(const SensorSetup& setup, const std::vector<Image>& intensities) {
  const Mask window = setup.detector_window();
  double peak = 0.0;
  for (const Image& im : intensities) peak = std::max(peak, window.select(im, 0.0).maxCoeff());
  if (!(peak > 0.0))
    throw std::invalid_argument("hls host: every intensity inside the detector window is <= 0: no gain can be chosen");
  return 0.75 * 65535.0 / peak;
}

std::vector<std::uint16_t> to_detector_words(const SensorSetup& setup, const std::vector<Image>& intensities,
                                             double gain, long* clamped) {
  const int n = setup.grid.n;
  const Mask window = setup.detector_window();
  std::vector<std::uint16_t> w;
  w.reserve(intensities.size() * std::size_t(n) * n);
  long c = 0;
  for (const Image& im : intensities)
    for (int i = 0; i < n * n; ++i) {
      if (!window(i)) {
        w.push_back(0);
        continue;
      }
      const double v = std::nearbyint(std::max(0.0, im(i)) * gain);
      if (v > 65535.0) ++c;
      w.push_back(static_cast<std::uint16_t>(std::min(v, 65535.0)));
    }
  if (clamped) *clamped = c;
  return w;
}

TableSpec table_spec(const SensorSetup& setup, const GsConfig& config, const FixedWidths& widths) {
  TableSpec t;
  t.setup = setup;
  t.coef_bits = widths.coef_bits;
  t.cordic_iters = widths.cordic_iters;
  t.tol_m = config.tol;
  t.max_iter = config.max_iter;
  return t;
}

std::vector<double> tilt_weights(const SensorSetup& setup) {
  const std::size_t p = setup.planes.size();
  if (p > std::size_t(KernelConfig::kTiltWeights))
    throw std::invalid_argument("hls host: tilt start with " + std::to_string(p) + " planes: the kernel holds " +
                                std::to_string(KernelConfig::kTiltWeights) + " weights");
  double z_mean = 0.0, szz = 0.0;
  for (double z : setup.planes) z_mean += z / double(p);
  for (double z : setup.planes) szz += (z - z_mean) * (z - z_mean);
  if (!(szz > 0.0))
    throw std::invalid_argument("hls host: tilt start: the planes must lie at two distances at least (a line "
                                "through the centroids needs them)");
  std::vector<double> w(p);
  const double dx = setup.grid.dx;
  for (std::size_t k = 0; k < p; ++k) w[k] = dx * dx * (setup.planes[k] - z_mean) / (setup.grid.wavelength * szz);
  return w;
}

TableWords host_tables(const SensorSetup& setup, const GsConfig& config, const FixedWidths& widths) {
  TableWords t = generate_tables(table_spec(setup, config, widths));
  t.config.pupil_amplitude = config.pupil_amplitude;
  t.config.relax = KernelConfig::relax_word(config.amplitude_relax);
  if (config.escape_ratio != 0.0) {
    t.config.escape_shift = KernelConfig::escape_shift_of(config.escape_ratio);
    t.config.relax_escape = KernelConfig::relax_word(config.escape_relax);
  }
  if (config.start == GsStart::centroid_tilt) {
    t.config.tilt_start = true;
    const std::vector<double> w = tilt_weights(setup);
    for (std::size_t p = 0; p < w.size(); ++p) t.config.tilt_weight[p] = KernelConfig::tilt_weight_word(w[p]);
  }
  return t;
}

bool needs_variant_units(const GsConfig& config) {
  return config.pupil_amplitude || KernelConfig::relax_word(config.amplitude_relax) != KernelConfig::kRelaxOne ||
         config.escape_ratio != 0.0 || config.start != GsStart::flat;
}

FixedOutcome reconstruct_fixed(const SensorSetup& setup, const GsConfig& config,
                               const std::vector<Image>& intensities, const FixedWidths& widths) {
  const auto t0 = std::chrono::steady_clock::now();
  setup.validate();
  config.validate();
  // The kernel has two of the GS variants (docs/architecture.md, "The tail
  // unit"); the others are refused by name.
  GsConfig others = config;
  others.pupil_amplitude = false;
  others.amplitude_relax = 1.0;
  others.escape_ratio = 0.0;
  others.start = GsStart::flat;
  if (!others.variant_in_use().empty())
    throw std::invalid_argument("hls host: the GS variant '" + others.variant_in_use() +
                                "' is not in the fixed-point kernel; allowed: pupil_amplitude, amplitude_relax, "
                                "escape_ratio and start (the others at their default value)");
  const bool variant_units = needs_variant_units(config);
  const int n = setup.grid.n;
  const KernelInstance* inst = find_instance(n, widths, variant_units);
  if (!inst && variant_units) {
    std::ostringstream s;
    s << "hls host: no fixed-point kernel with the GS variant units (pupil_amplitude, amplitude_relax, "
         "escape_ratio, start) for n = "
      << n
      << " with " << widths_text(widths) << "; built: the default widths at n =";
    for (const auto& i : all_instances())
      if (i.variant_units) s << " " << i.n;
    s << " (the plain loop, pupil_amplitude off and amplitude_relax 1, runs at every width)";
    throw std::invalid_argument(s.str());
  }
  if (!inst) {
    std::ostringstream s;
    s << "hls host: no fixed-point kernel for n = " << n << " with " << widths_text(widths) << "; sizes built:";
    for (int v : supported_sizes()) s << " " << v;
    s << " (default widths at every size; the width sweep at n = 64 and 128)";
    throw std::invalid_argument(s.str());
  }
  // The kernel's limits are the same for every instance (hls/params.hpp).
  constexpr int kMaxIter = DefaultParams<32>::kMaxIterations, kMaxPlanes = DefaultParams<32>::kMaxPlanes;
  if (config.max_iter > kMaxIter)
    throw std::invalid_argument("hls host: max-iter = " + std::to_string(config.max_iter) +
                                ": the kernel counts iterations in 8 bits, allowed 1.." + std::to_string(kMaxIter));
  if (static_cast<int>(setup.planes.size()) > kMaxPlanes)
    throw std::invalid_argument("hls host: " + std::to_string(setup.planes.size()) + " planes: the kernel holds at most " +
                                std::to_string(kMaxPlanes));
  if (intensities.size() != setup.planes.size())
    throw std::invalid_argument("hls host: got " + std::to_string(intensities.size()) +
                                " intensity planes, the setup has " + std::to_string(setup.planes.size()));
  for (std::size_t k = 0; k < intensities.size(); ++k)
    if (intensities[k].rows() != n || intensities[k].cols() != n || !intensities[k].allFinite())
      throw std::invalid_argument("hls host: intensity plane " + std::to_string(k + 1) + " must be " +
                                  std::to_string(n) + " x " + std::to_string(n) + " and finite");
  if (!(widths.gain >= 0.0) || !std::isfinite(widths.gain))
    throw std::invalid_argument("hls host: gain = " + std::to_string(widths.gain) + ": must be >= 0 (0: automatic)");

  const double gain = widths.gain > 0.0 ? widths.gain : auto_gain(setup, intensities);
  FixedOutcome out;
  const std::vector<std::uint16_t> words = to_detector_words(setup, intensities, gain, &out.detector_saturations);
  const TableWords tables = host_tables(setup, config, widths);
  KernelRun run;
  run.tables = &tables;
  run.words = &words;
  const KernelResult r = inst->fn(run);

  out.iterations = r.status.iterations;
  out.converged = r.status.converged;
  out.saturations = r.status.saturations;
  out.phase = phase_from_words(setup, r.phase);
  // Field back in the model's units: kernel amplitude = sqrt(I gain) 2^-9.
  const double to_photons = 512.0 / std::sqrt(gain);
  out.field = Field::Zero(n, n);
  for (int a = 0; a < n * n; ++a) out.field(a) = cplx(r.field_re[a], r.field_im[a]) * to_photons;
  const double lsb_m = setup.grid.wavelength / 65536.0;
  for (std::uint64_t m : r.metrics)
    out.change_m.push_back(std::sqrt(double(m) / tables.config.n_pupil) * lsb_m);
  out.cycles = r.cycles.total();
  out.cycles_model = r.model.frame(r.status.iterations);
  out.gain = gain;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

Image phase_from_words(const SensorSetup& setup, const std::vector<std::uint16_t>& words) {
  const int n = setup.grid.n;
  if (static_cast<int>(words.size()) != n * n)
    throw std::invalid_argument("hls host: " + std::to_string(words.size()) + " phase words for a grid of n = " +
                                std::to_string(n) + " (need n^2)");
  const Mask pupil = circular_mask(setup.grid, setup.diameter);
  Image phase = Image::Zero(n, n);
  for (int a = 0; a < n * n; ++a) {
    if (!pupil(a)) continue;
    const int turns = static_cast<std::int16_t>(words[a]);
    // [-1/2, 1/2) turn -> (-pi, pi]: -1/2 turn is +pi.
    phase(a) = turns == -32768 ? kPi : turns * (2.0 * kPi / 65536.0);
  }
  return phase;
}

GsResult as_gs_result(const FixedOutcome& f) {
  GsResult r;
  r.field = f.field;
  r.phase = f.phase;
  r.iterations = f.iterations;
  r.converged = f.converged;
  for (double c : f.change_m) {
    GsStep s;
    s.change_m = c;
    s.residual_m = std::nan("");
    r.history.push_back(s);
  }
  r.seconds = f.seconds;
  return r;
}

}  // namespace nlcwfs::hls
