// What the sensor flags build (options.hpp), checked as it is built: every
// derived quantity finite, in range and within its integer type, and a bad
// one named by the flags it came from ("--diameter = 1e308", not "grid n = 1";
// docs/usage.md, "Limits"). The model checks again (model/design.cpp,
// model/sensor.cpp); these checks come first so the message names the input.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/plane_checks.hpp"
#include "model/measurement.hpp"

namespace nlcwfs::app {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

std::string optics(const SensorOptions& o) {
  return flag_value("--diameter", o.diameter) + ", " + flag_value("--wavelength", o.wavelength) + ", " +
         flag_value("--dr0", o.d_r0) + ", " + flag_value("--px-per-r0", o.px_per_r0);
}

// A derived length: finite and a normal double (not an overflow, not an
// underflow towards 0).
void require_length(double v, const std::string& from, const std::string& what) {
  require(std::isfinite(v) && v >= DBL_MIN,
          from + ": " + what + " = " + number_text(v) + " m; allowed: values that keep it a finite length > 0");
}

std::string plane_label(std::size_t k) { return flag_label("--planes") + " item " + std::to_string(k + 1); }

}  // namespace

DesignInput SensorOptions::design_input() const {
  DesignInput in;
  in.diameter = diameter;
  in.wavelength = wavelength;
  in.d_r0 = d_r0;
  in.px_per_r0 = px_per_r0;
  return in;
}

Design SensorOptions::design() const {
  const double r0 = diameter / d_r0;
  require_length(r0, flag_value("--diameter", diameter) + ", " + flag_value("--dr0", d_r0), "r0 = D/dr0");
  require_length(2.0 * r0 * r0 / wavelength,
                 flag_value("--diameter", diameter) + ", " + flag_value("--dr0", d_r0) + ", " +
                     flag_value("--wavelength", wavelength),
                 "Z_T = 2 r0^2/lambda");
  require_length(0.106 * diameter * diameter / wavelength,
                 flag_value("--diameter", diameter) + ", " + flag_value("--wavelength", wavelength),
                 "Z_far = 0.106 D^2/lambda");
  require_length(r0 / px_per_r0,
                 flag_value("--diameter", diameter) + ", " + flag_value("--dr0", d_r0) + ", " +
                     flag_value("--px-per-r0", px_per_r0),
                 "pitch dx = r0/px-per-r0");
  // The pupil spans D/dx = dr0 px-per-r0 pixels; below 2 its mask is empty.
  const double pupil_px = d_r0 * px_per_r0;
  require(pupil_px >= 2.0, flag_value("--dr0", d_r0) + ", " + flag_value("--px-per-r0", px_per_r0) +
                               ": the pupil is " + number_text(pupil_px) +
                               " px across; allowed: dr0 x px-per-r0 >= 2");
  const DesignInput in = design_input();
  Design probe;
  probe.r0 = r0;
  probe.dx = r0 / px_per_r0;
  // The design's Z_far, max(C D^2/lambda, 2 Z_T) (model/design.hpp).
  const double z_far = std::max(in.c_far * diameter * diameter / wavelength, 4.0 * r0 * r0 / wavelength);
  const double need = grid_needed(probe, in, z_far);
  require(need <= kMaxDesignGrid, optics(*this) + ": the design calculator's grid would be n = " +
                                      number_text(need) + " px; allowed: n <= " + number_text(kMaxDesignGrid) +
                                      " (fewer px per r0 or a smaller D/r0)");
  return design_sensor(in);
}

SensorSetup SensorOptions::setup() const {
  const Design d = design();
  const DesignInput in = design_input();
  const bool own_planes = !planes.empty();
  const std::vector<double> z = own_planes ? parse_number_list(flag_label("--planes"), planes) : d.planes();
  check_plane_values(z, flag_label("--planes"), plane_label);

  // The grid and crop hold the farthest plane the user asked for.
  Design g = d;
  if (own_planes) {
    std::size_t far = 0;
    for (std::size_t k = 0; k < z.size(); ++k)
      if (std::fabs(z[k]) > std::fabs(z[far])) far = k;
    const double need = grid_needed(d, in, z[far]);
    if (n == 0)
      require(need <= kMaxGrid,
              plane_label(far) + ": z = " + number_text(z[far]) + " m needs a grid of n = " + number_text(need) +
                  " px at dx = " + number_text(d.dx) + " m; allowed: n <= " + std::to_string(kMaxGrid) +
                  " (nearer planes, or --n: the far plane then aliases)");
    else
      plane_warnings(Grid{n, d.dx, wavelength}, z, diameter, diameter / d_r0, plane_label);  // refuses the unreachable
    fit_grid(g, in, std::fabs(z[far]));
  } else if (n == 0) {
    require(d.n <= kMaxGrid, optics(*this) + ": the design calculator's grid is n = " + std::to_string(d.n) +
                                 " px; allowed: n <= " + std::to_string(kMaxGrid) +
                                 " (fewer px per r0, a smaller D/r0, or --n)");
  }
  const int grid_n = n > 0 ? n : g.n;
  const int pupil_px = static_cast<int>(std::ceil(diameter / d.dx));
  require(pupil_px + 2 <= grid_n,
          (n > 0 ? flag_label("--n") + " = " + std::to_string(n) : "the design's grid n = " + std::to_string(grid_n)) +
              " is too small for the " + std::to_string(pupil_px) + " px pupil; allowed: n >= " +
              std::to_string(pupil_px + 2 + pupil_px % 2) + " (the design calculator says " + std::to_string(g.n) +
              ")");
  require(detector_px <= grid_n, flag_label("--detector") + " = " + std::to_string(detector_px) +
                                     ": allowed: -1 (the design's crop), 0 (the whole grid) or an even number of px "
                                     "up to n = " + std::to_string(grid_n));
  require(!poisson || photons <= kMaxPoissonPhotons,
          flag_value("--photons", photons) + " with --poisson: allowed: photons <= " +
              number_text(kMaxPoissonPhotons) + " (2^52, the largest mean the Poisson generator draws)");
  require(seed + std::uint64_t(screens - 1) <= std::uint64_t(std::numeric_limits<long long>::max()),
          flag_label("--seed") + " = " + std::to_string(seed) + " with " + flag_label("--screens") + " = " +
              std::to_string(screens) + ": the last screen's seed passes 2^63 - 1; allowed: seed + screens - 1 <= " +
              std::to_string(std::numeric_limits<long long>::max()));

  SensorSetup s;
  s.grid = Grid{grid_n, d.dx, wavelength};
  s.diameter = diameter;
  s.planes = z;
  s.detector_px = detector_px < 0 ? std::min(g.detector_px, s.grid.n) : detector_px;
  s.photons = photons;
  s.validate();
  fine_grid(s, oversample);  // validates the oversampling
  return s;
}

GsConfig SensorOptions::gs() const {
  GsConfig g;
  g.tol = tol;
  g.max_iter = max_iter;
  if (pupil_amplitude != "on" && pupil_amplitude != "off")
    throw std::invalid_argument(flag_label("--pupil-amplitude") + " = " + pupil_amplitude + ": allowed on, off");
  g.pupil_amplitude = pupil_amplitude == "on";
  if (!(relax < 2.0)) throw std::invalid_argument(flag_value("--relax", relax) + ": allowed a number in (0, 2)");
  g.amplitude_relax = relax;
  if (start != "flat" && start != "tilt")
    throw std::invalid_argument(flag_label("--start") + " = " + start + ": allowed flat, tilt");
  g.start = start == "tilt" ? GsStart::centroid_tilt : GsStart::flat;
  g.escape_ratio = escape_ratio;
  if (!(escape_relax < 2.0))
    throw std::invalid_argument(flag_value("--escape-relax", escape_relax) + ": allowed a number in (0, 2)");
  g.escape_relax = escape_relax;
  g.fft = parse_fft_backend(fft);
  g.validate();
  return g;
}

NoiseModel SensorOptions::noise(int screen) const {
  NoiseModel m;
  m.poisson = poisson;
  m.read_noise = read_noise;
  m.seed = seed + 1000003ull * std::uint64_t(screen + 1);  // independent of the screen seeds
  m.validate();
  return m;
}

ScreenParams SensorOptions::screen_params() const {
  const SensorSetup s = setup();
  const Grid fg = fine_grid(s, oversample);
  ScreenParams p;
  p.n = fg.n;
  p.dx = fg.dx;
  p.r0 = diameter / d_r0;
  p.L0 = L0 > 0.0 ? L0 : std::numeric_limits<double>::infinity();
  p.l0 = l0;
  p.validate();
  return p;
}

}  // namespace nlcwfs::app
