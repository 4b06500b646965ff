// Plane-list checks (plane_checks.hpp). The model validates a setup too
// (SensorSetup::validate); these run first so that a message names the flag
// or the header key the distance came from.
#include "apps/nlcwfs/plane_checks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "apps/nlcwfs/strict_number.hpp"
#include "model/design.hpp"
#include "model/propagator.hpp"
#include "model/sensor.hpp"

namespace nlcwfs::app {

void check_plane_values(const std::vector<double>& z, const std::string& list, const PlaneLabel& label) {
  if (z.empty() || z.size() > static_cast<std::size_t>(kMaxPlanes))
    throw std::invalid_argument(list + ": " + std::to_string(z.size()) + " planes; allowed: 1 to " +
                                std::to_string(kMaxPlanes));
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (!std::isfinite(z[i]))
      throw std::invalid_argument(label(i) + ": z = " + number_text(z[i]) + " m; allowed: a finite distance");
    if (z[i] == 0.0)
      throw std::invalid_argument(label(i) +
                                  ": z = 0 m: a plane at the pupil carries no phase information; allowed: z != 0");
    for (std::size_t j = 0; j < i; ++j)
      if (z[j] == z[i])
        throw std::invalid_argument(label(j) + " and " + label(i) + " are both at z = " + number_text(z[i]) +
                                    " m: distances must be distinct");
  }
}

double grid_px_for_plane(double z, double dx, double wavelength, double diameter, double r0) {
  const double az = std::fabs(z);
  const double alias = wavelength * az / (dx * dx);
  const double beam = (diameter + (std::isfinite(r0) ? 2.0 * wavelength * az / r0 : 0.0)) / dx;
  return std::max(alias, beam);
}

std::vector<std::string> plane_warnings(const Grid& g, const std::vector<double>& z, double diameter, double r0,
                                        const PlaneLabel& label) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double need = grid_px_for_plane(z[i], g.dx, g.wavelength, diameter, r0);
    if (!(need <= kMaxDesignGrid)) {
      // The farthest |z| a grid of kMaxDesignGrid px samples at this pitch.
      double reach = kMaxDesignGrid * g.dx * g.dx / g.wavelength;
      if (std::isfinite(r0)) reach = std::min(reach, (kMaxDesignGrid * g.dx - diameter) * r0 / (2.0 * g.wavelength));
      throw std::invalid_argument(label(i) + ": z = " + number_text(z[i]) + " m is beyond any grid: sampling it at dx = " +
                                  number_text(g.dx) + " m needs n >= " + number_text(need) + "; allowed: |z| <= " +
                                  number_text(reach) + " m");
    }
    for (const std::string& w : propagation_warnings(g, z[i], diameter, r0))
      if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return out;
}

}  // namespace nlcwfs::app
