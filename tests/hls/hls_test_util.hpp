// Shared helpers of the hls tests: sensor cases from the design calculator
// and simulated measurements (model/), tables for a kernel instance.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "hls/gen/table_gen.hpp"
#include "hls/host/load_tables.hpp"
#include "hls/tables.hpp"
#include "model/design.hpp"
#include "model/measurement.hpp"
#include "model/sensor.hpp"

namespace nlcwfs {
namespace hls {
namespace test {

struct Case {
  SensorSetup setup;
  Measurement truth;
  double r0 = 0;
};

// The built-in tables' sensors (hls/gen/nlcwfs_gen_tables.cpp), 4 px per r0,
// symmetric four planes: at D/r0 = 4 the N = 32 hardware configuration these
// tests and the N = 32 RTL tops share (the paper's rule as printed,
// model/design.hpp, paper_rule_design), at any other D/r0 the design's sensor.
inline SensorSetup design_setup(double d_r0, double* r0 = nullptr) {
  DesignInput in;
  in.d_r0 = d_r0;
  const Design d = d_r0 == 4.0 ? paper_rule_design(in) : design_sensor(in);
  if (r0) *r0 = d.r0;
  return sensor_from_design(d, in);
}

inline Case make_case(double d_r0, int oversample, std::uint64_t seed) {
  Case c;
  c.setup = design_setup(d_r0, &c.r0);
  c.truth = simulate_screen_measurement(c.setup, oversample, c.r0, seed);
  return c;
}

template <class P>
std::unique_ptr<Tables<P>> tables_for(const SensorSetup& s) {
  TableSpec spec;
  spec.setup = s;
  spec.coef_bits = P::Wc;
  spec.cordic_iters = P::kCordicIters;
  auto t = std::make_unique<Tables<P>>();
  load_tables(generate_tables(spec), *t);
  return t;
}

}  // namespace test
}  // namespace hls
}  // namespace nlcwfs
