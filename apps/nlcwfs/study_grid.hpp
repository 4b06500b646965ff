// The grid of a study configuration (docs/architecture.md, "The study
// runner"): sized for its own farthest plane, not the study's, as the
// smallest even 2^a 3^b 5^c side that holds the beam and keeps the transfer
// function unaliased (model/design.hpp, next_smooth_size). A reconstruction
// costs about N^2 log N, so a near configuration no longer pays for the far
// one's grid. The grid also holds a given detector crop; a given --n is kept.
#pragma once

#include "apps/nlcwfs/options.hpp"

namespace nlcwfs::app {

SensorOptions with_own_grid(SensorOptions o);

}  // namespace nlcwfs::app
