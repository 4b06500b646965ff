// Stimulus of the top-level benches: a simulated screen of the design
// calculator's sensor (model/, the same cases as tests/hls), its tables from
// the one generator (hls/gen/) and its 16-bit detector words as the host makes
// them (hls/host/): what both the C model and the RTL receive.
#pragma once

#include <cstdint>
#include <vector>

#include "hls/gen/table_gen.hpp"
#include "hls/host/host_run.hpp"
#include "model/design.hpp"
#include "model/gs.hpp"
#include "model/measurement.hpp"

namespace nlcwfs {
namespace cosim {
namespace test {

struct TopCase {
  hls::TableWords tables;
  std::vector<std::uint16_t> words;
};

// D/r0 = 4 at 4 px per r0 with the paper's rule (model/design.hpp,
// paper_rule_design): N = 32, the size CI cosimulates (the design gives 64).
// pupamp, relax: the GS variants (hls::KernelConfig pupil_amplitude, relax word).
inline TopCase top_case(double d_r0, int oversample, std::uint64_t seed, int max_iter = 20,
                        double tol_m = GsConfig::kDefaultTol, bool pupamp = false, double relax = 1.0) {
  DesignInput in;
  in.d_r0 = d_r0;
  const Design d = paper_rule_design(in);
  const SensorSetup setup = sensor_from_design(d, in);
  const Measurement m = simulate_screen_measurement(setup, oversample, d.r0, seed);
  GsConfig cfg;
  cfg.max_iter = max_iter;
  cfg.tol = tol_m;
  TopCase c;
  c.tables = hls::generate_tables(hls::table_spec(setup, cfg, hls::FixedWidths()));
  c.tables.config.pupil_amplitude = pupamp;
  c.tables.config.relax = hls::KernelConfig::relax_word(relax);
  c.words = hls::to_detector_words(setup, m.intensities, hls::auto_gain(setup, m.intensities), nullptr);
  return c;
}

// The same sensor with the default method's configuration (hls/host:
// host_tables: the tilt start, the pupil-amplitude reset, the relaxed
// replacement, the escape relaxation), for the tops with the GS variant units.
// gain_scale > 1 overdrives the detector (words clipped at full scale by the
// host, hls/host), so that the frame saturates in every pass.
inline TopCase default_method_case(std::uint64_t seed, int max_iter = 20, double tol_m = GsConfig::kDefaultTol,
                                   double gain_scale = 1.0) {
  DesignInput in;
  in.d_r0 = 4.0;
  const Design d = paper_rule_design(in);
  const SensorSetup setup = sensor_from_design(d, in);
  const Measurement m = simulate_screen_measurement(setup, 1, d.r0, seed);
  GsConfig cfg;
  cfg.max_iter = max_iter;
  cfg.tol = tol_m;
  TopCase c;
  c.tables = hls::host_tables(setup, cfg, hls::FixedWidths());
  c.words = hls::to_detector_words(setup, m.intensities, gain_scale * hls::auto_gain(setup, m.intensities), nullptr);
  return c;
}

}  // namespace test
}  // namespace cosim
}  // namespace nlcwfs
