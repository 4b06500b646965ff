// `nlcwfs cosim --lanes L` (issue 11): the real binary on the D/r0 = 4 design
// (N = 32). With Verilator: at L = 4 bit-exact, the keys lanes and
// frame_latency_us, the clocks of hls/cycles.hpp at N = 32, P = 4, L = 4
// (the default method on the top with the GS variant units: pass 395, load
// 1125; the plain loop, --pupil-amplitude off --relax 1 --escape-ratio 0 --start flat, on the plain top:
// pass 387, load 1106; unload 257 on both) and the latency equal to the
// model's;
// an L without a Verilated top (lanes at N = 128), or not a lane count, exits
// 2 naming the value and the allowed ones.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_test_util.hpp"

using nlohmann::json;
using namespace nlcwfs::cli_test;

namespace {

const std::vector<std::string> kSmall = kN32Dr4 + std::vector<std::string>{"--oversample", "1", "--max-iter", "6"};

class CosimLanes : public ScratchFolderTest {
 protected:
  CosimLanes() : ScratchFolderTest("nlcwfs_test_cosim_lanes") {}
  Result nlcwfs(std::vector<std::string> args) {
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    return run_nlcwfs(args, dir_, dir_ / "stdout.txt", dir_ / "stderr.txt");
  }
};

#ifdef NLCWFS_HAVE_VERILATOR

// One 4-lane run, checked against the clocks of its top: a pass of
// `pass` clocks, the load `load`, and `tail` clocks from the last input word
// to the start of the first pass.
void expect_four_lane_clocks(const json& j, int pass, int load, int tail) {
  EXPECT_EQ(j["bit_exact"], true) << j["first_difference"];
  EXPECT_EQ(j["lanes"], 4);
  EXPECT_EQ(j["cycles_per_iteration"], 10 * pass);
  EXPECT_EQ(j["bound_cycles_per_iteration"], 2560.0);
  ASSERT_EQ(j["per_screen"].size(), 1u);
  const json& s = j["per_screen"][0];
  EXPECT_EQ(s["cycles_per_frame"], s["cycles_model_frame"]);
  EXPECT_EQ(s["cycles_load"], load);
  EXPECT_EQ(s["cycles_unload"], 257);
  EXPECT_EQ(s["cycles_latency"], s["cycles_model_latency"]);
  const int loops = s["iterations"].get<int>();
  EXPECT_EQ(s["cycles_latency"], tail + loops * 10 * pass + 257);
  EXPECT_DOUBLE_EQ(j["frame_latency_us"].get<double>(), (tail + loops * 10 * pass + 257) / 250.0);
}

TEST_F(CosimLanes, FourLanesBitExactWithTheirClocksAndLatency) {
  // The default method without its tilt start: the variant units' 8 clocks
  // a pass and 19 at load (the tilt: TheTiltStartIsBitExactAtFourLanes).
  const Result r = nlcwfs({"cosim", "--json", "--lanes", "4", "--start", "flat"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["variant_units"], true);
  expect_four_lane_clocks(j, 256 + 139, 1125, 101);
  // The same screen at one lane: the same phase, so the same residual.
  const Result one = nlcwfs({"cosim", "--json", "--start", "flat"});
  ASSERT_EQ(one.rc, 0) << one.err;
  const json k = json::parse(one.out);
  EXPECT_EQ(k["lanes"], 1);
  EXPECT_EQ(k["rms_wfe_nm"], j["rms_wfe_nm"]);
  EXPECT_EQ(k["iterations"], j["iterations"]);
  // The plain loop runs on the plain 4-lane top.
  const Result plain = nlcwfs({"cosim", "--json", "--lanes", "4", "--pupil-amplitude", "off", "--relax", "1", "--escape-ratio", "0", "--start", "flat"});
  ASSERT_EQ(plain.rc, 0) << plain.err;
  const json p = json::parse(plain.out);
  EXPECT_EQ(p["variant_units"], false);
  expect_four_lane_clocks(p, 256 + 131, 1106, 82);
}

// No build has a top with lanes at N = 128 (NLCWFS_RTL_ALL_LANES adds the
// N = 32 ones), so the default configuration's --lanes 4 is refused in every
// build.
// The tilt start at 4 lanes: a rotator per lane, bit-exact, and its clocks
// (2 P (log2 N + 18) = 184 at load, CordicIters / 2 + 4 = 12 in the first pass).
TEST_F(CosimLanes, TheTiltStartIsBitExactAtFourLanes) {
  const Result r = nlcwfs({"cosim", "--json", "--lanes", "4"});  // the default start
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["bit_exact"], true) << j["first_difference"];
  EXPECT_EQ(j["start"], "tilt");
  const json& s = j["per_screen"][0];
  EXPECT_EQ(s["cycles_load"], 1125 + 184);
  EXPECT_EQ(s["cycles_per_frame"], s["cycles_model_frame"]);
  EXPECT_EQ(s["cycles_per_frame"].get<long>(), 1125 + 184 + s["iterations"].get<long>() * 10 * (256 + 139) + 12 + 257);
}

// The passes overlapped (--overlap): the same screen's bits as back to back
// (so the same residual and loops), a loop of 10 (S + G) clocks with G = d -
// 2 (N - 1) + 2 (L - 1) = 139 - 62 + 6 = 83 at 4 lanes and 77 at one, the
// frame the cycle model's, and the latency from it.
TEST_F(CosimLanes, OverlappedPassesAreBitExactWithTheirClocks) {
  const Result back = nlcwfs({"cosim", "--json", "--lanes", "4"});
  ASSERT_EQ(back.rc, 0) << back.err;
  const json b = json::parse(back.out);
  for (int lanes : {4, 1}) {
    const Result r = nlcwfs({"cosim", "--json", "--lanes", std::to_string(lanes), "--overlap"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["bit_exact"], true) << j["first_difference"];
    EXPECT_EQ(j["overlap"], true);
    EXPECT_EQ(j["lanes"], lanes);
    const int s = 1024 / lanes, g = lanes == 4 ? 83 : 77;
    EXPECT_EQ(j["cycles_per_iteration"], 10 * (s + g));
    const json& p = j["per_screen"][0];
    EXPECT_EQ(p["cycles_per_frame"], p["cycles_model_frame"]);
    EXPECT_EQ(p["cycles_latency"], p["cycles_model_latency"]);
    EXPECT_EQ(j["rms_wfe_nm"], b["rms_wfe_nm"]);
    EXPECT_EQ(j["iterations"], b["iterations"]);
    std::printf("--lanes %d --overlap: %d clocks a loop (back to back at 4 lanes %d), frame latency %.3f us\n", lanes,
                j["cycles_per_iteration"].get<int>(), b["cycles_per_iteration"].get<int>(),
                j["frame_latency_us"].get<double>());
  }
  EXPECT_EQ(b["overlap"], false);
}

TEST_F(CosimLanes, RefusesAnOverlappedTopThatIsNotBuilt) {
  const Result r = nlcwfs({"cosim", "--lanes", "2", "--overlap"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(contains(r.err, "--lanes 2 --overlap") && contains(r.err, "lanes 1, 4")) << r.err;
}

TEST_F(CosimLanes, RefusesALaneCountWithoutATop) {
  const Result a = run_nlcwfs({"cosim", "--lanes", "4"}, dir_, dir_ / "stdout.txt", dir_ / "stderr.txt");
  EXPECT_EQ(a.rc, 2);
  EXPECT_TRUE(contains(a.err, "--lanes 4") && contains(a.err, "n = 128") && contains(a.err, "lanes 1")) << a.err;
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
