// Issue 12: the five-plane study (docs/usage.md, "study fiveplane"): the
// symmetric four planes, then the four plus an extra plane at each distance
// of --extra, through the study runner (same bytes for every --threads, the
// store, export), with its two figures; bad ranges refused before any output.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs::cli_test;

namespace {

// Four small points a configuration short of a second: the paper's planes at
// D/r0 = 4, extra planes at -200, 0 excluded, +200 km (K = 2).
const std::vector<std::string> kFive{"study",    "fiveplane",       "--dr0",        "4",
                                     "--planes=-47e3,47e3,-180e3,180e3", "--screens", "2",
                                     "--extra=-200e3:200e3:2",           "--oversample", "1",
                                     "--max-iter", "5"};

class StudyFiveplane : public CliFixture {
 protected:
  StudyFiveplane() : CliFixture("nlcwfs_test_study_fiveplane") {}
};

TEST_F(StudyFiveplane, FourPlanesFirstThenTheExtraPlaneLastSameBytesForOneAndTwoThreads) {
  ok(kFive + std::vector<std::string>{"--threads", "1", "--out", "t1"});
  ok(kFive + std::vector<std::string>{"--threads", "2", "--out", "t2"});
  for (const char* f : {"study.json", "study.csv", "study_points.csv", "study.png", "study_fiveplane_wfe.png",
                        "study_fiveplane_loops.png"}) {
    ASSERT_TRUE(fs::is_regular_file(path(std::string("t1/") + f))) << f;
    EXPECT_TRUE(bytes(std::string("t1/") + f) == bytes(std::string("t2/") + f)) << f << " differs between T = 1 and 2";
  }
  const nlohmann::json j = nlohmann::json::parse(bytes("t1/study.json"));
  ASSERT_EQ(j["rows"].size(), 3u);
  EXPECT_EQ(j["rows"][0]["planes_m"], nlohmann::json({-47e3, 47e3, -180e3, 180e3}));
  EXPECT_EQ(j["rows"][1]["planes_m"], nlohmann::json({-47e3, 47e3, -180e3, 180e3, -200e3}));
  EXPECT_EQ(j["rows"][2]["planes_m"], nlohmann::json({-47e3, 47e3, -180e3, 180e3, 200e3}));
  EXPECT_EQ(j["rows"][1]["x"], -200e3);
  EXPECT_EQ(j["rows"][2]["x"], 200e3);
  for (const auto& row : j["rows"]) EXPECT_GT(row["metrics"]["rms_wfe_nm"].get<double>(), 0.0) << row["name"];
}

TEST_F(StudyFiveplane, ExportWritesTheFiguresFromTheStore) {
  ok(kFive + std::vector<std::string>{"--out", "st"});
  ok({"study", "export", "--store", "st.sqlite", "--out", "ex"});
  for (const char* f : {"study.json", "study_fiveplane_wfe.png", "study_fiveplane_loops.png"})
    EXPECT_TRUE(bytes(std::string("st/") + f) == bytes(std::string("ex/") + f)) << f;
}

TEST_F(StudyFiveplane, BadExtraRangesAreRefusedBeforeAnyOutput) {
  const std::vector<std::string> base{"study", "fiveplane", "--dr0", "4", "--planes=-47e3,47e3,-180e3,180e3",
                                      "--screens", "1", "--out", "bad"};
  expect_bad(base + std::vector<std::string>{"--extra=-250e3:250e3:11"}, {"--extra", "z = 0 km is the pupil", "allowed"});
  expect_bad(base + std::vector<std::string>{"--extra=47e3:180e3:2"}, {"--extra", "one of the four planes"});
  expect_bad(base + std::vector<std::string>{"--extra=250e3:-250e3:4"}, {"--extra", "A = 250000 > B = -250000", "allowed: A:B:K"});
  expect_bad(base + std::vector<std::string>{"--extra=1e3:2e3:0"}, {"--extra", "K = 0", "K from 1 to 201"});
  expect_bad(base + std::vector<std::string>{"--extra=1e3:2e3"}, {"--extra", "not three fields"});
  EXPECT_FALSE(fs::exists(path("bad.sqlite")));
  EXPECT_FALSE(fs::exists(path("bad")));
}

}  // namespace
