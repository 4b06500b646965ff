// nlcwfs propagate: a complex field (FITS cube (2, N, N), real then
// imaginary) propagated by z with the angular-spectrum method.
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/io/fits.hpp"
#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/output_file.hpp"
#include "apps/nlcwfs/propagate_options.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {
namespace {

struct PropagateCommandOptions {
  std::string in;
  PropagateOptions p;
  OutputOptions out;
};

void run_propagate(const PropagateCommandOptions& c) {
  const PropagateOptions& o = c.p;
  if (c.in.empty()) throw std::invalid_argument("--in: an input field FITS file is needed");
  if (c.out.out.empty()) throw std::invalid_argument("--out: an output FITS file is needed");
  check_propagate_flags(o);
  const std::vector<long> axes = io::data_shape(c.in);  // checked against the file's size, nothing read yet
  if (axes.size() == 3) check_memory(propagation_bytes(axes[0]), "propagate of '" + c.in + "'");
  OutputFile out(c.out.out, "--out");  // locked, whole or not at all (output_file.hpp)
  const Field u = io::read_field(c.in);
  const Propagated r = propagate_checked(u, o, "--in '" + c.in + "'");
  for (const auto& w : r.warnings) std::cerr << "nlcwfs: warning: " << w << "\n";
  io::write_field(out.path(), r.field,
                  {{"DX", o.dx, "pitch, m"},
                   {"WAVELEN", o.wavelength, "wavelength, m"},
                   {"Z", o.z, "propagated by, m"},
                   {"BANDLIM", long(o.band_limit), "band-limited angular spectrum"}});
  out.commit();
  const double e_out = r.field.abs2().sum();
  if (c.out.json)
    std::cout << nlohmann::json{{"out", c.out.out}, {"energy_in", r.energy_in}, {"energy_out", e_out},
                                {"warnings", r.warnings}}
                     .dump(2)
              << "\n";
  else
    std::cout << "wrote " << c.out.out << ": " << u.rows() << " x " << u.rows() << " field at z = " << o.z
              << " m (energy ratio " << e_out / r.energy_in << ")\n";
}

}  // namespace

void register_propagate(CLI::App& app) {
  auto o = std::make_shared<PropagateCommandOptions>();
  CLI::App* c = app.add_subcommand("propagate", "Propagate a complex field (FITS cube (2, N, N)) by z");
  add_text(c, "--in", o->in, "Input field FITS, shape (2, N, N)")->required();
  add_propagate_flags(c, o->p);
  add_output_flags(c, o->out, "Output field FITS");
  add_memory_flag(c);
  c->callback([o] { run_propagate(*o); });
}

}  // namespace nlcwfs::app
