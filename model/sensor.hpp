// One nlCWFS configuration as the simulator and the reconstructor share it:
// the detector grid (which is also the reconstruction grid, 1:1 with the
// pupil), the pupil, the measurement planes in loop order, the detector crop
// and the photon budget.
#pragma once

#include <vector>

#include "model/design.hpp"
#include "model/field.hpp"

namespace nlcwfs {

// The most measurement planes a setup holds: one limit for the simulator,
// the reconstructor and the files between them (the fixed-point kernel holds
// fewer, hls/params.hpp).
constexpr int kMaxPlanes = 64;

struct SensorSetup {
  Grid grid;                    // detector pitch dx, N, wavelength
  double diameter = 0.5;        // pupil diameter D, m
  std::vector<double> planes;   // z of each plane, m, in GS loop order
  int detector_px = 0;          // side of the central crop the detector records (0: all N)
  double photons = 1e7;         // photons in the pupil summed over all planes

  // Throws std::invalid_argument naming the bad value and what is allowed:
  // 1 to kMaxPlanes planes, none at z = 0, none repeated; pupil inside the grid;
  // crop even and <= N.
  void validate() const;

  int crop() const { return detector_px > 0 ? detector_px : grid.n; }
  // The detector window: the central crop() x crop() pixels.
  Mask detector_window() const;
  // Pupil amplitude sqrt(photons / (n_pupil_pixels * n_planes)) (docs/architecture.md, "Physics").
  double pupil_amplitude() const;
};

// The pupil field of a setup with the given phase (rad, N x N): amplitude
// pupil_amplitude() on the pupil, 0 outside.
Field pupil_field(const SensorSetup& setup, const Image& phase);

// The design calculator's sensor as built: grid {d.n, d.dx, in.wavelength},
// pupil diameter in.diameter, the symmetric four planes d.planes() and the
// crop d.detector_px; photons keep the default. `d` is design_sensor(in).
SensorSetup sensor_from_design(const Design& d, const DesignInput& in);

}  // namespace nlcwfs
