// Issue 10, "Also": reconstruct --json counts the screens that did not
// converge and those the unwrapping failed (unwrapped residual above the
// wrapped one by more than 2 nm + 10%); and --fft defaults to FFTW when this
// build has it (docs/usage.md, "JSON output", "FFT backend").
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

using namespace nlcwfs::cli_test;
using nlohmann::json;

namespace {

class JsonCounts : public CliFixture {
 protected:
  JsonCounts() : CliFixture("nlcwfs_test_json") {}
};

TEST_F(JsonCounts, NotConvergedAndUnwrapFailuresAreCounted) {
  // One loop cannot converge; strong turbulence (D/r0 = 24 at 2 px per r0) makes the unwrapping fail on some screens.
  const Result r = ok({"reconstruct", "--oversample", "1", "--screens", "4", "--max-iter", "1", "--dr0", "24",
                       "--px-per-r0", "2", "--out", "rec", "--json"});
  const json m = json::parse(r.out);
  ASSERT_TRUE(m.contains("not_converged")) << r.out;
  ASSERT_TRUE(m.contains("unwrap_failures")) << r.out;
  int converged = 0, failed = 0;
  for (const json& s : m["per_screen"]) {
    converged += s["converged"].get<bool>() ? 1 : 0;
    const double u = s["rms_wfe_nm"].get<double>(), w = s["rms_wfe_wrapped_nm"].get<double>();
    failed += u - w > 2.0 + 0.1 * w ? 1 : 0;
  }
  EXPECT_EQ(m["not_converged"].get<int>(), 4 - converged);
  EXPECT_EQ(m["not_converged"].get<int>(), 4) << "one loop does not converge";
  EXPECT_EQ(m["unwrap_failures"].get<int>(), failed);
  EXPECT_GT(failed, 0) << "the strong-turbulence run should hold a failed unwrap";
  std::printf("not_converged %d, unwrap_failures %d of 4\n", m["not_converged"].get<int>(),
              m["unwrap_failures"].get<int>());
  // The counts are of failing screens, not of screens: at D/r0 = 4 with the
  // plain loop in the paper's plane order (the opt-out of the default
  // method), screen 0 (seed 1) converges in 7 loops (its change falls from
  // 7.1 to 5.7 nm, below the default 6 nm; 8 loops at 4 nm, 11 at 1 nm) and
  // screen 1 (seed 2) stagnates, its change never below 6.8 nm in 20 loops;
  // both unwrap.
  const json g = json::parse(ok({"reconstruct", "--oversample", "1", "--screens", "2", "--dr0", "4",
                                 "--pupil-amplitude", "off", "--relax", "1", "--escape-ratio", "0", "--start", "flat",
                                 "--planes=-58740.60150375939,58740.60150375939,-49812.03007518796,49812.03007518796",
                                 "--out", "good", "--json"})
                                 .out);
  EXPECT_EQ(g["not_converged"].get<int>(), 1) << g.dump();
  EXPECT_EQ(g["unwrap_failures"].get<int>(), 0) << g.dump();
  EXPECT_EQ(g["per_screen"][0]["iterations"], 7) << g.dump();
  // The default method converges on both (issue 9; docs/results.md).
  const json d = json::parse(ok({"reconstruct", "--oversample", "1", "--screens", "2", "--dr0", "4", "--out",
                                 "default", "--json"})
                                 .out);
  EXPECT_EQ(d["not_converged"].get<int>(), 0) << d.dump();
  EXPECT_EQ(d["unwrap_failures"].get<int>(), 0) << d.dump();
}

TEST_F(JsonCounts, FftDefaultsToFftwWhenBuilt) {
  const Result probe = run({"simulate", "--oversample", "1", "--fft", "fftw", "--out", "fftw"});
  ok({"simulate", "--oversample", "1", "--fft", "kiss", "--out", "kiss"});
  ok({"simulate", "--oversample", "1", "--out", "default"});
  const std::string want = probe.rc == 0 ? "fftw" : "kiss";  // fftw is refused when not built
  EXPECT_EQ(bytes("default/intensities_s000.fits"), bytes(want + "/intensities_s000.fits"))
      << "the default backend should be " << want;
#ifdef NLCWFS_HAVE_FFTW
  EXPECT_EQ(probe.rc, 0) << probe.err;
#endif
}

}  // namespace
