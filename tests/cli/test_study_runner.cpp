// Issue 12: the study runner (docs/architecture.md, "The study runner").
// Every --threads gives the same bytes; a study killed mid-way and re-run
// with --resume ends with the bytes of an uninterrupted run; the store is
// one study's, refuses another study's flags and is exported as it is.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs::cli_test;

namespace {

const char* const kStudyFiles[] = {"study.json", "study.csv", "study_points.csv", "study.png"};

// A placement study of 60 small points (about 1.5 s on one core).
const std::vector<std::string> kPlacement{"study",        "placement", "--dr0",       "4", "--screens", "2",
                                          "--trials",     "29",        "--oversample", "1", "--max-iter", "5"};
constexpr int kPlacementPoints = 60;

class StudyRunner : public CliFixture {
 protected:
  StudyRunner() : CliFixture("nlcwfs_test_study") {}

  void expect_same_study_files(const std::string& a, const std::string& b) {
    for (const char* f : kStudyFiles) {
      ASSERT_TRUE(fs::is_regular_file(path(a + "/" + f))) << a << "/" << f;
      EXPECT_TRUE(bytes(a + "/" + f) == bytes(b + "/" + f)) << f << " differs between " << a << " and " << b;
    }
  }

  // "points: K computed, M from the store ...": M, or -1 when absent.
  static int points_from_store(const std::string& out) {
    std::smatch m;
    return std::regex_search(out, m, std::regex("points: (\\d+) computed, (\\d+) from the store")) ? std::stoi(m[2])
                                                                                                    : -1;
  }

  // The lines of a text without those naming `key` (timings).
  static std::string without_lines_naming(const std::string& text, const std::string& key) {
    std::string out, line;
    std::istringstream in(text);
    while (std::getline(in, line))
      if (!contains(line, key)) out += line + "\n";
    return out;
  }
};

TEST_F(StudyRunner, SameBytesForOneAndTwoThreads) {
  const std::vector<std::string> study{"study", "planes", "--oversample", "1", "--max-iter", "5", "--screens", "3"};
  ok(study + std::vector<std::string>{"--threads", "1", "--out", "t1"});
  ok(study + std::vector<std::string>{"--threads", "2", "--out", "t2"});
  expect_same_study_files("t1", "t2");
  EXPECT_FALSE(contains(bytes("t1/study.json"), "time_s")) << "timings would differ between runs";
  EXPECT_TRUE(contains(bytes("t1/study.json"), "rms_wfe_nm"));
}

TEST_F(StudyRunner, SimulateAndRunGiveTheSameFilesForOneAndTwoThreads) {
  for (const char* t : {"1", "2"}) {
    ok({"simulate", "--screens", "3", "--oversample", "1", "--threads", t, "--out", std::string("sim") + t});
    ok({"run", "--screens", "3", "--oversample", "1", "--max-iter", "5", "--threads", t, "--out",
        std::string("run") + t});
  }
  for (const std::string dir : {"sim", "run"}) {
    const std::set<std::string> names = files_in(path(dir + "1"));
    ASSERT_EQ(names, files_in(path(dir + "2")));
    ASSERT_GT(names.size(), 3u);
    for (const std::string& f : names) {
      const std::string a = bytes(dir + "1/" + f), b = bytes(dir + "2/" + f);
      if (f == "metrics.json")  // same but for the GS times
        EXPECT_EQ(without_lines_naming(a, "time_s"), without_lines_naming(b, "time_s"));
      else
        EXPECT_TRUE(a == b) << dir << ": " << f << " differs between --threads 1 and 2";
    }
  }
}

// SIGKILL (nothing cleaned) and SIGINT (the partial folder removed, exit 130):
// the store keeps the finished points, export refuses the unfinished store,
// and --resume computes only the others and writes the uninterrupted bytes.
TEST_F(StudyRunner, KilledStudyResumesToTheSameBytes) {
  const auto t0 = std::chrono::steady_clock::now();
  const Result whole = ok(kPlacement + std::vector<std::string>{"--threads", "2", "--out", "whole"});
  ASSERT_EQ(points_from_store(whole.out), 0) << whole.out;
  const double full_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int sig : {SIGKILL, SIGINT}) {
    SCOPED_TRACE(sig == SIGKILL ? "SIGKILL" : "SIGINT");
    double delay = 0.4 * full_s;
    bool midway = false;
    for (int attempt = 0; attempt < 8 && !midway; ++attempt) {
      fs::remove_all(path("cut"));
      fs::remove(path("cut.sqlite"));
      const Started s = start(kPlacement + std::vector<std::string>{"--threads", "2", "--out", "cut"}, "cut");
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      ::kill(s.pid, sig);
      const int rc = wait_for(s);
      if (rc == 0) {  // finished before the signal: cut earlier
        delay *= 0.5;
        continue;
      }
      EXPECT_EQ(rc, sig == SIGKILL ? -SIGKILL : 128 + SIGINT);
      if (sig == SIGINT) {
        EXPECT_FALSE(fs::exists(path("cut"))) << "the partial folder must be removed";
      }
      const Result ex = run({"study", "export", "--store", "cut.sqlite", "--out", "cut-export"});
      if (ex.rc == 0) {  // every point was stored before the kill: cut earlier
        delay *= 0.5;
        continue;
      }
      EXPECT_EQ(ex.rc, 2) << ex.err;
      const Result resumed = ok(kPlacement + std::vector<std::string>{"--threads", "1", "--out", "cut", "--resume"});
      const int kept = points_from_store(resumed.out);
      if (kept == 0) {  // killed before the first point (perhaps before the store was made): cut later
        delay *= 2.0;
        continue;
      }
      midway = true;
      EXPECT_TRUE(contains(ex.err, "unfinished")) << ex.err;
      EXPECT_GT(kept, 0) << resumed.out;
      EXPECT_LT(kept, kPlacementPoints) << resumed.out;
      expect_same_study_files("whole", "cut");
    }
    EXPECT_TRUE(midway) << "no attempt stopped the study between its first and last point";
  }
}

TEST_F(StudyRunner, ExportWritesTheStudyFilesFromTheStore) {
  ok({"study", "planes", "--oversample", "1", "--max-iter", "3", "--screens", "2", "--out", "st"});
  ASSERT_TRUE(fs::is_regular_file(path("st.sqlite"))) << "the default store sits next to --out";
  ok({"study", "export", "--store", "st.sqlite", "--out", "ex"});
  expect_same_study_files("st", "ex");
  expect_bad({"study", "export", "--store", "st.sqlite", "--dr0", "3", "--out", "ex2"}, {"--dr0", "allowed: --store"});
  expect_bad({"study", "export", "--out", "ex2"}, {"needs --store"});
  expect_bad({"study", "export", "--store", "none.sqlite", "--out", "ex2"}, {"'none.sqlite'", "no such file"});
}

TEST_F(StudyRunner, ResumeRefusesAnotherStudysFlags) {
  const std::vector<std::string> study{"study", "planes", "--oversample", "1", "--max-iter", "3", "--out", "st"};
  ok(study + std::vector<std::string>{"--screens", "2"});
  const std::string before = bytes("st.sqlite");
  expect_bad(study + std::vector<std::string>{"--screens", "3", "--resume"}, {"'st.sqlite'", "screens: stored 2, this run 3"});
  expect_bad(study + std::vector<std::string>{"--screens", "2", "--dr0", "5", "--resume"}, {"input dr0"});
  EXPECT_TRUE(bytes("st.sqlite") == before) << "a refused resume leaves the store as it was";
  const Result again = ok(study + std::vector<std::string>{"--screens", "2", "--resume"});
  EXPECT_EQ(points_from_store(again.out), 10) << again.out;
}

// The first study is still running when the second is refused (checked, so
// a first study that ended first cannot pass for a lock that held).
TEST_F(StudyRunner, OneStudyPerStore) {
  const std::vector<std::string> longer{"study", "placement", "--dr0", "4", "--screens", "4", "--trials", "299",
                                        "--oversample", "1", "--max-iter", "5", "--threads", "1"};
  const Started first = start(longer + std::vector<std::string>{"--store", "shared.sqlite", "--out", "a"}, "a");
  ASSERT_TRUE(wait_until([&] { return fs::exists(path("shared.sqlite")); }, 30.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // past opening the store
  const Result second = run(kPlacement + std::vector<std::string>{"--store", "shared.sqlite", "--out", "b"});
  siginfo_t info{};
  const bool first_running = ::waitid(P_PID, id_t(first.pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
  ::kill(first.pid, SIGTERM);
  const int rc = wait_for(first);
  ASSERT_TRUE(first_running) << "the first study (exit " << rc << ") ended before the second was refused: lengthen it";
  EXPECT_EQ(rc, 128 + SIGTERM);
  EXPECT_EQ(second.rc, 1) << second.err;
  EXPECT_TRUE(contains(second.err, "'shared.sqlite' is in use by another study")) << second.err;
  EXPECT_FALSE(fs::exists(path("b")));
}

// Each set on its own even 2^a 3^b 5^c grid, and the widest set's numbers
// (screen, crop, noise) are those of a run with --n at its grid for all
// (docs/architecture.md, "The study runner").
TEST_F(StudyRunner, PlacementSetsRunOnTheirOwnSmoothGrids) {
  const std::vector<std::string> study{"study", "placement", "--dr0", "4", "--screens", "2", "--trials", "5",
                                       "--oversample", "1", "--max-iter", "5", "--json"};
  const Result own = ok(study + std::vector<std::string>{"--out", "own"});
  const nlohmann::json rows = nlohmann::json::parse(own.out)["rows"];
  std::set<int> sizes;
  std::size_t widest = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    int n = rows[i]["metrics"]["n"];
    sizes.insert(n);
    if (n > rows[widest]["metrics"]["n"].get<int>()) widest = i;
    EXPECT_EQ(n % 2, 0) << n;
    for (int f : {2, 3, 5})
      while (n % f == 0) n /= f;
    EXPECT_EQ(n, 1) << rows[i]["metrics"]["n"] << " is not 2^a 3^b 5^c";
  }
  EXPECT_GT(sizes.size(), 1u) << "the sets' farthest planes differ, so should their grids";
  const std::string w = std::to_string(rows[widest]["metrics"]["n"].get<int>());
  const Result fixed = ok(study + std::vector<std::string>{"--n", w, "--out", "fixed"});
  const nlohmann::json same = nlohmann::json::parse(fixed.out)["rows"][widest];
  EXPECT_EQ(same["metrics"], rows[widest]["metrics"]) << "set " << widest << " at n = " << w;
}

TEST_F(StudyRunner, ThreadsFlagIsStrict) {
  for (const char* cmd : {"study", "simulate", "reconstruct", "run"}) {
    std::vector<std::string> args{cmd};
    if (std::string(cmd) == "study") args.push_back("planes");
    expect_bad(args + std::vector<std::string>{"--threads", "0", "--out", "o"}, {"--threads = 0", "from 1 to 1024"});
  }
}

}  // namespace
