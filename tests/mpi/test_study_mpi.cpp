// Issue 12, across machines (docs/usage.md, "Studies on a cluster"): a
// study under `mpirun -np 2` writes the bytes of a threaded run (every output
// file and the store's result rows), each rank with its own --threads; an
// mpirun killed mid-way resumes under mpirun to the same bytes; bad input,
// found on every rank or on rank 0 alone, fails the run with one message and
// leaves the folder as it was; with --fft fftw the ranks plan with rank 0's
// FFTW wisdom; a SIGTERM to mpirun stops every rank at once. Built only with -DNLCWFS_MPI=ON (label mpi).
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "../cli/cli_fixture.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs::cli_test;

namespace {

// A placement study of 60 small points (about 1.5 s on one core), and a
// 3 x 3 Z-map (6 cells computed, 12 points), whose configurations differ in grid.
const std::vector<std::string> kPlacement{"study",        "placement", "--dr0",       "4", "--screens", "2",
                                          "--trials",     "29",        "--oversample", "1", "--max-iter", "5"};
constexpr int kPlacementPoints = 60;
const std::vector<std::string> kZmap{"study",   "zmap",        "--dr0",  "4",          "--screens", "2",
                                     "--znear", "20e3:80e3:3", "--zfar", "40e3:160e3:3", "--oversample", "1",
                                     "--max-iter", "5"};

class StudyMpi : public CliFixture {
 protected:
  StudyMpi() : CliFixture("nlcwfs_test_study_mpi") {}
  void SetUp() override {
    CliFixture::SetUp();
    // CI runs as root, which OpenMPI refuses unless told twice.
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  }

  // `mpirun --oversubscribe mpirun_args...` in work/, not waited for.
  Started start_mpirun(const std::vector<std::string>& mpirun_args, const std::string& tag) {
    return start_program(std::vector<std::string>{NLCWFS_MPIEXEC, "--oversubscribe"} + mpirun_args, tag);
  }
  // `mpirun -np ranks --oversubscribe nlcwfs args...`, not waited for.
  Started start_mpi(int ranks, const std::vector<std::string>& args, const std::string& tag) {
    return start_mpirun(std::vector<std::string>{"-np", std::to_string(ranks), NLCWFS_EXE} + args, tag);
  }
  // Any program in work/, waited for.
  Result run_program(const std::vector<std::string>& argv) {
    const Started s = start_program(argv, "program");
    if (s.pid < 0) return {};
    return collect_run(s.pid, s.out, s.err);
  }
  Result run_mpi(int ranks, const std::vector<std::string>& args) {
    const Started s = start_mpi(ranks, args, "mpi");
    return collect_run(s.pid, s.out, s.err);
  }
  Result ok_mpi(int ranks, const std::vector<std::string>& args) {
    Result r = run_mpi(ranks, args);
    EXPECT_EQ(r.rc, 0) << "mpirun -np " << ranks << " " << join_args(args) << "\nstderr: " << r.err;
    return r;
  }

  // Every file of two output folders, byte for byte.
  void expect_same_folders(const std::string& a, const std::string& b) {
    const std::set<std::string> names = files_in(path(a));
    ASSERT_EQ(names, files_in(path(b))) << a << " and " << b << " hold different files";
    ASSERT_TRUE(names.count("study.json") && names.count("study.png")) << a;
    for (const std::string& f : names)
      EXPECT_TRUE(bytes(a + "/" + f) == bytes(b + "/" + f)) << f << " differs between " << a << " and " << b;
  }

  // The store's description and every point row but its GS time (a timing,
  // not a result), as text in (config, screen) order; doubles as their bits.
  std::string store_rows(const std::string& name) {
    sqlite3* db = nullptr;
    std::string text;
    if (sqlite3_open_v2(path(name).c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << "cannot open " << name;
      sqlite3_close(db);
      return text;
    }
    for (const char* sql : {"SELECT key, value FROM meta ORDER BY key",
                            "SELECT config, screen, seed, quote(rms_wfe_nm), quote(rms_wfe_wrapped_nm), quote(strehl),"
                            " iterations, converged, unwrap_failed, negative_pixels FROM points ORDER BY config, screen"}) {
      sqlite3_stmt* st = nullptr;
      EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &st, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
      while (st && sqlite3_step(st) == SQLITE_ROW) {
        for (int c = 0; c < sqlite3_column_count(st); ++c)
          text += std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, c))) + "|";
        text += "\n";
      }
      sqlite3_finalize(st);
    }
    sqlite3_close(db);
    return text;
  }

  // "points: K computed, M from the store ...": M, or -1 when absent.
  static int points_from_store(const std::string& out) {
    std::smatch m;
    return std::regex_search(out, m, std::regex("points: (\\d+) computed, (\\d+) from the store")) ? std::stoi(m[2])
                                                                                                    : -1;
  }

  // Live processes whose working folder is work/ (the ranks run there).
  int processes_in_work() const {
    int n = 0;
    std::error_code ec;
    const fs::path work = fs::canonical(work_);
    for (const auto& e : fs::directory_iterator("/proc", ec)) {
      const std::string pid = e.path().filename().string();
      if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
      if (fs::read_symlink(e.path() / "cwd", ec) != work || ec) continue;
      const std::string stat = slurp(e.path() / "stat");
      const std::size_t paren = stat.rfind(')');
      if (paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z') ++n;
    }
    return n;
  }

  static int count(const std::string& text, const std::string& part) {
    int n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
  }
};

TEST_F(StudyMpi, TwoRanksWriteTheBytesOfAThreadedRun) {
  ok(kPlacement + std::vector<std::string>{"--threads", "2", "--out", "threads"});
  const Result r = ok_mpi(2, kPlacement + std::vector<std::string>{"--threads", "1", "--out", "ranks"});
  expect_same_folders("threads", "ranks");
  const std::string rows = store_rows("threads.sqlite");
  EXPECT_EQ(count(rows, "\n"), 1 + kPlacementPoints) << "the description and every point";
  EXPECT_EQ(rows, store_rows("ranks.sqlite"));
  EXPECT_EQ(points_from_store(r.out), 0) << r.out;
  EXPECT_EQ(count(r.out, "results in ranks/"), 1) << "only rank 0 speaks: " << r.out;
}

TEST_F(StudyMpi, TwoRanksOfTwoThreadsOnAZmap) {
  ok(kZmap + std::vector<std::string>{"--threads", "1", "--out", "threads"});
  ok_mpi(2, kZmap + std::vector<std::string>{"--threads", "2", "--out", "ranks"});
  expect_same_folders("threads", "ranks");
  EXPECT_EQ(store_rows("threads.sqlite"), store_rows("ranks.sqlite"));
  std::set<std::string> top;
  for (const auto& e : fs::directory_iterator(work_)) top.insert(e.path().filename().string());
  EXPECT_EQ(top, (std::set<std::string>{"threads", "threads.sqlite", "ranks", "ranks.sqlite"}))
      << "no rank leaves anything else";
}

// Rank 0 draws the progress of every rank's points on mpirun's terminal
// (a pseudo-terminal made by script(1)); rank 1 draws nothing.
TEST_F(StudyMpi, ProgressOnMpirunsTerminalCountsEveryRank) {
  std::string command = std::string(NLCWFS_MPIEXEC) + " --oversubscribe -np 2 " + NLCWFS_EXE;
  for (const std::string& a : kPlacement + std::vector<std::string>{"--threads", "1", "--out", "tty"}) command += " " + a;
  const Result r = run_program({"/usr/bin/script", "-qec", command, "/dev/null"});
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_EQ(count(r.out, "point 60/60"), 1) << r.out;
  EXPECT_EQ(count(r.out, "point 1/60"), 1) << "one progress line, rank 0's: " << r.out;
  EXPECT_TRUE(contains(r.out, "results in tty/")) << r.out;
}

// With --fft fftw and a fresh wisdom file per rank (mpirun's MPMD form gives
// each rank its own NLCWFS_FFTW_WISDOM), each rank would measure its own
// plans at the same time as the other. Rank 0 plans first and gives the
// others its wisdom: rank 1 measures nothing, so its file is never written
// (without the sharing it is written every time: that check fails reliably;
// whether two concurrent measurements choose different plans, and so differ
// in bits, is up to the timings: in the one run tried without the sharing
// study.json differed too, but that cannot be made to happen on demand),
// and the run has the bytes of one process planning with rank 0's file.
TEST_F(StudyMpi, RanksShareRankZerosFftwPlans) {
  const std::vector<std::string> study =
      kPlacement + std::vector<std::string>{"--fft", "fftw", "--threads", "1", "--out", "ranks"};
  const std::string w0 = (dir_ / "wisdom-0").string(), w1 = (dir_ / "wisdom-1").string();
  const Started s = start_mpirun(std::vector<std::string>{"-np", "1", "/usr/bin/env", "NLCWFS_FFTW_WISDOM=" + w0,
                                                          NLCWFS_EXE} +
                                     study +
                                     std::vector<std::string>{":", "-np", "1", "/usr/bin/env",
                                                              "NLCWFS_FFTW_WISDOM=" + w1, NLCWFS_EXE} +
                                     study,
                                 "fftw");
  const Result r = collect_run(s.pid, s.out, s.err);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(fs::exists(w0)) << "rank 0 measured the plans and kept them";
  EXPECT_FALSE(fs::exists(w1)) << "rank 1 measured plans of its own";
  const Result one = run_nlcwfs(kPlacement + std::vector<std::string>{"--fft", "fftw", "--threads", "2", "--out", "one"},
                                work_, dir_ / "stdout", dir_ / "stderr", {"NLCWFS_FFTW_WISDOM=" + w0});
  ASSERT_EQ(one.rc, 0) << one.err;
  expect_same_folders("one", "ranks");
  EXPECT_EQ(store_rows("one.sqlite"), store_rows("ranks.sqlite"));
}

// SIGTERM to mpirun (what a batch system sends when a job's time is up)
// part way through: OpenMPI's mpirun sends each rank SIGCONT, waits a
// second, then SIGTERM; the ranks stop at the SIGCONT, so mpirun exits
// within a small fraction of the study's run time (before, a second after
// the signal: a study of about that length ran to its end), no rank is left,
// rank 0 removes its partial folder, the store keeps the points that reached
// it, and --resume under mpirun computes only the others and ends with the
// bytes of an uninterrupted run. Times are ratios to the whole study's,
// measured here, so a loaded machine slows both alike.
TEST_F(StudyMpi, SigtermToMpirunStopsEveryRankAtOnceAndResumesToTheSameBytes) {
  const std::vector<std::string> study{"study", "placement", "--dr0",      "4", "--screens", "8",  "--trials",
                                       "59",    "--oversample", "2",     "--max-iter", "20", "--threads", "1"};
  const int points = 480;
  const double stop_fraction = 0.15;
  const auto t0 = std::chrono::steady_clock::now();
  ok_mpi(2, study + std::vector<std::string>{"--out", "whole"});
  const double full_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Cut later if no point was stored yet, earlier if the study had ended.
  double delay = 0.5 * full_s;
  bool midway = false;
  for (int attempt = 0; attempt < 8 && !midway; ++attempt) {
    fs::remove_all(path("cut"));
    fs::remove(path("cut.sqlite"));
    const Started s = start_mpi(2, study + std::vector<std::string>{"--out", "cut"}, "cut");
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    const auto signalled = std::chrono::steady_clock::now();
    ::kill(s.pid, SIGTERM);
    const int rc = wait_for(s);
    const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
    if (rc == 0) {
      delay *= 0.5;
      continue;
    }
    EXPECT_EQ(processes_in_work(), 0) << "a rank outlived mpirun";
    EXPECT_FALSE(fs::exists(path("cut"))) << "the partial folder must be removed";
    const Result resumed = ok_mpi(2, study + std::vector<std::string>{"--out", "cut", "--resume"});
    const int kept = points_from_store(resumed.out);
    if (kept <= 0) {
      delay *= 1.5;
      continue;
    }
    if (kept == points) {  // every point was in: the signal came during the files
      delay *= 0.5;
      continue;
    }
    midway = true;
    std::printf("SIGTERM to mpirun at %.2f s: it exited %.3f s later, %d of %d points stored; the whole study %.2f s\n",
                delay, stop_s, kept, points, full_s);
    EXPECT_LT(stop_s, stop_fraction * full_s)
        << "mpirun exited " << stop_s << " s after the signal; the whole study takes " << full_s << " s";
    // On a loaded machine the whole study is slow enough for the ratio to
    // pass even when the ranks sit out mpirun's second between SIGCONT and
    // SIGTERM; this is the check that catches it (measured 0.02-0.2 s at
    // load averages up to 11, so far from this bound).
    EXPECT_LT(stop_s, 0.9) << "mpirun exited " << stop_s << " s after the signal: the ranks waited for its SIGTERM";
    expect_same_folders("whole", "cut");
    EXPECT_EQ(store_rows("whole.sqlite"), store_rows("cut.sqlite"));
  }
  EXPECT_TRUE(midway) << "no attempt stopped the study between its first and last point";
}

// Bad flags (every rank finds them), too little memory on rank 1 alone
// (mpirun's MPMD form gives it other flags) and a store of another study
// (rank 0 alone finds it): one message, a non-zero exit, nothing written,
// the store as it was.
TEST_F(StudyMpi, BadInputOnAnyRankFailsTheRunWithOneMessage) {
  const std::set<std::string> empty = tree();
  Result r = run_mpi(2, kPlacement + std::vector<std::string>{"--trials", "0", "--out", "bad"});
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(count(r.err, "nlcwfs: error:"), 1) << r.err;
  EXPECT_TRUE(contains(r.err, "--trials = 0")) << r.err;
  EXPECT_EQ(tree(), empty);

  const std::vector<std::string> study = kPlacement + std::vector<std::string>{"--out", "bad"};
  const Started s = start_mpirun(std::vector<std::string>{"-np", "1", NLCWFS_EXE} + study +
                                     std::vector<std::string>{":", "-np", "1", NLCWFS_EXE} + study +
                                     std::vector<std::string>{"--max-memory", "1M"},
                                 "mpmd");
  r = collect_run(s.pid, s.out, s.err);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(count(r.err, "nlcwfs: error:"), 1) << r.err;
  EXPECT_TRUE(contains(r.err, "above --max-memory = 1.0 MB")) << "rank 1's message, printed by rank 0: " << r.err;
  EXPECT_EQ(tree(), empty);

  ok(kPlacement + std::vector<std::string>{"--out", "st"});
  const std::set<std::string> before = tree();
  const std::string store = bytes("st.sqlite");
  r = run_mpi(2, kPlacement + std::vector<std::string>{"--screens", "3", "--out", "st", "--resume"});
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(count(r.err, "nlcwfs: error:"), 1) << r.err;
  EXPECT_TRUE(contains(r.err, "screens: stored 2, this run 3")) << r.err;
  EXPECT_EQ(tree(), before) << "files left behind";
  EXPECT_TRUE(bytes("st.sqlite") == store) << "a refused resume leaves the store as it was";
}

}  // namespace
