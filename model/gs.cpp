#include "model/constants.hpp"
#include "model/gs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "model/metrics.hpp"
#include "model/pupil.hpp"
#include "model/tilt_start.hpp"

namespace nlcwfs {

void GsConfig::validate() const {
  if (!(tol >= 0.0) || !std::isfinite(tol)) {
    std::ostringstream s;
    s << "tol = " << tol << " m: must be a finite number >= 0";
    throw std::invalid_argument(s.str());
  }
  if (max_iter < 1 || max_iter > 100000)
    throw std::invalid_argument("max-iter = " + std::to_string(max_iter) + ": must be from 1 to 100000");
  if (!(amplitude_relax > 0.0 && amplitude_relax < 2.0))
    throw std::invalid_argument("amplitude relaxation = " + format_g(amplitude_relax) + ": must be in (0, 2)");
  if (!(momentum > -1.0 && momentum < 2.0))
    throw std::invalid_argument("momentum = " + format_g(momentum) + ": must be in (-1, 2)");
  if (!(momentum_adaptive_max >= 0.0 && momentum_adaptive_max <= 10.0))
    throw std::invalid_argument("adaptive momentum max = " + format_g(momentum_adaptive_max) +
                                ": must be in [0, 10] (0: off)");
  if (!(escape_ratio >= 0.0 && escape_ratio <= 10.0))
    throw std::invalid_argument("escape ratio = " + format_g(escape_ratio) + ": must be in [0, 10] (0: off)");
  if (!(escape_relax > 0.0 && escape_relax < 2.0))
    throw std::invalid_argument("escape relaxation = " + format_g(escape_relax) + ": must be in (0, 2)");
  if (!(stall_ratio >= 0.0 && stall_ratio <= 10.0))
    throw std::invalid_argument("stall ratio = " + format_g(stall_ratio) + ": must be in [0, 10] (0: off)");
  if (!(heavy_ball > -1.0 && heavy_ball < 1.0))
    throw std::invalid_argument("heavy ball = " + format_g(heavy_ball) + ": must be in (-1, 1)");
}

GsConfig GsConfig::plain_loop() {
  GsConfig g;
  g.pupil_amplitude = false;
  g.amplitude_relax = 1.0;
  g.escape_ratio = 0.0;
  g.start = GsStart::flat;
  return g;
}

std::string GsConfig::variant_in_use() const {
  if (!order.empty()) return "order";
  if (replace_whole_grid) return "replace_whole_grid";
  if (pupil_amplitude) return "pupil_amplitude";
  if (amplitude_relax != 1.0) return "amplitude_relax";
  if (momentum != 0.0) return "momentum";
  if (momentum_adaptive_max != 0.0) return "momentum_adaptive_max";
  if (heavy_ball != 0.0) return "heavy_ball";
  if (change_of_gs_step) return "change_of_gs_step";
  if (stall_ratio != 0.0) return "stall_ratio";
  if (start != GsStart::flat) return "start";
  if (escape_ratio != 0.0) return "escape_ratio";
  return "";
}

GsReconstructor::GsReconstructor(const SensorSetup& setup, const GsConfig& config)
    : setup_(setup), config_(config) {
  setup_.validate();
  config_.validate();
  if (config_.start == GsStart::centroid_tilt &&
      std::all_of(setup_.planes.begin(), setup_.planes.end(), [&](double z) { return z == setup_.planes[0]; }))
    throw std::invalid_argument("GS start tilt: the planes must lie at two distances at least (a line through "
                                "the centroids needs them); allowed with one distance: start flat");
  const Grid& g = setup_.grid;
  pupil_ = circular_mask(g, setup_.diameter);
  inner_ = inner_pupil(g, setup_.diameter);
  window_ = setup_.detector_window();
  fft_ = make_fft2(config_.fft, g.n);
  // A circle meets each row in one run of pixels [x0, x1) (empty: x0 = x1 = n).
  pupil_span_.assign(g.n, {g.n, g.n});
  for (int y = 0; y < g.n; ++y) {
    int x0 = g.n, x1 = g.n;
    for (int x = 0; x < g.n; ++x)
      if (pupil_(y, x)) {
        if (x0 == g.n) x0 = x;
        x1 = x + 1;
      }
    pupil_span_[y] = {x0, x1};
  }
  const int p = int(setup_.planes.size());
  order_ = config_.order;
  if (order_.empty())
    for (int k = 0; k < p; ++k) order_.push_back(k);
  std::vector<bool> seen(p, false);
  if (int(order_.size()) != p)
    throw std::invalid_argument("order has " + std::to_string(order_.size()) + " planes, the setup has " +
                                std::to_string(p) + ": give each plane once");
  for (int k : order_) {
    if (k < 0 || k >= p || seen[k])
      throw std::invalid_argument("order: plane index " + std::to_string(k) + " is out of 0.." +
                                  std::to_string(p - 1) + " or repeated: give each plane once");
    seen[k] = true;
  }
  double z_prev = 0.0;
  for (int k : order_) {
    const double z = setup_.planes[k];
    steps_.emplace_back(g, z - z_prev, *fft_);
    z_prev = z;
  }
  steps_.emplace_back(g, 0.0 - z_prev, *fft_);
}

namespace {

// U := A U / |U| on rows and columns lo .. lo + c - 1 (a central square), no
// per-pixel test, so the loop vectorises.
void replace_amplitude(Field& u, const Image& a, int lo, int c) {
  const int n = int(u.cols());
  for (int y = lo; y < lo + c; ++y) {
    cplx* row = u.data() + std::size_t(y) * n;
    const double* amp = a.data() + std::size_t(y) * n;
    double* v = reinterpret_cast<double*>(row);  // re, im interleaved (std::complex layout)
    for (int x = lo; x < lo + c; ++x) {
      const double re = v[2 * x], im = v[2 * x + 1], m2 = re * re + im * im;
      // Where |U| = 0 the phase is undefined: take phase 0 (U := A). Written
      // as selects, not a branch, so that the loop vectorises (with
      // -fno-trapping-math on this file: the unused division by 0 is harmless).
      const double s = amp[x] / std::sqrt(m2);
      const bool pos = m2 > 0.0;
      v[2 * x] = pos ? re * s : amp[x];
      v[2 * x + 1] = pos ? im * s : 0.0;
    }
  }
}

// The relaxed replacement |U| := max(0, |U| + r (A - |U|)), phase kept
// (phase 0 where |U| = 0, as above).
void relax_amplitude(Field& u, const Image& a, int lo, int c, double r) {
  for (int y = lo; y < lo + c; ++y)
    for (int x = lo; x < lo + c; ++x) {
      cplx& v = u(y, x);
      const double m = std::abs(v);
      const double t = std::max(0.0, m + r * (a(y, x) - m));
      v = m > 0.0 ? v * (t / m) : cplx(t, 0.0);
    }
}

}  // namespace

void GsReconstructor::iterate(Field& u, const std::vector<Image>& amplitudes) const {
  double a0 = 0.0;
  if (config_.pupil_amplitude) a0 = start_amplitude(amplitudes);
  loop(u, amplitudes, a0, config_.amplitude_relax);
}

double GsReconstructor::start_amplitude(const std::vector<Image>& amplitudes) const {
  // The first plane's energy spread over the pupil.
  return std::sqrt((window_.select(amplitudes[0].square(), 0.0)).sum() / double(count(pupil_)));
}

void GsReconstructor::loop(Field& u, const std::vector<Image>& amplitudes, double a0, double relax) const {
  const int n = setup_.grid.n, c = config_.replace_whole_grid ? n : setup_.crop(), lo = n / 2 - c / 2;
  for (std::size_t k = 0; k < order_.size(); ++k) {
    steps_[k].apply(u);
    const Image& a = amplitudes[order_[k]];
    if (relax == 1.0)
      replace_amplitude(u, a, lo, c);
    else
      relax_amplitude(u, a, lo, c, relax);
  }
  steps_.back().apply(u);
  // Zero outside the pupil: whole rows above and below, the ends of the others.
  for (int y = 0; y < n; ++y) {
    cplx* row = u.data() + std::size_t(y) * n;
    const auto [x0, x1] = pupil_span_[y];
    for (int x = 0; x < x0; ++x) row[x] = 0.0;
    for (int x = x1; x < n; ++x) row[x] = 0.0;
    if (config_.pupil_amplitude)
      for (int x = x0; x < x1; ++x) {
        const double m = std::abs(row[x]);
        row[x] = m > 0.0 ? row[x] * (a0 / m) : cplx(a0, 0.0);
      }
  }
}

// RMS over the mask of arg(a conj(b)), radians.
static double rms_phase_change(const Field& a, const Field& b, const Mask& m) {
  double s = 0.0;
  long n = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (m(i)) {
      const double d = std::arg(a(i) * std::conj(b(i)));
      s += d * d;
      ++n;
    }
  return std::sqrt(s / double(n));
}

GsResult GsReconstructor::run(const std::vector<Image>& intensities, const Field* initial,
                              const Image* true_phase) const {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = setup_.grid.n;
  if (intensities.size() != setup_.planes.size())
    throw std::invalid_argument("got " + std::to_string(intensities.size()) + " intensity planes, the setup has " +
                                std::to_string(setup_.planes.size()));
  GsResult r;
  std::vector<Image> amplitudes;
  for (std::size_t k = 0; k < intensities.size(); ++k) {
    const Image& im = intensities[k];
    if (im.rows() != n || im.cols() != n)
      throw std::invalid_argument("intensity plane " + std::to_string(k + 1) + " is " + std::to_string(im.rows()) +
                                  " x " + std::to_string(im.cols()) + ", the grid is " + std::to_string(n) + " x " +
                                  std::to_string(n));
    if (!im.allFinite()) throw std::invalid_argument("intensity plane " + std::to_string(k + 1) + " holds NaN or Inf");
    r.negative_pixels += (window_ && (im < 0.0)).count();
    amplitudes.push_back(im.max(0.0).sqrt());
    // Nothing is measured outside the window; on the whole grid it counts as 0.
    if (config_.replace_whole_grid) amplitudes.back() = window_.select(amplitudes.back(), 0.0);
  }
  if (true_phase && (true_phase->rows() != n || true_phase->cols() != n))
    throw std::invalid_argument("true phase is " + std::to_string(true_phase->rows()) + " x " +
                                std::to_string(true_phase->cols()) + ", the grid is " + std::to_string(n));

  const double a0 = start_amplitude(amplitudes);
  Field u;
  if (initial) {
    if (initial->rows() != n || initial->cols() != n)
      throw std::invalid_argument("initial field is " + std::to_string(initial->rows()) + " x " +
                                  std::to_string(initial->cols()) + ", the grid is " + std::to_string(n));
    u = pupil_.select(*initial, cplx(0.0, 0.0));
  } else if (config_.start == GsStart::centroid_tilt) {
    // The centroids' tilt at the flat start's amplitude.
    const Image ph = tilt_phase(setup_.grid, centroid_tilt(setup_, intensities));
    u = Field::Zero(n, n);
    for (Eigen::Index i = 0; i < u.size(); ++i)
      if (pupil_(i)) u(i) = std::polar(a0, ph(i));
  } else {
    // Flat phase; amplitude from the first plane's energy spread over the pupil.
    u = pupil_.select(Field::Constant(n, n, cplx(a0, 0.0)), cplx(0.0, 0.0));
  }

  const double to_m = setup_.grid.wavelength / (2.0 * kPi);
  Field before;  // the previous loop's input, for the heavy ball
  double m1 = 0.0, m2 = 0.0;  // the GS steps' RMS of the last two loops
  for (int it = 0; it < config_.max_iter; ++it) {
    const Field previous = u;
    const bool escape = config_.escape_ratio > 0.0 && it >= 2 &&
                        r.history[it - 1].change_m > config_.escape_ratio * r.history[it - 2].change_m;
    r.escape_loops += escape;
    loop(u, amplitudes, a0, escape ? config_.escape_relax : config_.amplitude_relax);
    const double gs_step = rms_phase_change(u, previous, pupil_);
    double beta = config_.momentum;
    if (config_.momentum_adaptive_max > 0.0 && it >= 2 && m2 > 0.0) {
      const double q = m1 / m2;  // the observed contraction of the GS step
      beta = q < 1.0 ? std::min(config_.momentum_adaptive_max, q / (1.0 - q)) : 0.0;
    }
    if (beta != 0.0)
      for (Eigen::Index i = 0; i < u.size(); ++i)
        if (pupil_(i)) u(i) *= std::polar(1.0, beta * std::arg(u(i) * std::conj(previous(i))));
    if (config_.heavy_ball != 0.0 && it > 0)
      for (Eigen::Index i = 0; i < u.size(); ++i)
        if (pupil_(i)) u(i) *= std::polar(1.0, config_.heavy_ball * std::arg(previous(i) * std::conj(before(i))));
    if (config_.heavy_ball != 0.0) before = previous;
    m2 = m1;
    m1 = gs_step;
    GsStep step;
    // Without momentum the estimate's change is the GS step: no second pass.
    const bool moved = beta != 0.0 || (config_.heavy_ball != 0.0 && it > 0);
    step.change_m = (config_.change_of_gs_step || !moved ? gs_step : rms_phase_change(u, previous, pupil_)) * to_m;
    step.residual_m = true_phase ? rms_wrapped_piston_removed(phase_of(u), *true_phase, inner_) * to_m
                                 : std::numeric_limits<double>::quiet_NaN();
    r.history.push_back(step);
    r.iterations = it + 1;
    if (step.change_m < config_.tol) {
      r.converged = true;
      break;
    }
    if (config_.stall_ratio > 0.0 && it > 0 && step.change_m > config_.stall_ratio * r.history[it - 1].change_m) {
      r.stalled = true;
      break;
    }
  }
  r.field = u;
  r.phase = pupil_.select(phase_of(u), 0.0);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace nlcwfs
