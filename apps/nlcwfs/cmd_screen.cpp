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
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {
namespace {

// A side whose N^2 samples still index as an int (model/ uses int sizes);
// the memory limit (memory_limit.hpp) usually stops a run well before.
constexpr int kMaxScreenSide = 32768;

struct ScreenOptions {
  int n = 256;
  double dx = 0.0078125, r0 = 0.03125, L0 = 0.0, l0 = 0.0;
  std::uint64_t seed = 1;
  int subharmonics = 3;
  OutputOptions out;
};

void run_screen(const ScreenOptions& o) {
  if (o.out.out.empty()) throw std::invalid_argument("--out: an output FITS file is needed");
  ScreenParams p;
  p.n = o.n;
  p.dx = o.dx;
  p.r0 = o.r0;
  p.L0 = o.L0 > 0.0 ? o.L0 : std::numeric_limits<double>::infinity();
  p.l0 = o.l0;
  p.subharmonic_levels = o.subharmonics;
  p.validate();
  check_memory(screen_bytes(o.n), "screen --n " + std::to_string(o.n));
  OutputFile out(o.out.out, "--out");  // locked, whole or not at all (output_file.hpp)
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
  if (o.out.json)
    std::cout << nlohmann::json{{"out", o.out.out}, {"n", o.n}, {"rms_rad", rms}}.dump(2) << "\n";
  else
    std::cout << "wrote " << o.out.out << ": " << o.n << " x " << o.n << " screen, RMS " << rms << " rad\n";
}

}  // namespace

void register_screen(CLI::App& app) {
  auto o = std::make_shared<ScreenOptions>();
  CLI::App* c = app.add_subcommand("screen", "Write a phase screen (radians) as FITS");
  add_integer(c, "--n", o->n, "Samples per side (even)", 2, kMaxScreenSide, [](long long v) { return v % 2 == 0; },
              "an even number from 2 to " + std::to_string(kMaxScreenSide));
  add_real(c, "--dx", o->dx, "Pitch, m", Bounds::positive());
  add_real(c, "--r0", o->r0, "Fried parameter, m", Bounds::positive());
  add_real(c, "--L0", o->L0, "Outer scale, m (0: Kolmogorov)", Bounds::at_least(0.0));
  add_real(c, "--l0", o->l0, "Inner scale, m (0: none)", Bounds::at_least(0.0));
  add_integer(c, "--subharmonics", o->subharmonics, "Subharmonic levels 0-3", 0, 3);
  add_seed(c, "--seed", o->seed, "Random seed");
  add_output_flags(c, o->out, "Output FITS file");
  add_memory_flag(c);
  c->callback([o] { run_screen(*o); });
}

}  // namespace nlcwfs::app
