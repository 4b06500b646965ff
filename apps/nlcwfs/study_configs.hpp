// The configurations of a study (docs/architecture.md, "The study runner"):
// each a name, its planes, the study's abscissa and the sensor options it
// runs with. Built in full before any work, in a fixed order (placement's
// random sets from their own seeded generator), so a configuration's index
// names the same configuration in every run, threaded or resumed.
#pragma once

#include <string>
#include <vector>

#include "apps/nlcwfs/options.hpp"

namespace nlcwfs::app {

struct StudyConfig {
  std::string name;
  std::vector<double> planes;  // m, loop order
  double x = 0;                // the study's abscissa (plane count, px per r0, trial)
  SensorOptions options;       // what its screens are simulated and reconstructed with
  int near_index = -1, far_index = -1;  // zmap: the cell of the map (Z_near, Z_far), else -1
};

// The axes of a zmap study: the flags' ranges, or the default (distance_range.hpp).
struct ZmapAxes {
  std::vector<double> z_near, z_far;  // m, ascending
};
ZmapAxes zmap_axes(const SensorOptions& base, const std::string& znear, const std::string& zfar);

// planes: 3, 4 and 5 plane sets from Z_near and Z_far.
std::vector<StudyConfig> plane_set_configs(const SensorOptions& base);
// placement: the symmetric set, then `trials` random four-plane sets.
std::vector<StudyConfig> placement_configs(const SensorOptions& base, int trials);
// sampling: one configuration per px-per-r0 value of the list.
std::vector<StudyConfig> sampling_configs(const SensorOptions& base, const std::string& list);

// zmap: the symmetric four planes in the design's loop order (+Zf, -Zf,
// +Zn, -Zn, symmetric_planes in model/design.hpp) at every cell of the axes
// with Z_near < Z_far, Z_near fastest.
std::vector<StudyConfig> zmap_configs(const SensorOptions& base, const ZmapAxes& axes);

// fiveplane: the symmetric four (-Zn, +Zn, -Zf, +Zf) first, then the four
// with a fifth plane at each z of `extra` ("A:B:K", distance_range.hpp; default
// kFiveplaneExtra) last in loop order, all on one detector (the crop for the
// farthest of Z_far and |z|). An extra plane at 0 (the pupil) or at one of
// the four is refused.
std::vector<StudyConfig> fiveplane_configs(const SensorOptions& base, const std::string& extra);
inline constexpr const char* kFiveplaneExtra = "-250e3:250e3:10";

// z as the --planes flag takes it, every digit kept.
std::string plane_list(const std::vector<double>& z);

}  // namespace nlcwfs::app
