#include "model/tilt_start.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "model/constants.hpp"

namespace nlcwfs {

CentroidTilt centroid_tilt(const SensorSetup& setup, const std::vector<Image>& intensities) {
  const int n = setup.grid.n, c = setup.crop(), lo = n / 2 - c / 2;  // the window, as SensorSetup::window
  const std::size_t p = setup.planes.size();
  if (intensities.size() != p)
    throw std::invalid_argument("tilt start: got " + std::to_string(intensities.size()) +
                                " intensity planes, the setup has " + std::to_string(p));
  double z_mean = 0.0;
  for (double z : setup.planes) z_mean += z / double(p);
  double szx = 0.0, szy = 0.0, szz = 0.0;
  for (std::size_t k = 0; k < p; ++k) {
    const Image& im = intensities[k];
    double w = 0.0, wx = 0.0, wy = 0.0;
    for (int y = lo; y < lo + c; ++y)
      for (int x = lo; x < lo + c; ++x) {
        const double v = std::max(im(y, x), 0.0);  // read noise below 0 is no light (as in the loop)
        w += v;
        wx += v * double(x - n / 2);
        wy += v * double(y - n / 2);
      }
    if (!(w > 0.0))
      throw std::invalid_argument("tilt start: plane " + std::to_string(k + 1) +
                                  " holds no light in the detector window; its centroid is undefined");
    const double dz = setup.planes[k] - z_mean;
    szx += dz * (wx / w) * setup.grid.dx;
    szy += dz * (wy / w) * setup.grid.dx;
    szz += dz * dz;
  }
  if (!(szz > 0.0))
    throw std::invalid_argument("tilt start: the planes must lie at two distances at least (a line through "
                                "the centroids needs them)");
  return CentroidTilt{szx / szz, szy / szz};
}

Image tilt_phase(const Grid& grid, const CentroidTilt& t) {
  const int n = grid.n;
  const double k = 2.0 * kPi / grid.wavelength;
  Image ph(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) ph(y, x) = k * grid.dx * (t.x * double(x - n / 2) + t.y * double(y - n / 2));
  return ph;
}

}  // namespace nlcwfs
