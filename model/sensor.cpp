#include "model/sensor.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/pupil.hpp"

namespace nlcwfs {

void SensorSetup::validate() const {
  grid.validate();
  auto fail = [](const std::string& m) { throw std::invalid_argument(m); };
  if (!(diameter > 0.0) || !std::isfinite(diameter)) {
    std::ostringstream s;
    s << "diameter = " << diameter << " m: must be a finite number > 0";
    fail(s.str());
  }
  if (diameter > grid.extent()) {
    std::ostringstream s;
    s << "diameter = " << diameter << " m does not fit the grid of " << grid.n << " x " << grid.dx
      << " m = " << grid.extent() << " m; allowed: diameter <= n dx";
    fail(s.str());
  }
  if (planes.empty()) fail("planes: at least one measurement plane is needed");
  if (planes.size() > static_cast<std::size_t>(kMaxPlanes))
    fail("planes: " + std::to_string(planes.size()) + " measurement planes; allowed: 1 to " +
         std::to_string(kMaxPlanes));
  for (std::size_t i = 0; i < planes.size(); ++i) {
    std::ostringstream s;
    if (!std::isfinite(planes[i])) {
      s << "plane " << i + 1 << " z = " << planes[i] << " m: must be finite";
      fail(s.str());
    }
    if (planes[i] == 0.0) {
      s << "plane " << i + 1 << " z = 0 m: a plane at the pupil carries no phase information; allowed: z != 0";
      fail(s.str());
    }
    for (std::size_t j = 0; j < i; ++j)
      if (planes[j] == planes[i]) {
        s << "planes " << j + 1 << " and " << i + 1 << " are both at z = " << planes[i]
          << " m: distances must be distinct";
        fail(s.str());
      }
  }
  if (detector_px < 0 || detector_px % 2 != 0 || detector_px > grid.n) {
    std::ostringstream s;
    s << "detector size = " << detector_px << " px: must be 0 (whole grid) or even and <= n = " << grid.n;
    fail(s.str());
  }
  if (!(photons > 0.0) || !std::isfinite(photons)) {
    std::ostringstream s;
    s << "photons = " << photons << ": must be a finite number > 0";
    fail(s.str());
  }
}

Mask SensorSetup::detector_window() const {
  const int n = grid.n, c = crop(), lo = n / 2 - c / 2;
  Mask w = Mask::Constant(n, n, false);
  w.block(lo, lo, c, c).setConstant(true);
  return w;
}

Field pupil_field(const SensorSetup& setup, const Image& phase) {
  const int n = setup.grid.n;
  if (phase.rows() != n || phase.cols() != n)
    throw std::invalid_argument("pupil phase is " + std::to_string(phase.rows()) + " x " +
                                std::to_string(phase.cols()) + ", the grid is " + std::to_string(n) + " x " +
                                std::to_string(n));
  const Mask pupil = circular_mask(setup.grid, setup.diameter);
  const double a = setup.pupil_amplitude();
  Field u = Field::Zero(n, n);
  for (Eigen::Index i = 0; i < u.size(); ++i)
    if (pupil(i)) u(i) = std::polar(a, phase(i));
  return u;
}

double SensorSetup::pupil_amplitude() const {
  const long pixels = count(circular_mask(grid, diameter));
  return std::sqrt(photons / (double(pixels) * double(planes.size())));
}

SensorSetup sensor_from_design(const Design& d, const DesignInput& in) {
  SensorSetup s;
  s.grid = Grid{d.n, d.dx, in.wavelength};
  s.diameter = in.diameter;
  s.planes = d.planes();
  s.detector_px = d.detector_px;
  return s;
}

}  // namespace nlcwfs
