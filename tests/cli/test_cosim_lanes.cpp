// `nlcwfs cosim --lanes L` (issue 11): the real binary on the D/r0 = 4 design
// (N = 32). With Verilator: at L = 4 bit-exact, the keys lanes and
// frame_latency_us, the clocks of hls/cycles.hpp at N = 32, P = 4, L = 4
// (pass 387, load 1106, unload 257) and the latency equal to the model's;
// an L without a Verilated top, or not a lane count, exits 2 naming the value
// and the allowed ones.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_test_util.hpp"

using nlohmann::json;
using namespace nlcwfs::cli_test;

namespace {

const std::vector<std::string> kSmall{"--dr0", "4", "--oversample", "1", "--max-iter", "6"};

class CosimLanes : public ScratchFolderTest {
 protected:
  CosimLanes() : ScratchFolderTest("nlcwfs_test_cosim_lanes") {}
  Result nlcwfs(std::vector<std::string> args) {
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    return run_nlcwfs(args, dir_, dir_ / "stdout.txt", dir_ / "stderr.txt");
  }
};

#ifdef NLCWFS_HAVE_VERILATOR

TEST_F(CosimLanes, FourLanesBitExactWithTheirClocksAndLatency) {
  const Result r = nlcwfs({"cosim", "--json", "--lanes", "4"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["bit_exact"], true) << j["first_difference"];
  EXPECT_EQ(j["lanes"], 4);
  EXPECT_EQ(j["cycles_per_iteration"], 3870);  // 10 passes of 256 + 131
  EXPECT_EQ(j["bound_cycles_per_iteration"], 2560.0);
  ASSERT_EQ(j["per_screen"].size(), 1u);
  const json& s = j["per_screen"][0];
  EXPECT_EQ(s["cycles_per_frame"], s["cycles_model_frame"]);
  EXPECT_EQ(s["cycles_load"], 1106);
  EXPECT_EQ(s["cycles_unload"], 257);
  EXPECT_EQ(s["cycles_latency"], s["cycles_model_latency"]);
  const int loops = s["iterations"].get<int>();
  EXPECT_EQ(s["cycles_latency"], 82 + loops * 3870 + 257);
  EXPECT_DOUBLE_EQ(j["frame_latency_us"].get<double>(), (82 + loops * 3870 + 257) / 250.0);
  // The same screen at one lane: the same phase, so the same residual.
  const Result one = nlcwfs({"cosim", "--json"});
  ASSERT_EQ(one.rc, 0) << one.err;
  const json k = json::parse(one.out);
  EXPECT_EQ(k["lanes"], 1);
  EXPECT_EQ(k["rms_wfe_nm"], j["rms_wfe_nm"]);
  EXPECT_EQ(k["iterations"], j["iterations"]);
}

TEST_F(CosimLanes, RefusesALaneCountWithoutATop) {
  const Result a = nlcwfs({"cosim", "--lanes", "8"});
  EXPECT_EQ(a.rc, 2);
  EXPECT_TRUE(contains(a.err, "--lanes 8") && contains(a.err, "1, 4")) << a.err;
  const Result b = nlcwfs({"cosim", "--lanes", "3"});
  EXPECT_EQ(b.rc, 2);
  EXPECT_TRUE(contains(b.err, "3") && contains(b.err, "1, 2, 4, 8 or 16")) << b.err;
}

#else

TEST_F(CosimLanes, RefusedWithoutVerilator) {
  const Result r = nlcwfs({"cosim", "--lanes", "4"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(contains(r.err, "Verilator")) << r.err;
}

#endif

}  // namespace
