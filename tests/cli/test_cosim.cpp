// Tests of `nlcwfs cosim`: the real binary on the D/r0 = 4 design (N = 32, a
// fraction of a second per frame). With Verilator in the build: the --json
// keys and values (bit-exact, the cycle numbers of hls/cycles.hpp at N = 32,
// P = 4 with the GS variant units of the default method, and without them
// for the plain-loop opt-out, the loops, the two residuals equal), the same
// bits under stalls, an
// FST waveform written whole and no temporary left, and exit 2 naming the
// value for an N without an RTL model or a bad stall probability. Without
// Verilator: exit 2 saying so.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli_test_util.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace nlcwfs::cli_test;

namespace {

const std::vector<std::string> kSmall = kN32Dr4 + std::vector<std::string>{"--oversample", "1", "--max-iter", "6"};

class Cosim : public ScratchFolderTest {
 protected:
  Cosim() : ScratchFolderTest("nlcwfs_test_cosim") {}
  Result nlcwfs(std::vector<std::string> args) {
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    return run_nlcwfs(args, dir_, dir_ / "stdout.txt", dir_ / "stderr.txt");
  }
};

#ifdef NLCWFS_HAVE_VERILATOR

TEST_F(Cosim, JsonKeysAndTheCycleModel) {
  const Result r = nlcwfs({"cosim", "--json", "--screens", "2"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* k : {"bit_exact", "cycles_per_iteration", "bound_cycles_per_iteration", "cycles_per_frame",
                        "iterations", "rms_wfe_nm", "fixed_rms_wfe_nm", "frame_time_ms_at_250mhz"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["bit_exact"], true) << j["first_difference"];
  EXPECT_EQ(j["n"], 32);
  // The default method runs on the top with the GS variant units: every pass
  // 8 clocks longer, the load 19, and the tilt start's 184 at load
  // (hls/cycles.hpp; docs/architecture.md).
  EXPECT_EQ(j["pupil_amplitude"], true);
  EXPECT_EQ(j["variant_units"], true);
  EXPECT_EQ(j["cycles_per_iteration"], 11630);  // 10 passes of 1155 + 8
  EXPECT_EQ(j["bound_cycles_per_iteration"], 10240.0);
  EXPECT_EQ(j["rms_wfe_nm"], j["fixed_rms_wfe_nm"]);
  ASSERT_EQ(j["per_screen"].size(), 2u);
  for (const json& s : j["per_screen"]) {
    EXPECT_EQ(s["cycles_per_frame"], s["cycles_model_frame"]);
    EXPECT_EQ(s["cycles_load"], 4178 + 19 + 184);
    EXPECT_EQ(s["cycles_unload"], 1025);
    EXPECT_LE(s["iterations"].get<int>(), 6);
  }
}

// The opt-out runs the plain loop on the plain N = 32 top: the cycle numbers
// of the plain kernel, bit-exact against its C model.
TEST_F(Cosim, PlainLoopOptOutRunsThePlainTop) {
  const Result r = nlcwfs({"cosim", "--json", "--pupil-amplitude", "off", "--relax", "1", "--escape-ratio", "0", "--start", "flat"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["bit_exact"], true) << j["first_difference"];
  EXPECT_EQ(j["variant_units"], false);
  EXPECT_EQ(j["cycles_per_iteration"], 11550);  // 10 passes of 1155 (hls/cycles.hpp)
  EXPECT_EQ(j["per_screen"][0]["cycles_load"], 4178);
}

TEST_F(Cosim, StallsKeepTheBits) {
  const Result r = nlcwfs({"cosim", "--json", "--stall-in", "0.5", "--stall-out", "0.5"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["bit_exact"], true) << j["first_difference"];
}

TEST_F(Cosim, TheTraceIsWrittenWhole) {
  // One loop: a waveform of every signal is large and slow to write.
  const Result r = run_nlcwfs(std::vector<std::string>{"cosim", "--json"} + kN32Dr4 +
                                  std::vector<std::string>{"--oversample", "1", "--max-iter", "1", "--trace", "run.fst"},
                              dir_, dir_ / "stdout.txt", dir_ / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["bit_exact"], true);
  ASSERT_TRUE(fs::exists(dir_ / "run.fst"));
  EXPECT_GT(fs::file_size(dir_ / "run.fst"), 1000u);
  for (const auto& name : files_in(dir_)) EXPECT_TRUE(name == "run.fst" || name.rfind("std", 0) == 0) << name;
}

TEST_F(Cosim, RefusesAnNWithoutRtlAndBadStalls) {
  // The design calculator's D/r0 = 4 sensor is N = 64 (model/design.hpp): no top.
  const Result a = run_nlcwfs({"cosim", "--dr0", "4", "--oversample", "1", "--max-iter", "6"}, dir_,
                              dir_ / "stdout.txt", dir_ / "stderr.txt");
  EXPECT_EQ(a.rc, 2);
  EXPECT_TRUE(contains(a.err, "n = 64") && contains(a.err, "32, 128")) << a.err;
  const Result b = nlcwfs({"cosim", "--stall-out", "1.5"});
  EXPECT_EQ(b.rc, 2);
  EXPECT_TRUE(contains(b.err, "--stall-out = 1.5") && contains(b.err, "from 0 to 0.95")) << b.err;
}

TEST_F(Cosim, RefusesWhatTheRtlDoesNotHave) {
  // The escape takes q = 2^(-s/2) only.
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases{
      {{"cosim", "--escape-ratio", "0.9"}, {"cosim: ", "escape ratio = 0.9", "allowed q = 2^(-s/2)"}}};
  for (const auto& [args, says] : cases) {
    const Result r = nlcwfs(args);
    EXPECT_EQ(r.rc, 2) << args[1];
    for (const std::string& s : says) EXPECT_TRUE(contains(r.err, s)) << s << " in\n" << r.err;
  }
}

// The escape relaxation in the RTL (rtl/nlcwfs_frame_ctrl.sv): bit-exact
// against the C model on free-running frames (no tolerance stop), where
// loops escape, and the frames differ from the ones without it.
TEST_F(Cosim, TheEscapeRelaxationIsBitExact) {
  const std::vector<std::string> with{"cosim", "--json", "--screens", "3", "--tol", "0", "--max-iter", "12"};
  std::vector<std::string> without = with;
  without.insert(without.end(), {"--escape-ratio", "0"});
  const Result a = nlcwfs(without), b = nlcwfs(with);
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  const json ja = json::parse(a.out), jb = json::parse(b.out);
  EXPECT_EQ(jb["bit_exact"], true) << jb["first_difference"];
  EXPECT_EQ(jb["cycles_per_frame"], ja["cycles_per_frame"]);  // no clock added
  EXPECT_NE(jb["rms_wfe_nm"], ja["rms_wfe_nm"]);              // the escape ran
}

// The tilt start in the RTL (rtl/nlcwfs_tilt_slope.sv,
// rtl/nlcwfs_tilt_rotator.sv): bit-exact against the C model, the load
// 2 P (log2 N + 18) = 184 cycles longer and the first pass CordicIters / 2
// + 4 = 12 (hls/cycles.hpp), as the cycle model says, and a start that changes
// the frame.
TEST_F(Cosim, TheTiltStartIsBitExactWithItsCycles) {
  const std::vector<std::string> tilt{"cosim", "--json", "--screens", "2"};  // the default start
  const Result a = nlcwfs(tilt), b = nlcwfs({"cosim", "--json", "--screens", "2", "--start", "flat"});
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  const json ja = json::parse(a.out), jb = json::parse(b.out);
  EXPECT_EQ(ja["bit_exact"], true) << ja["first_difference"];
  EXPECT_EQ(ja["start"], "tilt");
  EXPECT_EQ(jb["start"], "flat");
  ASSERT_EQ(ja["per_screen"].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const json& s = ja["per_screen"][k];
    EXPECT_EQ(s["cycles_load"], jb["per_screen"][k]["cycles_load"].get<int>() + 184);
    EXPECT_EQ(s["cycles_per_frame"], s["cycles_model_frame"]);
    EXPECT_EQ(s["cycles_latency"], s["cycles_model_latency"]);
    EXPECT_EQ(s["cycles_per_frame"].get<long>(),
              s["cycles_load"].get<long>() + s["iterations"].get<long>() * 11630 + 12 + 1025);
  }
  EXPECT_NE(ja["rms_wfe_nm"], jb["rms_wfe_nm"]);
}

#else

TEST_F(Cosim, SaysItWasBuiltWithoutVerilator) {
  const Result r = nlcwfs({"cosim"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(contains(r.err, "without Verilator")) << r.err;
}

#endif

}  // namespace
