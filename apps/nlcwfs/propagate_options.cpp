// Propagate flags and the checked propagation (propagate_options.hpp).
#include "apps/nlcwfs/propagate_options.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/plane_checks.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "model/propagator.hpp"

namespace nlcwfs::app {

void add_propagate_flags(CLI::App* c, PropagateOptions& o) {
  add_real(c, "--z", o.z, "Distance, m (negative: backwards)", Bounds::any())->required();
  add_real(c, "--dx", o.dx, "Pitch, m", Bounds::positive())->required();
  add_real(c, "--wavelength", o.wavelength, "Wavelength, m", Bounds::positive());
  add_text(c, "--fft", o.fft, "FFT backend: kiss or fftw");
  c->add_flag("--band-limit", o.band_limit, "Band-limited angular spectrum (Matsushima & Shimobaba)");
}

FftBackend check_propagate_flags(const PropagateOptions& o) {
  // %g, so that small values such as 5e-07 are named as given (std::to_string
  // would print -0.000000).
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  if (!std::isfinite(o.z)) throw std::invalid_argument("z = " + num(o.z) + ": must be a finite distance in m");
  if (!(o.dx > 0.0 && std::isfinite(o.dx)))
    throw std::invalid_argument("dx = " + num(o.dx) + " m: must be a finite number > 0");
  if (!(o.wavelength > 0.0 && std::isfinite(o.wavelength)))
    throw std::invalid_argument("wavelength = " + num(o.wavelength) + " m: must be a finite number > 0");
  return parse_fft_backend(o.fft);
}

Propagated propagate_checked(const Field& u, const PropagateOptions& o, const std::string& source) {
  const FftBackend fft = check_propagate_flags(o);
  Propagated out;
  out.energy_in = u.abs2().sum();
  if (!(out.energy_in > 0.0))
    throw std::invalid_argument(source + ": the field is zero everywhere; allowed: a field with energy");
  const Grid g{int(u.rows()), o.dx, o.wavelength};
  g.validate();
  // A distance no grid could sample is refused by name (the warnings would print a grid side of 300 digits).
  plane_warnings(g, {o.z}, 0.0, INFINITY, [](std::size_t) { return flag_label("--z"); });
  out.warnings = propagation_warnings(g, o.z, 0.0, std::numeric_limits<double>::infinity());
  out.field = propagate(u, g, o.z, fft, o.band_limit);
  return out;
}

}  // namespace nlcwfs::app
