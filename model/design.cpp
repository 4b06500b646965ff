#include "model/design.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nlcwfs {

static void require_positive(const char* name, double v, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream s;
    s << name << " = " << v << unit << ": must be a finite number > 0";
    throw std::invalid_argument(s.str());
  }
}

void DesignInput::validate() const {
  require_positive("diameter", diameter, " m");
  require_positive("wavelength", wavelength, " m");
  require_positive("D/r0", d_r0, "");
  require_positive("px-per-r0", px_per_r0, "");
  require_positive("c_far", c_far, "");
}

double grid_minimum(const Design& d, const DesignInput& in, double z_max) {
  z_max = std::fabs(z_max);
  const double beam_px = std::ceil((in.diameter + 2.0 * in.wavelength * z_max / d.r0) / d.dx - 1e-9);
  const double alias_px = std::ceil(in.wavelength * z_max / (d.dx * d.dx) - 1e-9);
  const double need = std::max(beam_px + std::fmod(beam_px, 2.0), alias_px);
  return need + std::fmod(need, 2.0);
}

double grid_needed(const Design& d, const DesignInput& in, double z_max) {
  const double need = grid_minimum(d, in, z_max);
  if (!(need <= kMaxDesignGrid)) return std::isnan(need) ? INFINITY : need;
  double p = 1.0;
  while (p < need) p *= 2.0;
  return p;
}

void fit_grid(Design& d, const DesignInput& in, double z_max) {
  const double need = grid_needed(d, in, z_max);
  if (!(need <= kMaxDesignGrid)) {
    std::ostringstream s;
    s << "grid for planes out to |z| = " << std::fabs(z_max) << " m at dx = " << d.dx << " m: needs n >= " << need
      << "; allowed: n <= " << kMaxDesignGrid;
    throw std::invalid_argument(s.str());
  }
  z_max = std::fabs(z_max);
  d.far_beam_m = in.diameter + 2.0 * in.wavelength * z_max / d.r0;
  const int beam_px = static_cast<int>(std::ceil(d.far_beam_m / d.dx - 1e-9));
  d.detector_px = beam_px + (beam_px % 2);
  const int alias_px = static_cast<int>(std::ceil(in.wavelength * z_max / (d.dx * d.dx) - 1e-9));
  d.n = next_power_of_two(std::max(d.detector_px, alias_px));
}

int next_power_of_two(int v) {
  int p = 1;
  while (p < v) p *= 2;
  return p;
}

int next_smooth_size(int v) {
  for (int n = std::max(2, v + v % 2);; n += 2) {
    int m = n;
    for (int f : {2, 3, 5})
      while (m % f == 0) m /= f;
    if (m == 1) return n;
  }
}

std::vector<double> symmetric_planes(double z_near, double z_far) { return {z_far, -z_far, z_near, -z_near}; }

std::vector<double> Design::planes() const { return symmetric_planes(z_near, z_far); }

// Derived lengths must be finite and normal: an overflow (D = 1e308) or an
// underflow to 0 would pass for a value and end as a plane at the pupil or a
// grid of 1 pixel.
static void require_length(const char* name, double v, const DesignInput& in) {
  if (!(v >= 2.2250738585072014e-308) || !std::isfinite(v)) {
    std::ostringstream s;
    s << name << " = " << v << " from diameter = " << in.diameter << " m, wavelength = " << in.wavelength
      << " m, D/r0 = " << in.d_r0 << ", px-per-r0 = " << in.px_per_r0
      << ": must be a finite number > 0; allowed: inputs that keep it so";
    throw std::invalid_argument(s.str());
  }
}

// The planes before the grid: the paper's Z_T and C D^2/lambda, or with
// the bounds on both (design.hpp, the rules).
static Design placed_planes(const DesignInput& in, bool bounded) {
  in.validate();
  Design d;
  d.r0 = in.diameter / in.d_r0;
  d.z_talbot = 2.0 * d.r0 * d.r0 / in.wavelength;
  d.z_near = d.z_talbot;
  d.z_far = in.c_far * in.diameter * in.diameter / in.wavelength;
  if (bounded) {
    d.z_far = std::max(d.z_far, 2.0 * d.z_talbot);
    d.z_near = std::clamp(d.z_far / kFarOverNear, d.z_talbot, kNearTalbotMax * d.z_talbot);
  }
  d.dx = d.r0 / in.px_per_r0;
  d.pupil_px = in.diameter / d.dx;
  require_length("r0", d.r0, in);
  require_length("Z_near", d.z_near, in);
  require_length("Z_far", d.z_far, in);
  require_length("dx", d.dx, in);
  require_length("pupil px", d.pupil_px, in);
  return d;
}

Design paper_rule_design(const DesignInput& in) {
  Design d = placed_planes(in, false);
  fit_grid(d, in, d.z_far);
  return d;
}

Design design_sensor(const DesignInput& in) {
  Design d = placed_planes(in, true);
  fit_grid(d, in, d.z_far);
  if (in.px_per_r0 < 4.0) {
    std::ostringstream s;
    s << "px-per-r0 = " << in.px_per_r0 << ": below the 4-5 pixels per r0 at which the paper reaches Strehl ~0.8";
    d.warnings.push_back(s.str());
  }
  if (d.n > 4096) {
    std::ostringstream s;
    s << "grid n = " << d.n << " is large: a GS iteration costs 10 FFTs of that size";
    d.warnings.push_back(s.str());
  }
  return d;
}

const char* near_rule(const Design& d) {
  if (d.z_near == d.z_talbot) return "Z_T";
  if (d.z_near == kNearTalbotMax * d.z_talbot) return "4 Z_T";
  return "Z_far/2^(3/2)";
}

double fresnel_number(double diameter, double wavelength, double z) {
  return diameter * diameter / (wavelength * std::fabs(z));
}

double scale_distance(double z, double d_from, double lambda_from, double d_to, double lambda_to) {
  return z * (d_to * d_to / lambda_to) / (d_from * d_from / lambda_from);
}

}  // namespace nlcwfs
