#include "apps/nlcwfs/study_grid.hpp"

#include <algorithm>
#include <cmath>

#include "apps/nlcwfs/strict_number.hpp"
#include "model/design.hpp"
#include "model/sensor.hpp"

namespace nlcwfs::app {

SensorOptions with_own_grid(SensorOptions o) {
  if (o.n != 0) return o;
  const Design d = o.design();
  DesignInput in;
  in.diameter = o.diameter;
  in.wavelength = o.wavelength;
  in.d_r0 = o.d_r0;
  in.px_per_r0 = o.px_per_r0;
  const std::vector<double> z = o.planes.empty() ? d.planes() : parse_number_list("planes", o.planes);
  double far = 0;
  for (double v : z) far = std::max(far, std::fabs(v));
  const double pupil_px = std::ceil(o.diameter / d.dx);
  const double need = std::max({grid_minimum(d, in, far), pupil_px + 2, double(o.detector_px)});
  // Past the largest grid the setup refuses it with its own message (n = 0 lets it).
  if (need <= double(kMaxGrid)) o.n = next_smooth_size(int(need));  // 8192 is smooth: never above it
  return o;
}

}  // namespace nlcwfs::app
