// The opt-in variants of the GS loop (model/gs.hpp, GsConfig; issue 9,
// docs/results.md "GS loop variants"): the defaults are the plain loop bit
// for bit, every variant is deterministic, changes the loop and (but one,
// see below) reaches the truth where the model matches (oversampling 1), and
// bad values are refused with a message
// naming the value and what is allowed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>

#include "model/design.hpp"
#include "model/evaluate.hpp"
#include "model/gs.hpp"
#include "model/measurement.hpp"
#include "model/sensor.hpp"
#include "tests/model/gs_test_case.hpp"

namespace nlcwfs {
namespace {

GsResult run(const GsConfig& cfg) {
  const GsCase& c = k1_case();
  return GsReconstructor(c.setup, cfg).run(c.truth.intensities, nullptr, &c.truth.true_phase);
}

TEST(GsVariants, ExplicitDefaultsAreThePlainLoopBitForBit) {
  GsConfig plain = GsConfig::plain_loop();
  plain.max_iter = 5;
  GsConfig explicit_defaults = plain;
  explicit_defaults.order = {0, 1, 2, 3};
  explicit_defaults.amplitude_relax = 1.0;
  explicit_defaults.momentum = 0.0;
  explicit_defaults.change_of_gs_step = true;  // the same test when nothing moves the estimate
  const GsResult a = run(plain), b = run(explicit_defaults);
  EXPECT_TRUE((a.field == b.field).all());
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) EXPECT_EQ(a.history[i].change_m, b.history[i].change_m);
}

TEST(GsVariants, RunIsIterateRepeated) {
  // One loop of run() from the flat start is one iterate() on that start.
  const GsCase& c = k1_case();
  GsConfig one;
  one.max_iter = 1;
  one.start = GsStart::flat;
  const GsReconstructor gs(c.setup, one);
  const GsResult r = gs.run(c.truth.intensities);
  std::vector<Image> amplitudes;
  for (const Image& im : c.truth.intensities) amplitudes.push_back(im.max(0.0).sqrt());
  const double a0 = gs.start_amplitude(amplitudes);
  Field u = gs.pupil().select(Field::Constant(c.setup.grid.n, c.setup.grid.n, cplx(a0, 0.0)), cplx(0.0, 0.0));
  gs.iterate(u, amplitudes);
  EXPECT_TRUE((u == r.field).all());
}

struct Variant {
  const char* name;
  std::function<void(GsConfig&)> set;
  // Whole-grid replacement asserts amplitude 0 outside the detector window,
  // where the true field has light (the detector does not see it): its fixed
  // point is not the truth (11 nm on this screen), so it is not held to 2 nm.
  bool reaches_truth = true;
};

const Variant kVariants[] = {
    {"order 3210", [](GsConfig& g) { g.order = {3, 2, 1, 0}; }},
    {"whole grid", [](GsConfig& g) { g.replace_whole_grid = true; }, false},
    {"pupil amplitude", [](GsConfig& g) { g.pupil_amplitude = true; }},
    {"relax 1.5", [](GsConfig& g) { g.amplitude_relax = 1.5; }},
    {"momentum 0.5", [](GsConfig& g) { g.momentum = 0.5; }},
    {"momentum 0.5, GS step", [](GsConfig& g) { g.momentum = 0.5; g.change_of_gs_step = true; }},
    {"adaptive momentum 3", [](GsConfig& g) { g.momentum_adaptive_max = 3.0; }},
    {"heavy ball 0.5", [](GsConfig& g) { g.heavy_ball = 0.5; }},
};

TEST(GsVariants, EachIsDeterministicChangesTheLoopAndReachesTheTruthAtK1) {
  GsConfig plain = GsConfig::plain_loop();
  plain.max_iter = 40;
  // 1 nm, tighter than the default stop (4 nm): "reaches the truth" is then
  // the variant's fixed point, not where the tolerance cut the loop (at 4 nm
  // heavy ball stops at 2.4 nm).
  plain.tol = 1e-9;
  const GsResult base = run(plain);
  for (const Variant& v : kVariants) {
    GsConfig cfg = plain;
    v.set(cfg);
    const GsResult a = run(cfg), b = run(cfg);
    const Score s = score_reconstruction(k1_case().setup, a, k1_case().truth);
    std::printf("%-22s %2d loops, converged %d, residual %.3f nm (wrapped %.3f nm)\n", v.name, a.iterations,
                int(a.converged), s.rms_wfe_nm, s.rms_wfe_wrapped_nm);
    EXPECT_TRUE((a.field == b.field).all()) << v.name << ": same input, different bits";
    EXPECT_FALSE((a.field == base.field).all()) << v.name << ": no effect on the loop";
    if (v.reaches_truth) {
      EXPECT_LT(s.rms_wfe_wrapped_nm, 2.0) << v.name;
    }
  }
}

// Expects std::invalid_argument whose message holds `what`.
void expect_refused(const std::function<void(GsConfig&)>& set, const std::string& what) {
  GsConfig cfg;
  set(cfg);
  try {
    GsReconstructor(k1_case().setup, cfg);
    ADD_FAILURE() << "accepted: " << what;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(GsVariants, RejectsBadValuesNamingThemAndTheRange) {
  expect_refused([](GsConfig& g) { g.amplitude_relax = 0.0; }, "amplitude relaxation = 0: must be in (0, 2)");
  expect_refused([](GsConfig& g) { g.amplitude_relax = 2.0; }, "amplitude relaxation = 2: must be in (0, 2)");
  expect_refused([](GsConfig& g) { g.amplitude_relax = std::nan(""); }, "must be in (0, 2)");
  expect_refused([](GsConfig& g) { g.momentum = -1.0; }, "momentum = -1: must be in (-1, 2)");
  expect_refused([](GsConfig& g) { g.momentum = 2.5; }, "momentum = 2.5: must be in (-1, 2)");
  expect_refused([](GsConfig& g) { g.momentum_adaptive_max = -0.5; }, "adaptive momentum max = -0.5: must be in [0, 10]");
  expect_refused([](GsConfig& g) { g.momentum_adaptive_max = 11.0; }, "adaptive momentum max = 11: must be in [0, 10]");
  expect_refused([](GsConfig& g) { g.heavy_ball = 1.0; }, "heavy ball = 1: must be in (-1, 1)");
  expect_refused([](GsConfig& g) { g.order = {0, 1, 2}; }, "order has 3 planes, the setup has 4");
  expect_refused([](GsConfig& g) { g.order = {0, 1, 1, 3}; }, "plane index 1 is out of 0..3 or repeated");
  expect_refused([](GsConfig& g) { g.order = {0, 1, 2, 4}; }, "plane index 4 is out of 0..3 or repeated");
  expect_refused([](GsConfig& g) { g.order = {0, 1, 2, -1}; }, "plane index -1 is out of 0..3 or repeated");
}

}  // namespace
}  // namespace nlcwfs
