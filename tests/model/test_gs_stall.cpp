// The stall rule of the GS loop (GsConfig::stall_ratio, model/gs.hpp;
// docs/results.md "The stopping rule"): it ends the loop at the first loop
// whose change exceeds q times the one before, with the same field as the
// loop without the rule cut there; 0 is off; bad values are refused; the
// fixed-point engine sees it as a variant it does not have.
#include <gtest/gtest.h>

#include <cmath>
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
  return GsReconstructor(c.setup, cfg).run(c.truth.intensities);
}

TEST(GsStall, StopsAtTheFirstLoopThatFailsToFallByQ) {
  GsConfig free_run;  // the default method, no tolerance stop
  free_run.tol = 0.0;
  free_run.max_iter = 12;
  const GsResult ref = run(free_run);
  ASSERT_EQ(ref.history.size(), 12u);
  // q just below the third loop's ratio: the rule fires at loop 3 or earlier.
  const double q = ref.history[2].change_m / ref.history[1].change_m * (1.0 - 1e-9);
  ASSERT_GT(q, 0.0);
  ASSERT_LE(q, 10.0);
  int expect = 0;
  for (std::size_t k = 1; k < ref.history.size() && expect == 0; ++k)
    if (ref.history[k].change_m > q * ref.history[k - 1].change_m) expect = int(k) + 1;
  ASSERT_GE(expect, 2);
  ASSERT_LE(expect, 3);

  GsConfig stall = free_run;
  stall.stall_ratio = q;
  const GsResult r = run(stall);
  EXPECT_EQ(r.iterations, expect);
  EXPECT_TRUE(r.stalled);
  EXPECT_FALSE(r.converged);
  GsConfig cut = free_run;
  cut.max_iter = expect;
  const GsResult c = run(cut);
  EXPECT_FALSE(c.stalled);
  EXPECT_TRUE((r.field == c.field).all()) << "the rule only ends the loop; it does not change it";
}

TEST(GsStall, OffByDefaultAndARatioNoLoopExceedsChangesNothing) {
  GsConfig d;
  EXPECT_EQ(d.stall_ratio, 0.0);
  EXPECT_EQ(d.variant_in_use().find("stall"), std::string::npos);
  const GsResult a = run(d);
  EXPECT_TRUE(a.converged);
  EXPECT_FALSE(a.stalled);
  // A ratio no loop exceeds leaves the run as it was.
  GsConfig never = d;
  never.stall_ratio = 10.0;
  const GsResult b = run(never);
  EXPECT_EQ(b.iterations, a.iterations);
  EXPECT_FALSE(b.stalled);
  EXPECT_TRUE((a.field == b.field).all());
}

TEST(GsStall, RejectsBadRatiosAndIsNotInTheKernel) {
  for (double q : {-0.1, 10.5, std::nan("")}) {
    GsConfig g;
    g.stall_ratio = q;
    try {
      g.validate();
      ADD_FAILURE() << "stall ratio " << q << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("stall ratio = "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("must be in [0, 10] (0: off)"), std::string::npos) << e.what();
    }
  }
  // hls::reconstruct_fixed refuses a config whose variant_in_use() is not
  // one of the kernel's (hls/host/host.cpp).
  GsConfig g = GsConfig::plain_loop();
  g.stall_ratio = 1.0;
  EXPECT_EQ(g.variant_in_use(), "stall_ratio");
}

}  // namespace
}  // namespace nlcwfs
