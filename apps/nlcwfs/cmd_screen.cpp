// nlcwfs screen: one Kolmogorov (or von Karman) phase screen in radians,
// written as a float64 FITS image with header keys DX, R0, SEED.
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "apps/io/fits.hpp"
#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/output_file.hpp"
#include "apps/nlcwfs/screen_options.hpp"

namespace nlcwfs::app {
namespace {

struct ScreenCommandOptions {
  ScreenOptions screen;
  OutputOptions out;
};

void run_screen(const ScreenCommandOptions& c) {
  const ScreenOptions& o = c.screen;
  if (c.out.out.empty()) throw std::invalid_argument("--out: an output FITS file is needed");
  const ScreenParams p = screen_params(o);
  OutputFile out(c.out.out, "--out");  // locked, whole or not at all (output_file.hpp)
  const Image s = make_phase_screen(p, o.seed);
  io::write_image(out.path(), s,
                  {{"BUNIT", std::string("rad"), "phase"},
                   {"DX", o.dx, "pitch, m"},
                   {"R0", o.r0, "Fried parameter, m"},
                   {"L0", o.L0, "outer scale, m (0: Kolmogorov)"},
                   {"SMALL_L0", o.l0, "inner scale, m"},
                   {"SUBHARM", long(o.subharmonics), "subharmonic levels"},
                   {"SEED", long(o.seed), "random seed"}});
  out.commit();
  const double rms = std::sqrt((s - s.mean()).square().mean());
  if (c.out.json)
    std::cout << nlohmann::json{{"out", c.out.out}, {"n", o.n}, {"rms_rad", rms}}.dump(2) << "\n";
  else
    std::cout << "wrote " << c.out.out << ": " << o.n << " x " << o.n << " screen, RMS " << rms << " rad\n";
}

}  // namespace

void register_screen(CLI::App& app) {
  auto o = std::make_shared<ScreenCommandOptions>();
  CLI::App* c = app.add_subcommand("screen", "Write a phase screen (radians) as FITS");
  add_screen_flags(c, o->screen);
  add_output_flags(c, o->out, "Output FITS file");
  add_memory_flag(c);
  c->callback([o] { run_screen(*o); });
}

}  // namespace nlcwfs::app
