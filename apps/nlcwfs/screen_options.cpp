// Screen flags and parameters (screen_options.hpp).
#include "apps/nlcwfs/screen_options.hpp"

#include <limits>
#include <string>

#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {

void add_screen_flags(CLI::App* c, ScreenOptions& o) {
  add_integer(c, "--n", o.n, "Samples per side (even)", 2, kMaxScreenSide, [](long long v) { return v % 2 == 0; },
              "an even number from 2 to " + std::to_string(kMaxScreenSide));
  add_real(c, "--dx", o.dx, "Pitch, m", Bounds::positive());
  add_real(c, "--r0", o.r0, "Fried parameter, m", Bounds::positive());
  add_real(c, "--L0", o.L0, "Outer scale, m (0: Kolmogorov)", Bounds::at_least(0.0));
  add_real(c, "--l0", o.l0, "Inner scale, m (0: none)", Bounds::at_least(0.0));
  add_integer(c, "--subharmonics", o.subharmonics, "Subharmonic levels 0-3", 0, 3);
  add_seed(c, "--seed", o.seed, "Random seed");
}

ScreenParams screen_params(const ScreenOptions& o) {
  ScreenParams p;
  p.n = o.n;
  p.dx = o.dx;
  p.r0 = o.r0;
  p.L0 = o.L0 > 0.0 ? o.L0 : std::numeric_limits<double>::infinity();
  p.l0 = o.l0;
  p.subharmonic_levels = o.subharmonics;
  p.validate();
  check_memory(screen_bytes(o.n), "screen --n " + std::to_string(o.n));
  return p;
}

}  // namespace nlcwfs::app
