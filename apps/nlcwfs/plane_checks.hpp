// The checks of a list of plane distances, the same for --planes and for the
// Z1..ZP keys of a simulation folder's headers (docs/usage.md, "Limits"):
// 1 to kMaxPlanes planes, each finite, non-zero and distinct, and each within
// reach of a grid (a plane that no grid of at most kMaxDesignGrid px would
// sample is refused; one the grid at hand aliases or lets the beam wrap is
// warned about).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/field.hpp"

namespace nlcwfs::app {

// The name of plane k (0-based) in messages: "--planes item 2",
// "'sim/intensities_s000.fits': header key 'Z2'".
using PlaneLabel = std::function<std::string(std::size_t)>;

// Count, finite, non-zero, distinct; `list` names the whole list.
void check_plane_values(const std::vector<double>& z, const std::string& list, const PlaneLabel& label);

// The grid side that samples a plane at |z| without aliasing and holds the
// beam D + 2 lambda |z| / r0 (r0 = inf: no turbulence), in doubles.
double grid_px_for_plane(double z, double dx, double wavelength, double diameter, double r0);

// On a grid of a given size: refuses a plane that would need more than
// kMaxDesignGrid px; returns the propagation warnings of the others, each
// message once.
std::vector<std::string> plane_warnings(const Grid& g, const std::vector<double>& z, double diameter, double r0,
                                        const PlaneLabel& label);

}  // namespace nlcwfs::app
