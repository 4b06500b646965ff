// The design calculator: plane distances, sampling and grid for an nlCWFS.
//
// Rules (docs/architecture.md, "Physics"; the far-plane bound, docs/results.md,
// "The design's planes at small D/r0"; the near planes, "The near planes"):
//   Z_T    = 2 r0^2 / lambda                       (the Talbot distance of period r0)
//   Z_far  = max(C D^2 / lambda, 2 Z_T), C = 0.106
//   Z_near = Z_far / 2^(3/2), kept within [Z_T, 4 Z_T]
// The paper's C D^2/lambda is a lower bound on Z_far. The far planes sense
// scales coarser than the near planes: the Fresnel scale sqrt(lambda z) is
// sqrt(2) r0 at Z_T and 2 r0 at 2 Z_T, so Z_far >= 2 Z_T keeps the far planes
// an octave of Fresnel scale beyond the near ones. It binds only below
// D/r0 = sqrt(4 / C) = 6.14 (at D/r0 = 4 C D^2/lambda = 49.8 km < Z_T = 58.7
// km, the inversion it removes). The Z-maps run near planes first put the
// best near planes at Z_far / 2.6 to Z_far / 3.4, never inside Z_T, and at
// D/r0 = 16 at 4 Z_T, the farthest measured: Z_far / 2^(3/2) is within that
// band, a Fresnel scale 2^(3/4) finer than the far planes'; farther out,
// screens stagnate. In the design's loop order the maps' best cells are at
// Z_far / 3.5 (D/r0 = 4) and Z_far / 4.9 (D/r0 = 8), these planes 1.6% and
// 7.6% above them, and at D/r0 = 16 they are the best cell. So Z_near = Z_T up to D/r0 = 7.3,
// Z_far / 2^(3/2) (17.6 km) from there to 14.6, and 4 Z_T beyond; Z_far >
// Z_near for every input. The detector bounds Z_far from above: the crop
// and grid below are sized for the chosen Z_far, never the reverse.
// Distances scale between instruments at equal Fresnel number D^2/(lambda z).
// Sampling: dx = r0 / px_per_r0 at the detector (1:1 with the pupil).
// Grid: the far-plane beam, D + 2 lambda Z_far / r0 wide (pupil plus the spread
// of diffraction from r0-sized cells), must fit the detector crop, and the
// crop must fit the grid N, which must also keep the transfer function
// unaliased: N >= lambda Z_far / dx^2. N is rounded up to a power of two (the
// hardware FFT's size), the detector crop to an even number of pixels.
#pragma once

#include <string>
#include <vector>

namespace nlcwfs {

struct DesignInput {
  double diameter = 0.5;        // D, m
  double wavelength = 532e-9;   // m
  double d_r0 = 8.0;            // D / r0
  double px_per_r0 = 4.0;       // detector pixels per r0
  double c_far = 0.106;         // Z_far = c_far D^2 / lambda

  void validate() const;  // throws std::invalid_argument naming the bad value
};

struct Design {
  double r0 = 0;          // m
  double z_talbot = 0;    // Z_T = 2 r0^2 / lambda, m
  double z_near = 0;      // m
  double z_far = 0;       // m
  double dx = 0;          // m, detector (= reconstruction grid) pitch
  double pupil_px = 0;    // D / dx
  double far_beam_m = 0;  // D + 2 lambda Z_far / r0
  int detector_px = 0;    // crop holding the far-plane beam (even)
  int n = 0;              // grid size (power of two)
  std::vector<std::string> warnings;

  // Symmetric four planes in loop order, far planes first: +Z_far, -Z_far,
  // +Z_near, -Z_near (the paper lists them -Z_near, +Z_near, -Z_far, +Z_far;
  // this order takes fewer loops on both engines, docs/results.md, "What
  // became default, and what did not").
  std::vector<double> planes() const;
};

// Z_near's place against Z_far and the bounds on it (the rules above).
constexpr double kFarOverNear = 2.8284271247461903;  // 2^(3/2)
constexpr double kNearTalbotMax = 4.0;               // Z_near <= 4 Z_T

Design design_sensor(const DesignInput& in);

// Symmetric four planes at z_near and z_far in the design's loop order,
// far planes first: +Z_far, -Z_far, +Z_near, -Z_near (Design::planes()).
std::vector<double> symmetric_planes(double z_near, double z_far);

// Which of the rules above set d's Z_near: "Z_T", "Z_far/2^(3/2)" or "4 Z_T".
const char* near_rule(const Design& d);

// The paper's rule as printed, Z_near = Z_T and Z_far = C D^2 / lambda without the bounds,
// grid and crop sized for that Z_far: the calculator before the bound, whose
// planes are inverted below D/r0 = 4.35. Not a design: it is kept for the
// hardware tables' N = 32 configuration at D/r0 = 4 (default_dr4,
// hls/gen/nlcwfs_gen_tables.cpp), the size the N = 32 RTL tops are built for,
// where its near plane Z_T = 58.7 km needs exactly N = 32 (docs/architecture.md).
Design paper_rule_design(const DesignInput& in);

// The largest grid side the calculator gives (2^30): past it N^2 no longer
// fits the index types, so such a design is refused rather than wrapped.
constexpr double kMaxDesignGrid = 1073741824.0;

// The grid side fit_grid chooses for planes out to |z| = z_max, computed in
// doubles so that it is exact (a power of two) however far the plane; above
// kMaxDesignGrid it is only a lower bound, and infinite when not finite.
// d needs r0 and dx.
double grid_needed(const Design& d, const DesignInput& in, double z_max);

// The smallest even grid side that holds planes out to |z| = z_max (the
// beam crop and the unaliased transfer function), before any rounding;
// grid_needed rounds it up to a power of two.
double grid_minimum(const Design& d, const DesignInput& in, double z_max);

// Size the beam, detector crop and grid of `d` for planes out to |z| = z_max
// (design_sensor does this for Z_far; a user's own plane list may reach further).
// Throws std::invalid_argument when the grid would exceed kMaxDesignGrid.
void fit_grid(Design& d, const DesignInput& in, double z_max);

double fresnel_number(double diameter, double wavelength, double z);

// The distance with the same Fresnel number for another D and lambda.
double scale_distance(double z, double d_from, double lambda_from, double d_to, double lambda_to);

int next_power_of_two(int v);

// The smallest even 2^a 3^b 5^c (a >= 1) >= v: sizes both FFT backends
// transform fast (FFTW, and KISS's radix 2, 3, 4 and 5 butterflies); the
// studies' grids use them (docs/architecture.md, "The study runner"). The
// hardware FFT is radix 2, so the design calculator keeps powers of two.
int next_smooth_size(int v);

}  // namespace nlcwfs
