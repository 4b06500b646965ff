// nlcwfs design --optimize (apps/nlcwfs/design_optimize.hpp): the search
// starts at the rule's planes, keeps Z_near < Z_far inside its box, chooses
// the lowest-scoring point it printed, stays within its budget, prints the
// same at 1 and 2 threads, and refuses bad flags. A small sensor (D/r0 = 4 at
// 3 px per r0, no oversampling, one screen) keeps each run to a second or so.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

using namespace nlcwfs::cli_test;
using nlohmann::json;

namespace {

const std::vector<std::string> kSmall{"design",       "--optimize", "--dr0",    "4",     "--px-per-r0", "3",
                                      "--oversample", "1",          "--screens", "1",     "--fft",       "kiss"};

class DesignOptimize : public CliFixture {
 protected:
  DesignOptimize() : CliFixture("nlcwfs_test_design_optimize") {}
};

// The exponent k of z = rule 2^(k/4), and whether it is a whole number.
bool on_lattice(double z, double rule) {
  const double k = 4.0 * std::log2(z / rule);
  return std::fabs(k - std::round(k)) < 1e-9;
}

TEST_F(DesignOptimize, StartsAtTheRuleAndChoosesTheLowestPointTried) {
  const json j = json::parse(ok(kSmall + std::vector<std::string>{"--json"}).out);
  const json& tried = j["tried"];
  ASSERT_GE(tried.size(), 2u) << j.dump(2);
  EXPECT_DOUBLE_EQ(tried[0]["z_near_m"].get<double>(), j["design"]["z_near_m"].get<double>());
  EXPECT_DOUBLE_EQ(tried[0]["z_far_m"].get<double>(), j["design"]["z_far_m"].get<double>());
  EXPECT_EQ(j["rule"], tried[0]);
  EXPECT_LE(tried.size(), std::size_t(j["search"]["max_evaluations"].get<int>()));

  std::size_t lowest = 0;
  for (std::size_t i = 0; i < tried.size(); ++i) {
    const json& t = tried[i];
    const double zn = t["z_near_m"], zf = t["z_far_m"];
    EXPECT_LT(zn, zf) << "point " << i;
    EXPECT_GE(zn, j["search"]["z_near_range_m"][0].get<double>()) << "point " << i;
    EXPECT_LE(zn, j["search"]["z_near_range_m"][1].get<double>()) << "point " << i;
    EXPECT_GE(zf, j["search"]["z_far_range_m"][0].get<double>()) << "point " << i;
    EXPECT_LE(zf, j["search"]["z_far_range_m"][1].get<double>()) << "point " << i;
    EXPECT_TRUE(on_lattice(zn, tried[0]["z_near_m"]) && on_lattice(zf, tried[0]["z_far_m"])) << "point " << i;
    EXPECT_EQ(t["screens"], 1);
    const double w = t["rms_wfe_nm"], wl = tried[lowest]["rms_wfe_nm"];
    const int c = t["converged"], cl = tried[lowest]["converged"];
    if (c > cl || (c == cl && (w < wl || (w == wl && t["iterations"].get<double>() <
                                                          tried[lowest]["iterations"].get<double>()))))
      lowest = i;
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_FALSE(t["z_near_m"] == tried[k]["z_near_m"] && t["z_far_m"] == tried[k]["z_far_m"])
          << "point " << i << " repeats point " << k;
  }
  EXPECT_EQ(j["chosen_index"].get<std::size_t>(), lowest);
  EXPECT_EQ(j["chosen"], tried[lowest]);
  const double rule = tried[0]["rms_wfe_nm"], best = tried[lowest]["rms_wfe_nm"];
  EXPECT_DOUBLE_EQ(j["gain_percent"].get<double>(), 100.0 * (rule - best) / rule);
  EXPECT_DOUBLE_EQ(j["chosen_design"]["z_far_m"].get<double>(), j["chosen"]["z_far_m"].get<double>());
  EXPECT_EQ(j["chosen_design"]["planes_m"][0], j["chosen"]["z_far_m"]);  // the design's loop order, far first
}

TEST_F(DesignOptimize, PrintsEveryPointTriedThenTheChoice) {
  const json j = json::parse(ok(kSmall + std::vector<std::string>{"--json"}).out);
  const Result t = ok(kSmall);
  std::istringstream lines(t.out);
  std::string line;
  std::size_t rows = 0;
  bool bound_first = false;
  while (std::getline(lines, line)) {
    if (rows == 0 && contains(line, "at most 32 points x 1 screens")) bound_first = true;
    if (line.rfind("  rule ", 0) == 0 || line.rfind("  x1.", 0) == 0) ++rows;
  }
  EXPECT_TRUE(bound_first) << t.out;
  EXPECT_EQ(rows, j["tried"].size() + 1) << t.out;  // every point, and the rule again beside the choice
  EXPECT_TRUE(contains(t.out, "chosen against the rule's")) << t.out;
  EXPECT_TRUE(contains(t.out, "gain: mean WFE")) << t.out;
}

TEST_F(DesignOptimize, StopsAtItsBudget) {
  // From the rule's point all four neighbours are inside the box: a budget of
  // 3 evaluates the first two of them.
  const json j = json::parse(ok(kSmall + std::vector<std::string>{"--evaluations", "3", "--json"}).out);
  ASSERT_EQ(j["tried"].size(), 3u) << j.dump(2);
  EXPECT_EQ(j["ended"], "budget spent");
  const double zn = j["tried"][0]["z_near_m"], zf = j["tried"][0]["z_far_m"];
  EXPECT_DOUBLE_EQ(j["tried"][1]["z_near_m"].get<double>(), zn * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(j["tried"][2]["z_near_m"].get<double>(), zn / std::sqrt(2.0));
  EXPECT_EQ(j["tried"][1]["z_far_m"].get<double>(), zf);
  const json one = json::parse(ok(kSmall + std::vector<std::string>{"--evaluations", "1", "--json"}).out);
  ASSERT_EQ(one["tried"].size(), 1u);
  EXPECT_EQ(one["chosen"], one["rule"]);
  EXPECT_EQ(one["gain_percent"], 0.0);
}

TEST_F(DesignOptimize, SameOutputAtOneAndTwoThreads) {
  for (const std::vector<std::string>& more : {std::vector<std::string>{"--json"}, std::vector<std::string>{}}) {
    // Two screens, so the two workers share each point's screens; 12 points, into the finer step
    // (at tol 1 nm; the default method's tilt start spends 9 in the first step, the flat start spent 8).
    const std::vector<std::string> two{"--screens", "2", "--evaluations", "12", "--tol", "1e-9"};
    const Result a = ok(kSmall + more + two + std::vector<std::string>{"--threads", "1"});
    const Result b = ok(kSmall + more + two + std::vector<std::string>{"--threads", "2"});
    EXPECT_TRUE(contains(a.out, more.empty() ? "x1.1892" : "1.189207")) << a.out;  // it reached the finer step
    EXPECT_EQ(a.out, b.out);
  }
}

TEST_F(DesignOptimize, FarBoundSetsTheCrop) {
  const json j = json::parse(ok(kSmall + std::vector<std::string>{"--far-max", "200e3", "--evaluations", "1", "--json"}).out);
  EXPECT_EQ(j["search"]["z_far_range_m"][1], 200e3);
  // The beam at 200 km, D + 2 lambda z / r0 = 0.5 + 1.70 m, on a r0/3 = 0.0417 m pitch: 52.9, so 54 px (even).
  EXPECT_EQ(j["search"]["detector_px"], 54);
}

TEST_F(DesignOptimize, TolReachesEveryPoint) {
  const std::vector<std::string> one{"--evaluations", "1", "--json"};
  const json loose = json::parse(ok(kSmall + one).out);
  const json tight = json::parse(ok(kSmall + one + std::vector<std::string>{"--tol", "1e-10"}).out);
  EXPECT_EQ(loose["search"]["tol_m"], 6e-9);  // the GS loop's default
  EXPECT_EQ(tight["search"]["tol_m"], 1e-10);
  // A tighter stop runs more loops on the same screens.
  EXPECT_GT(tight["rule"]["iterations"].get<double>(), loose["rule"]["iterations"].get<double>());
}

TEST_F(DesignOptimize, RefusesBadFlags) {
  expect_bad(kSmall + std::vector<std::string>{"--screens", "0"}, {"--screens"});
  expect_bad(kSmall + std::vector<std::string>{"--evaluations", "0"}, {"--evaluations"});
  expect_bad(kSmall + std::vector<std::string>{"--threads", "0"}, {"--threads"});
  expect_bad(kSmall + std::vector<std::string>{"--fft", "fast"}, {"--fft", "kiss"});
  expect_bad(kSmall + std::vector<std::string>{"--far-max", "1e3"}, {"--far-max = 1e3", "117481"});
  expect_bad(kSmall + std::vector<std::string>{"--far-max", "1e12"}, {"--far-max = 1e12", "n <= 8192"});
  expect_bad(kSmall + std::vector<std::string>{"--far-max", "-5"}, {"--far-max"});
  expect_bad({"design", "--dr0", "4", "--screens", "2"}, {"--screens", "only with --optimize"});
  expect_bad({"design", "--threads", "2"}, {"--threads", "only with --optimize"});
  expect_bad({"design", "--tol", "1e-9"}, {"--tol", "only with --optimize"});
  expect_bad(kSmall + std::vector<std::string>{"--tol", "-1"}, {"--tol"});
  expect_bad({"design", "--optimize", "--dr0", "0"}, {"--dr0"});
}

}  // namespace
