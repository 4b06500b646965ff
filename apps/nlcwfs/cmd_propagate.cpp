// nlcwfs propagate: a complex field (FITS cube (2, N, N), real then
// imaginary) propagated by z with the angular-spectrum method.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "apps/io/fits.hpp"
#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/output_file.hpp"
#include "apps/nlcwfs/plane_checks.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "model/propagator.hpp"

namespace nlcwfs::app {
namespace {

struct PropagateOptions {
  std::string in;
  double z = 0.0, dx = 0.0, wavelength = 532e-9;
  std::string fft = kDefaultFft;
  bool band_limit = false;
  OutputOptions out;
};

void run_propagate(const PropagateOptions& o) {
  if (o.in.empty()) throw std::invalid_argument("--in: an input field FITS file is needed");
  if (o.out.out.empty()) throw std::invalid_argument("--out: an output FITS file is needed");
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
  const FftBackend fft = parse_fft_backend(o.fft);
  const std::vector<long> axes = io::data_shape(o.in);  // checked against the file's size, nothing read yet
  if (axes.size() == 3) check_memory(propagation_bytes(axes[0]), "propagate of '" + o.in + "'");
  OutputFile out(o.out.out, "--out");  // locked, whole or not at all (output_file.hpp)
  const Field u = io::read_field(o.in);
  const double e_in = u.abs2().sum();
  if (!(e_in > 0.0))
    throw std::invalid_argument("--in '" + o.in + "': the field is zero everywhere; allowed: a field with energy");
  const Grid g{int(u.rows()), o.dx, o.wavelength};
  g.validate();
  // A distance no grid could sample is refused by name (the warnings would print a grid side of 300 digits).
  plane_warnings(g, {o.z}, 0.0, INFINITY, [](std::size_t) { return flag_label("--z"); });
  const auto warnings = propagation_warnings(g, o.z, 0.0, std::numeric_limits<double>::infinity());
  for (const auto& w : warnings) std::cerr << "nlcwfs: warning: " << w << "\n";
  const Field v = propagate(u, g, o.z, fft, o.band_limit);
  io::write_field(out.path(), v,
                  {{"DX", o.dx, "pitch, m"},
                   {"WAVELEN", o.wavelength, "wavelength, m"},
                   {"Z", o.z, "propagated by, m"},
                   {"BANDLIM", long(o.band_limit), "band-limited angular spectrum"}});
  out.commit();
  const double e_out = v.abs2().sum();
  if (o.out.json)
    std::cout << nlohmann::json{{"out", o.out.out}, {"energy_in", e_in}, {"energy_out", e_out}, {"warnings", warnings}}
                     .dump(2)
              << "\n";
  else
    std::cout << "wrote " << o.out.out << ": " << g.n << " x " << g.n << " field at z = " << o.z
              << " m (energy ratio " << e_out / e_in << ")\n";
}

}  // namespace

void register_propagate(CLI::App& app) {
  auto o = std::make_shared<PropagateOptions>();
  CLI::App* c = app.add_subcommand("propagate", "Propagate a complex field (FITS cube (2, N, N)) by z");
  add_text(c, "--in", o->in, "Input field FITS, shape (2, N, N)")->required();
  add_real(c, "--z", o->z, "Distance, m (negative: backwards)", Bounds::any())->required();
  add_real(c, "--dx", o->dx, "Pitch, m", Bounds::positive())->required();
  add_real(c, "--wavelength", o->wavelength, "Wavelength, m", Bounds::positive());
  add_text(c, "--fft", o->fft, "FFT backend: kiss or fftw");
  c->add_flag("--band-limit", o->band_limit, "Band-limited angular spectrum (Matsushima & Shimobaba)");
  add_output_flags(c, o->out, "Output field FITS");
  add_memory_flag(c);
  c->callback([o] { run_propagate(*o); });
}

}  // namespace nlcwfs::app
