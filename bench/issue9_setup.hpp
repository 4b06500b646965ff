// The sensors of issue 9's configurations, shared by bench_gs_methods,
// bench_hls_plane_order and bench_hls_unwrap_cases: the design calculator
// at D/r0 = 8 ("default", its planes listed -Zn, +Zn, -Zf, +Zf) or 4
// ("paper", planes -47, 47, -180, 180 km, grid and crop fitted to the
// farthest), 4 px per r0, 532 nm, D = 0.5 m; and its screens (seed, seed + 1, ...) measured as `nlcwfs
// reconstruct` measures them (model/measurement, simulate_measurement).
#pragma once

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/design.hpp"
#include "model/measurement.hpp"
#include "model/phase_screen.hpp"
#include "model/sensor.hpp"

namespace nlcwfs::bench {

// The stopping tolerance of issue 9's benches, m: 1 nm, the default when
// docs/results.md measured their tables with them (before "The stopping
// rule" made it 4 nm), so that the commands there still give those tables
// and a bench cache stays valid. bench_hls_plane_order --tol measures others.
constexpr double kIssue9Tol = 1e-9;

inline SensorSetup issue9_setup(const std::string& config, double& r0) {
  if (config != "paper" && config != "default")
    throw std::invalid_argument("config = " + config + ": must be paper or default");
  DesignInput in;
  in.d_r0 = config == "paper" ? 4.0 : 8.0;
  Design d = design_sensor(in);
  SensorSetup s = sensor_from_design(d, in);
  // The benches' plane indices (0 = -Zn, 1 = +Zn, 2 = -Zf, 3 = +Zf) are the
  // paper's order, not the design calculator's loop order (+Zf first).
  s.planes = {-d.z_near, d.z_near, -d.z_far, d.z_far};
  if (config == "paper") {
    s.planes = {-47e3, 47e3, -180e3, 180e3};
    fit_grid(d, in, 180e3);
    s.grid = Grid{d.n, d.dx, in.wavelength};
    s.detector_px = std::min(d.detector_px, d.n);
  }
  s.validate();
  r0 = d.r0;
  return s;
}

inline std::vector<Measurement> issue9_screens(const SensorSetup& setup, double r0, int oversample, int screens,
                                               std::uint64_t seed, FftBackend fft) {
  ScreenParams sp;
  const Grid fg = fine_grid(setup, oversample);
  sp.n = fg.n;
  sp.dx = fg.dx;
  sp.r0 = r0;
  std::vector<Measurement> out;
  for (int s = 0; s < screens; ++s)
    out.push_back(simulate_measurement(setup, oversample, make_phase_screen(sp, seed + std::uint64_t(s)), fft));
  return out;
}

}  // namespace nlcwfs::bench
