// Tests of `nlcwfs compare` and `nlcwfs reconstruct --engine fixed` (issue 4,
// "Use from the host"): the real binary (NLCWFS_EXE) on a tiny configuration
// (D/r0 = 4, N = 32, oversampling 1, 2 screens, 5 loops; the sweep at N = 64
// with one screen), so the file runs in a few seconds. Checked:
// the --json keys of compare and of the sweep, the files written, exit 2 with
// a message naming the bad value and what is allowed (bad widths, bad engine,
// widths without the fixed engine, widths with --sweep-bits), no output left
// after a refusal, and that the fixed engine writes the same files and keys
// as the double one (plus its own).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_test_util.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace nlcwfs::cli_test;

namespace {

// The N = 32 hardware configuration: the kernel tables of default_dr4. Both
// screens converge within the default 20 loops (seed 2 takes 12 and 13), so
// the engines are compared on converged screens: cut at 5 loops, seed 2 is
// mid-descent, where the escape loops of the two engines part (79 against
// 98 nm at 5 loops).
const std::vector<std::string> kTiny = kN32Dr4 + std::vector<std::string>{"--oversample", "1", "--screens", "2"};

std::set<std::string> keys(const json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

class Compare : public ScratchFolderTest {
 protected:
  Compare() : ScratchFolderTest("nlcwfs_test_compare") {}

  // Runs nlcwfs with args in the scratch folder (stdout.txt, stderr.txt there).
  Result nlcwfs(std::vector<std::string> args, const std::vector<std::string>& more = {}) {
    args.insert(args.end(), more.begin(), more.end());
    return run_nlcwfs(args, dir_, dir_ / "stdout.txt", dir_ / "stderr.txt");
  }
};

TEST_F(Compare, JsonKeysAndFiles) {
  const Result r = nlcwfs({"compare", "--json", "--out", "cmp"}, kTiny);
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* engine : {"double", "fixed"}) {
    ASSERT_TRUE(j.contains(engine)) << engine;
    for (const char* k : {"rms_wfe_nm", "strehl", "iterations"})
      EXPECT_TRUE(j[engine].contains(k) && j[engine][k].is_number()) << engine << "." << k;
  }
  EXPECT_EQ(j["double"]["engine"], "double");
  EXPECT_EQ(j["fixed"]["engine"], "fixed");
  for (const char* k : {"saturations", "detector_saturations"}) EXPECT_TRUE(j[k].is_number_integer()) << k;
  EXPECT_TRUE(j["within_target"].is_boolean());
  EXPECT_TRUE(j["double_converged"]["screens"].is_number_integer());
  EXPECT_EQ(j["n"], 32);
  EXPECT_EQ(j["widths"], json({{"data_bits", 18}, {"coef_bits", 18}, {"cordic_iters", 16}}));
  ASSERT_EQ(j["per_screen"].size(), 2u);
  for (const json& e : j["per_screen"]) {
    EXPECT_TRUE(e["double"]["rms_wfe_nm"].is_number());
    EXPECT_TRUE(e["fixed"]["saturations"].is_number_integer());
    EXPECT_NEAR(e["difference_nm"].get<double>(),
                e["fixed"]["rms_wfe_nm"].get<double>() - e["double"]["rms_wfe_nm"].get<double>(), 1e-9);
  }
  // Same inputs, same bits every run; on these two screens the fixed engine
  // is within the issue-4 margin of the double one and saturates nowhere.
  EXPECT_TRUE(j["within_target"].get<bool>()) << j["difference_nm"];
  EXPECT_EQ(j["saturations"], 0);
  EXPECT_EQ(files_in(dir_ / "cmp"), (std::set<std::string>{"compare.json", "compare.png", "compare_difference.png"}));
  EXPECT_EQ(json::parse(slurp(dir_ / "cmp" / "compare.json")), j);
}

TEST_F(Compare, TablePrinted) {
  const Result r = nlcwfs({"compare", "--out", "cmp"}, kTiny);
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* part : {"residual WFE", "Strehl", "iterations", "saturations", "fixed-double", "target"})
    EXPECT_TRUE(contains(r.out, part)) << part << "\n" << r.out;
}

TEST_F(Compare, BadWidthsAndEngineExit2) {
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases{
      {{"compare", "--data-bits", "17"}, {"data 17", "allowed at n = 32", "18/18/16"}},
      {{"compare", "--cordic-iters", "9"}, {"CORDIC 9", "allowed"}},
      {{"compare", "--data-bits", "12", "--coef-bits", "12"}, {"data 12", "built for n = 64, 128"}},
      {{"compare", "--sweep-bits", "--data-bits", "16"}, {"--data-bits", "--sweep-bits"}},
      {{"compare", "--sweep-bits", "--n", "32"}, {"n = 32", "allowed n:"}},
      {{"reconstruct", "--engine", "quad"}, {"'quad'", "allowed: double, fixed"}},
      {{"reconstruct", "--engine", "fixed", "--n", "48"}, {"n = 48", "allowed n: 32, 64"}},
      {{"reconstruct", "--engine", "fixed", "--coef-bits", "25"}, {"coef 25", "allowed"}},
      {{"reconstruct", "--data-bits", "16"}, {"--data-bits", "--engine fixed"}},
      {{"run", "--engine", "fixed", "--cordic-iters", "99"}, {"CORDIC 99", "allowed"}},
      // The default GS method needs the variant units, built at the default widths only.
      {{"reconstruct", "--engine", "fixed", "--n", "64", "--data-bits", "12", "--coef-bits", "12"},
       {"GS variants", "data 12, coef 12", "--pupil-amplitude off --relax 1"}},
      {{"compare", "--sweep-bits", "--relax", "1.3"}, {"--relax", "--sweep-bits", "plain loop"}},
      {{"compare", "--sweep-bits", "--pupil-amplitude", "on"}, {"--pupil-amplitude", "--sweep-bits"}},
      {{"reconstruct", "--pupil-amplitude", "maybe"}, {"--pupil-amplitude = maybe", "allowed on, off"}},
      {{"reconstruct", "--relax", "2"}, {"--relax = 2", "(0, 2)"}},
      {{"reconstruct", "--relax", "0"}, {"--relax", "> 0"}},
      // The GS variants, the tilt start among them, are built at the default widths only.
      {{"reconstruct", "--engine", "fixed", "--n", "64", "--data-bits", "12", "--coef-bits", "12", "--start", "tilt",
        "--pupil-amplitude", "off", "--relax", "1", "--escape-ratio", "0"},
       {"GS variants", "--start tilt", "--start flat (the plain loop)"}},
      // The kernel's escape compares the metric with a shifted one: q = 2^(-s/2) only.
      {{"reconstruct", "--engine", "fixed", "--escape-ratio", "0.9"}, {"escape ratio = 0.9", "allowed q = 2^(-s/2)"}},
      {{"reconstruct", "--start", "tilted"}, {"--start = tilted", "allowed flat, tilt"}},
      {{"reconstruct", "--escape-ratio", "11"}, {"--escape-ratio = 11", "from 0 to 10"}},
      {{"reconstruct", "--escape-relax", "2"}, {"--escape-relax = 2", "(0, 2)"}},
  };
  for (const Case& c : cases) {
    // kTiny before the case's flags, so that a case's --n overrides its --n 32.
    std::vector<std::string> args{c.args.front()};
    args.insert(args.end(), kTiny.begin(), kTiny.end());
    args.insert(args.end(), c.args.begin() + 1, c.args.end());
    args.insert(args.end(), {"--out", "bad"});
    const Result r = nlcwfs(args, {});
    std::string cmd;
    for (const auto& a : args) cmd += a + " ";
    EXPECT_EQ(r.rc, 2) << cmd << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "nlcwfs: error:")) << cmd << "\n" << r.err;
    for (const auto& s : c.says) EXPECT_TRUE(contains(r.err, s)) << cmd << ": expected '" << s << "' in\n" << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << cmd;
  }
  // No partial folder left by any refusal.
  for (const auto& name : files_in(dir_)) EXPECT_FALSE(contains(name, ".partial-")) << name;
}

TEST_F(Compare, FixedEngineWritesTheSameFiles) {
  const Result d = nlcwfs({"reconstruct", "--json", "--out", "double"}, kTiny);
  ASSERT_EQ(d.rc, 0) << d.err;
  const Result f = nlcwfs({"reconstruct", "--engine", "fixed", "--json", "--out", "fixed"}, kTiny);
  ASSERT_EQ(f.rc, 0) << f.err;
  EXPECT_EQ(files_in(dir_ / "double"), files_in(dir_ / "fixed"));
  const json jd = json::parse(d.out), jf = json::parse(f.out);
  EXPECT_EQ(jd["engine"], "double");
  EXPECT_EQ(jf["engine"], "fixed");
  // Every key of the double engine, plus the fixed engine's own.
  std::set<std::string> extra = keys(jf);
  for (const auto& k : keys(jd)) EXPECT_EQ(extra.erase(k), 1u) << "fixed lacks " << k;
  EXPECT_EQ(extra, (std::set<std::string>{"saturations", "detector_saturations", "cycles", "cycles_model", "widths"}));
  EXPECT_GT(jf["cycles"].get<double>(), 0.0);
  ASSERT_EQ(jf["per_screen"].size(), 2u);
  for (const auto& k : keys(jd["per_screen"][0])) EXPECT_TRUE(jf["per_screen"][0].contains(k)) << k;
  EXPECT_EQ(json::parse(slurp(dir_ / "fixed" / "metrics.json"))["engine"], "fixed");

  // run --engine fixed: the simulation files too.
  const Result r = nlcwfs({"run", "--engine", "fixed", "--out", "run"}, kTiny);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto run_files = files_in(dir_ / "run");
  for (const char* name : {"intensities_s000.fits", "true_phase.fits", "metrics.json", "residual_phase.fits"})
    EXPECT_EQ(run_files.count(name), 1u) << name;
}

TEST_F(Compare, SweepBitsSmall) {
  // Seed 2 converges (13 loops) at D/r0 = 4, N = 64, so the *_converged figures exist.
  const Result r = nlcwfs({"compare", "--sweep-bits", "--dr0", "4", "--oversample", "1", "--screens", "1", "--seed",
                            "2", "--max-iter", "15", "--json", "--out", "sweep"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["configurations"].size(), 1u);
  const json& c = j["configurations"][0];
  EXPECT_EQ(c["n"], 64);  // the design's 32 does not carry the sweep widths
  EXPECT_TRUE(c["double"]["rms_wfe_nm"].is_number());
  std::set<int> data, cordic;
  for (const json& row : c["runs"]) {
    for (const char* k : {"rms_wfe_nm", "strehl", "iterations", "saturations", "difference_nm", "within_target"})
      EXPECT_TRUE(row.contains(k)) << k;
    for (const json& s : row["sweeps"]) {
      if (s == "data") data.insert(row["data_bits"].get<int>());
      if (s == "cordic") cordic.insert(row["cordic_iters"].get<int>());
    }
  }
  EXPECT_TRUE(data.count(12) && data.count(18) && data.count(24));
  EXPECT_TRUE(cordic.count(16) && cordic.size() >= 2);
  EXPECT_EQ(files_in(dir_ / "sweep"),
            (std::set<std::string>{"sweep.json", "sweep_bits.png", "sweep_cordic.png", "sweep_bits_converged.png",
                                   "sweep_cordic_converged.png", "sweep_bits_iterations.png",
                                   "sweep_cordic_iterations.png"}));
}

}  // namespace
