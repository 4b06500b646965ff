// Issue 12: the Z_near x Z_far map study (docs/usage.md, "study zmap").
// It runs through the study runner, so every --threads gives the same bytes;
// the cells with Z_near >= Z_far are not computed and are marked empty; bad
// axes are refused before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs::cli_test;

namespace {

// Axes 20, 40, 80 km and 40, 80, 160 km: three cells with Z_near >= Z_far
// (two of them equal, the boundary), six computed.
const std::vector<std::string> kZmap{"study",   "zmap",        "--dr0",  "4",          "--screens", "2",
                                     "--znear", "20e3:80e3:3", "--zfar", "40e3:160e3:3", "--oversample", "1",
                                     "--max-iter", "5"};

class StudyZmap : public CliFixture {
 protected:
  StudyZmap() : CliFixture("nlcwfs_test_study_zmap") {}
};

TEST_F(StudyZmap, SameBytesForOneAndTwoThreadsAndEmptyCellsNotComputed) {
  ok(kZmap + std::vector<std::string>{"--threads", "1", "--out", "t1"});
  ok(kZmap + std::vector<std::string>{"--threads", "2", "--out", "t2"});
  for (const char* f : {"study.json", "study.csv", "study_points.csv", "study.png", "study_map.csv",
                        "study_zmap_wfe.png", "study_zmap_loops.png"}) {
    ASSERT_TRUE(fs::is_regular_file(path(std::string("t1/") + f))) << f;
    EXPECT_TRUE(bytes(std::string("t1/") + f) == bytes(std::string("t2/") + f)) << f << " differs between T = 1 and 2";
  }
  const nlohmann::json j = nlohmann::json::parse(bytes("t1/study.json"));
  ASSERT_EQ(j["rows"].size(), 6u);
  for (const auto& row : j["rows"]) {
    // The design's loop order, far planes first: +Zf, -Zf, +Zn, -Zn.
    const double zf = row["planes_m"][0].get<double>(), zn = row["planes_m"][2].get<double>();
    EXPECT_EQ(row["planes_m"], nlohmann::json({zf, -zf, zn, -zn})) << row["name"];
    EXPECT_LT(zn, zf) << row["name"];
  }
  const nlohmann::json& z = j["zmap"];
  ASSERT_EQ(z["z_near_m"], nlohmann::json({20e3, 40e3, 80e3}));
  ASSERT_EQ(z["z_far_m"], nlohmann::json({40e3, 80e3, 160e3}));
  int empty = 0;
  for (std::size_t f = 0; f < 3; ++f)
    for (std::size_t n = 0; n < 3; ++n) {
      const bool computed = z["z_near_m"][n].get<double>() < z["z_far_m"][f].get<double>();
      EXPECT_EQ(z["rms_wfe_nm"][f][n].is_null(), !computed) << f << "," << n;
      EXPECT_EQ(z["iterations"][f][n].is_null(), !computed) << f << "," << n;
      if (computed) {
        EXPECT_GT(z["rms_wfe_nm"][f][n].get<double>(), 0.0);
      }
      empty += computed ? 0 : 1;
    }
  EXPECT_EQ(empty, 3);
  // 6 configurations x 2 screens, and the map's CSV marks the other three cells.
  const std::string points = bytes("t1/study_points.csv");
  EXPECT_EQ(std::count(points.begin(), points.end(), '\n'), 1 + 12);
  const std::string map = bytes("t1/study_map.csv");
  EXPECT_EQ(std::count(map.begin(), map.end(), '\n'), 1 + 9);
  std::size_t marked = 0;
  for (std::size_t at = map.find("empty: Z_near >= Z_far"); at != std::string::npos; at = map.find("empty:", at + 1))
    ++marked;
  EXPECT_EQ(marked, 3u);
  EXPECT_TRUE(contains(map, "80000,40000,empty")) << map;
  // The best cell is the computed cell of least sigma.
  double least = 1e300;
  for (const auto& row : j["rows"]) least = std::min(least, row["metrics"]["rms_wfe_nm"].get<double>());
  EXPECT_EQ(z["best"]["rms_wfe_nm"].get<double>(), least);
}

TEST_F(StudyZmap, ExportWritesTheMapsFromTheStore) {
  ok(kZmap + std::vector<std::string>{"--out", "st"});
  ok({"study", "export", "--store", "st.sqlite", "--out", "ex"});
  for (const char* f : {"study.json", "study_map.csv", "study_zmap_wfe.png", "study_zmap_loops.png"})
    EXPECT_TRUE(bytes(std::string("st/") + f) == bytes(std::string("ex/") + f)) << f;
}

// The axes are part of the study's description: a resume with the same ones
// keeps every point and writes the same maps, with other ones is refused.
TEST_F(StudyZmap, ResumeKeepsTheMapAndRefusesOtherAxes) {
  ok(kZmap + std::vector<std::string>{"--out", "st"});
  const std::string map = bytes("st/study_zmap_wfe.png"), json = bytes("st/study.json");
  const Result again = ok(kZmap + std::vector<std::string>{"--out", "st", "--resume"});
  EXPECT_TRUE(contains(again.out, "points: 0 computed, 12 from the store")) << again.out;
  EXPECT_TRUE(bytes("st/study_zmap_wfe.png") == map);
  EXPECT_TRUE(bytes("st/study.json") == json);
  std::vector<std::string> other = kZmap;
  for (std::size_t i = 0; i + 1 < other.size(); ++i)
    if (other[i] == "--zfar") other[i + 1] = "40e3:320e3:4";
  expect_bad(other + std::vector<std::string>{"--out", "st2", "--store", "st.sqlite", "--resume"}, {"'st.sqlite'", "holds another study"});
}

TEST_F(StudyZmap, BadAxesAreRefusedBeforeAnyOutput) {
  const std::vector<std::string> base{"study", "zmap", "--dr0", "4", "--screens", "1", "--out", "bad"};
  expect_bad(base + std::vector<std::string>{"--znear", "80e3:20e3:3"}, {"--znear '80e3:20e3:3'", "A = 80000 > B = 20000", "allowed: A:B:K"});
  expect_bad(base + std::vector<std::string>{"--zfar", "1e3:2e3:0"}, {"--zfar", "K = 0", "K from 1 to 64"});
  expect_bad(base + std::vector<std::string>{"--znear", "-1:2e3:3"}, {"--znear", "A = -1 is not > 0"});
  expect_bad(base + std::vector<std::string>{"--znear", "0:2e3:3"}, {"--znear", "A = 0 is not > 0"});
  expect_bad(base + std::vector<std::string>{"--zfar", "1e3:2e3"}, {"--zfar", "not three fields"});
  expect_bad(base + std::vector<std::string>{"--zfar", "1e3:2e3:1.5"}, {"--zfar", "K = '1.5'"});
  expect_bad(base + std::vector<std::string>{"--znear", "100e3:200e3:2", "--zfar", "10e3:50e3:2"},
             {"every cell has Z_near >= Z_far"});
  EXPECT_FALSE(fs::exists(path("bad.sqlite")));
}

// The map's Z_T mark is the Talbot distance of r0, 2 r0^2/lambda: at D/r0 = 8
// not the design's Z_near (Z_far / 2^(3/2), model/design.hpp).
TEST_F(StudyZmap, TalbotMarkIsTheTalbotDistanceNotTheDesignsNearPlane) {
  ok({"study", "zmap", "--dr0", "8", "--screens", "1", "--znear", "20e3:20e3:1", "--zfar", "40e3:40e3:1",
      "--oversample", "1", "--max-iter", "1", "--out", "m8"});
  const nlohmann::json z = nlohmann::json::parse(bytes("m8/study.json"))["zmap"];
  EXPECT_DOUBLE_EQ(z["talbot_m"].get<double>(), 2 * 0.0625 * 0.0625 / 532e-9);
  EXPECT_DOUBLE_EQ(z["design_m"][0].get<double>(), 0.106 * 0.25 / 532e-9 / std::pow(2.0, 1.5));
}

}  // namespace
