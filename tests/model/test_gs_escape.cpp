// The escape relaxation of the GS loop (GsConfig::escape_ratio and
// escape_relax, model/gs.hpp; docs/results.md "The tilt start and the escape relaxation"): a
// loop runs at escape_relax exactly when the change before it failed to fall
// by the ratio; 0 is off, bit for bit; bad values are refused; the
// fixed-point engine sees it as a variant it does not have; and it frees a
// screen that stagnates without it.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "model/design.hpp"
#include "model/gs.hpp"
#include "model/measurement.hpp"
#include "model/sensor.hpp"
#include "tests/model/gs_test_case.hpp"

namespace nlcwfs {
namespace {

GsResult run(const GsConfig& cfg) {
  const GsCase& c = k1_case();
  return GsReconstructor(c.setup, cfg).run(c.truth.intensities);
}

// The loops k >= 2 whose change before them failed to fall by q.
int escapes_in(const GsResult& r, double q) {
  int n = 0;
  for (std::size_t k = 2; k < r.history.size(); ++k)
    n += r.history[k - 1].change_m > q * r.history[k - 2].change_m;
  return n;
}

// The escape is part of the default method (GsConfig{}.escape_ratio = 0.5);
// `base` is the default method without it.
GsConfig without_escape() {
  GsConfig g;
  g.escape_ratio = 0.0;
  return g;
}

TEST(GsEscape, IsOnByDefaultAndOffInThePlainLoop) {
  EXPECT_EQ(GsConfig{}.escape_ratio, 0.5);
  EXPECT_EQ(GsConfig::plain_loop().escape_ratio, 0.0);
}

TEST(GsEscape, OffIsTheLoopWithoutItBitForBit) {
  GsConfig base = without_escape(), off = without_escape();
  off.escape_relax = 1.7;  // unused when off
  const GsResult a = run(base), b = run(off);
  EXPECT_TRUE((a.field == b.field).all());
  EXPECT_EQ(b.escape_loops, 0);
}

TEST(GsEscape, EscapeAtTheLoopsOwnRelaxationChangesNothingButTheCount) {
  GsConfig base = without_escape(), same = without_escape();
  base.tol = same.tol = 0.0;
  base.max_iter = same.max_iter = 10;
  same.escape_ratio = 0.5;
  same.escape_relax = base.amplitude_relax;
  const GsResult a = run(base), b = run(same);
  EXPECT_TRUE((a.field == b.field).all());
  EXPECT_EQ(b.escape_loops, escapes_in(a, 0.5));
}

TEST(GsEscape, RunsTheEscapeRelaxationExactlyAfterAPlateau) {
  GsConfig esc;
  esc.tol = 0.0;
  esc.max_iter = 10;
  esc.escape_ratio = 0.6;  // fires on this case: its change falls by less than 0.6 somewhere
  const GsResult r = run(esc);
  ASSERT_GT(r.escape_loops, 0);
  EXPECT_EQ(r.escape_loops, escapes_in(r, 0.6));
  GsConfig plain = esc;
  plain.escape_ratio = 0.0;
  EXPECT_FALSE((run(plain).field == r.field).all());
}

// Default configuration, K = 4: seed 5029 from the flat start and seed 6035
// from the tilt start do not converge in 20 loops (docs/results.md, "The
// tilt start and the escape relaxation"); the escape ratio 0.5 converges
// both.
void expect_escape_frees(std::uint64_t seed, GsStart start) {
  const DesignInput in;
  const Design d = design_sensor(in);
  const SensorSetup s = sensor_from_design(d, in);
  const Measurement m = simulate_screen_measurement(s, 4, d.r0, seed);
  GsConfig without = without_escape();
  without.start = start;
  GsConfig with = without;
  with.escape_ratio = 0.5;
  const GsResult a = GsReconstructor(s, without).run(m.intensities);
  const GsResult b = GsReconstructor(s, with).run(m.intensities);
  EXPECT_FALSE(a.converged) << "seed " << seed << ": " << a.iterations << " loops";
  EXPECT_TRUE(b.converged) << "seed " << seed << ": " << b.iterations << " loops";
  EXPECT_GT(b.escape_loops, 0);
}

TEST(GsEscape, FreesAScreenThatStagnatesFromTheFlatStart) { expect_escape_frees(5029, GsStart::flat); }

TEST(GsEscape, FreesAScreenThatStagnatesFromTheTiltStart) { expect_escape_frees(6035, GsStart::centroid_tilt); }

TEST(GsEscape, IsAVariantTheKernelRefuses) {
  GsConfig g = GsConfig::plain_loop();
  g.escape_ratio = 0.9;
  EXPECT_EQ(g.variant_in_use(), "escape_ratio");
}

// validate() throws for g, naming `says`.
void expect_refused(const GsConfig& g, const std::string& says) {
  try {
    g.validate();
    FAIL() << "accepted; expected an error naming '" << says << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(GsEscape, BadValuesAreRefusedByName) {
  for (double q : {-0.1, 10.5}) {
    GsConfig g;
    g.escape_ratio = q;
    expect_refused(g, "escape ratio = " + format_g(q) + ": must be in [0, 10]");
  }
  for (double r : {0.0, 2.0}) {
    GsConfig g;
    g.escape_relax = r;
    expect_refused(g, "escape relaxation = " + format_g(r) + ": must be in (0, 2)");
  }
}

}  // namespace
}  // namespace nlcwfs
