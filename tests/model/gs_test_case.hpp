// The measured case the GS-loop tests run on: the default configuration
// (D/r0 = 8, the design's planes), oversampling 1, screen seed 1. Built once
// per test program.
#pragma once

#include "model/design.hpp"
#include "model/measurement.hpp"
#include "model/sensor.hpp"

namespace nlcwfs {

struct GsCase {
  SensorSetup setup;
  Measurement truth;
};

inline const GsCase& k1_case() {
  static const GsCase c = [] {
    const DesignInput in;
    const Design d = design_sensor(in);
    GsCase k{sensor_from_design(d, in), {}};
    k.truth = simulate_screen_measurement(k.setup, 1, d.r0, 1);
    return k;
  }();
  return c;
}

}  // namespace nlcwfs
