// The tilt start of the GS loop (docs/architecture.md, section 4, "The tilt
// start"; docs/results.md, "The tilt start and the escape relaxation"): a
// start phase from the planes' intensity centroids instead of a flat one.
//
// In the paraxial limit the intensity centroid of a propagated field moves
// along z in a straight line whose slope is the field's mean propagation
// angle, the intensity-weighted mean phase gradient over k. A least-squares
// line through the planes' (z, centroid) pairs measures that angle; the start
// phase is the tilt k (t_x X + t_y Y) over the pupil. Only the detector
// window is measured, so only it enters the centroids.
#pragma once

#include <vector>

#include "model/field.hpp"
#include "model/sensor.hpp"

namespace nlcwfs {

struct CentroidTilt {
  double x = 0.0;  // mean propagation angle along x (columns), rad
  double y = 0.0;  // along y (rows), rad
};

// intensities: one N x N image per plane, in the setup's plane order. Throws
// std::invalid_argument when the planes do not span two distances or a
// plane holds no light in the detector window.
CentroidTilt centroid_tilt(const SensorSetup& setup, const std::vector<Image>& intensities);

// The phase k (t.x X + t.y Y), rad, on the whole grid; X, Y from the grid's
// centre pixel (N/2, N/2), where the pupil is centred.
Image tilt_phase(const Grid& grid, const CentroidTilt& t);

}  // namespace nlcwfs
