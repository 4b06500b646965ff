// nlcwfs design's plane rules (model/design.hpp): Z_far = max(C D^2/lambda,
// 2 Z_T) and Z_near = Z_far / 2^(3/2) within [Z_T, 4 Z_T], the bounds that set
// them named in the JSON and the text, and the grid sized for Z_far; D/r0 = 8
// keeps the paper's C D^2/lambda.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

using namespace nlcwfs::cli_test;
using nlohmann::json;

namespace {

class DesignFarRule : public CliFixture {
 protected:
  DesignFarRule() : CliFixture("nlcwfs_test_design_far_rule") {}
};

TEST_F(DesignFarRule, Dr0FourTakesTwiceTheTalbotDistance) {
  const json j = json::parse(ok({"design", "--json", "--dr0", "4"}).out);
  const double zt = 2 * 0.125 * 0.125 / 532e-9;  // 58 740.6 m
  EXPECT_DOUBLE_EQ(j["z_near_m"].get<double>(), zt);
  EXPECT_EQ(j["z_near_rule"], "Z_T");  // Z_far / 2^(3/2) = 41.5 km is inside Z_T
  EXPECT_DOUBLE_EQ(j["z_far_m"].get<double>(), 2 * zt);
  EXPECT_EQ(j["z_far_rule"], "2 Z_T");
  EXPECT_DOUBLE_EQ(j["z_far_talbot_m"].get<double>(), 2 * zt);
  EXPECT_DOUBLE_EQ(j["z_far_paper_m"].get<double>(), 0.106 * 0.5 * 0.5 / 532e-9);
  EXPECT_EQ(j["n"], 64);
  EXPECT_EQ(j["detector_px"], 48);
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();
  const Result t = ok({"design", "--dr0", "4"});
  EXPECT_TRUE(contains(t.out, "Z_far  = 2 Z_T")) << t.out;
  EXPECT_TRUE(contains(t.out, "117481.2")) << t.out;
}

TEST_F(DesignFarRule, Dr0EightKeepsThePapersRule) {
  const json j = json::parse(ok({"design", "--json"}).out);
  EXPECT_EQ(j["z_far_rule"], "C D^2/lambda");
  EXPECT_EQ(j["z_far_m"], j["z_far_paper_m"]);
  EXPECT_EQ(j["z_near_rule"], "Z_far/2^(3/2)");
  EXPECT_DOUBLE_EQ(j["z_near_m"].get<double>(), j["z_far_m"].get<double>() / std::pow(2.0, 1.5));
  EXPECT_GT(j["z_far_m"].get<double>(), j["z_far_talbot_m"].get<double>());
  EXPECT_EQ(j["n"], 128);
  EXPECT_EQ(j["detector_px"], 88);
}

}  // namespace
