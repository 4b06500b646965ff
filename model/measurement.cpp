#include "model/measurement.hpp"

#include <cmath>
#include <stdexcept>

#include "model/noise.hpp"
#include "model/phase_screen.hpp"
#include "model/propagator.hpp"
#include "model/pupil.hpp"

namespace nlcwfs {

static void check_oversample(int k) {
  if (k < 1 || k > 16)
    throw std::invalid_argument("oversample = " + std::to_string(k) + ": must be an integer from 1 to 16");
}

Measurement simulate_screen_measurement(const SensorSetup& setup, int oversample, double r0, std::uint64_t seed) {
  ScreenParams sp;
  const Grid fg = fine_grid(setup, oversample);
  sp.n = fg.n;
  sp.dx = fg.dx;
  sp.r0 = r0;
  return simulate_measurement(setup, oversample, make_phase_screen(sp, seed));
}

Grid fine_grid(const SensorSetup& setup, int oversample) {
  check_oversample(oversample);
  // K N must stay an int (and (K N)^2 an index).
  if (setup.grid.n > 65536 * 16 / oversample)
    throw std::invalid_argument("oversampled grid " + std::to_string(oversample) + " x " +
                                std::to_string(setup.grid.n) + ": allowed: K n <= 1048576");
  return Grid{setup.grid.n * oversample, setup.grid.dx / oversample, setup.grid.wavelength};
}

Mask fine_pupil(const SensorSetup& setup, int k) {
  const Grid g = fine_grid(setup, k);
  const int n = setup.grid.n;
  const double r2 = 0.25 * setup.diameter * setup.diameter;
  Mask m(g.n, g.n);
  for (int y = 0; y < g.n; ++y) {
    const double py = ((y + 0.5) / k - (n + 1) / 2.0) * setup.grid.dx;
    for (int x = 0; x < g.n; ++x) {
      const double px = ((x + 0.5) / k - (n + 1) / 2.0) * setup.grid.dx;
      m(y, x) = px * px + py * py <= r2;
    }
  }
  return m;
}

static Image bin(const Image& fine, int k, double scale) {
  check_oversample(k);
  if (fine.rows() % k != 0 || fine.cols() % k != 0)
    throw std::invalid_argument("binning " + std::to_string(fine.rows()) + " x " + std::to_string(fine.cols()) +
                                " by " + std::to_string(k) + ": size must be a multiple of k");
  Image out(fine.rows() / k, fine.cols() / k);
  for (Eigen::Index y = 0; y < out.rows(); ++y)
    for (Eigen::Index x = 0; x < out.cols(); ++x) out(y, x) = fine.block(y * k, x * k, k, k).sum() * scale;
  return out;
}

Image bin_sum(const Image& fine, int k) { return bin(fine, k, 1.0); }
Image bin_mean(const Image& fine, int k) { return bin(fine, k, 1.0 / (double(k) * k)); }

Measurement simulate_measurement(const SensorSetup& setup, int k, const Image& fine_phase, FftBackend fft,
                                 const NoiseModel& noise) {
  setup.validate();
  const Grid fg = fine_grid(setup, k);
  if (fine_phase.rows() != fg.n || fine_phase.cols() != fg.n)
    throw std::invalid_argument("phase screen is " + std::to_string(fine_phase.rows()) + " x " +
                                std::to_string(fine_phase.cols()) + ", the oversampled grid needs " +
                                std::to_string(fg.n) + " x " + std::to_string(fg.n));
  if (!fine_phase.allFinite()) throw std::invalid_argument("phase screen holds NaN or Inf");

  // Fine amplitude a/K so that a K x K block sums to a^2 photons per detector pixel.
  const double a = setup.pupil_amplitude();
  const Mask pupil_f = fine_pupil(setup, k);
  Field u0(fg.n, fg.n);
  for (Eigen::Index i = 0; i < u0.size(); ++i)
    u0(i) = pupil_f(i) ? std::polar(a / k, fine_phase(i)) : cplx(0.0, 0.0);

  Measurement m;
  const Mask window = setup.detector_window();
  auto plan = make_fft2(fft, fg.n);
  for (double z : setup.planes) {
    // Band-limited: at K > 1 the fine grid's top frequencies would alias.
    Propagator prop(fg, z, *plan, /*band_limit=*/k > 1);
    Field u = u0;
    prop.apply(u);
    Image det = bin_sum(u.abs2(), k);
    det = window.select(det, 0.0);
    m.intensities.push_back(std::move(det));
  }
  if (noise.poisson || noise.read_noise > 0.0) add_detector_noise(m.intensities, window, noise);

  set_truth(m, setup, k, fine_phase);
  return m;
}

void set_truth(Measurement& m, const SensorSetup& setup, int oversample, const Image& fine_phase) {
  const Mask pupil = circular_mask(setup.grid, setup.diameter);
  m.true_phase = pupil.select(bin_mean(fine_phase, oversample), 0.0);
  m.true_field = pupil_field(setup, m.true_phase);
}

}  // namespace nlcwfs
