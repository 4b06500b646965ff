// Issue 12: a signal stops a threaded study at once (docs/usage.md, "The
// store; resuming"). SIGTERM (a batch system's) and SIGINT to `nlcwfs study
// --threads 2` part way through: the study ends within a small fraction of
// its own run time, exits 128 + the signal, removes its partial folder, and
// --resume ends with the bytes of an uninterrupted run. Times are compared
// as ratios to the whole study's, measured in the same test, so a loaded
// machine slows both alike.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs::cli_test;

namespace {

// 240 small points, about 2 s on one core.
const std::vector<std::string> kStudy{"study", "placement", "--dr0", "4", "--screens", "4", "--trials", "59",
                                      "--oversample", "1", "--max-iter", "5"};
constexpr int kPoints = 240;
// The stop may take at most this fraction of the whole study's wall time
// (it takes milliseconds: the signal thread ends the process).
constexpr double kStopFraction = 0.1;

class StudySignals : public CliFixture {
 protected:
  StudySignals() : CliFixture("nlcwfs_test_study_signals") {}

  static int points_from_store(const std::string& out) {
    std::smatch m;
    return std::regex_search(out, m, std::regex("points: (\\d+) computed, (\\d+) from the store")) ? std::stoi(m[2])
                                                                                                    : -1;
  }
  static double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
};

TEST_F(StudySignals, SigtermAndSigintStopAThreadedStudyAtOnce) {
  const std::vector<std::string> threads{"--threads", "2"};
  const auto t0 = std::chrono::steady_clock::now();
  ok(kStudy + threads + std::vector<std::string>{"--out", "whole"});
  const double full_s = since(t0);
  for (int sig : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(sig == SIGTERM ? "SIGTERM" : "SIGINT");
    // Cut later if no point was stored yet, earlier if the study had ended.
    double delay = 0.5 * full_s;
    bool midway = false;
    for (int attempt = 0; attempt < 8 && !midway; ++attempt) {
      fs::remove_all(path("cut"));
      fs::remove(path("cut.sqlite"));
      const Started s = start(kStudy + threads + std::vector<std::string>{"--out", "cut"}, "cut");
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      const auto signalled = std::chrono::steady_clock::now();
      ::kill(s.pid, sig);
      const int rc = wait_for(s);
      const double stop_s = since(signalled);
      if (rc == 0) {
        delay *= 0.5;
        continue;
      }
      EXPECT_EQ(rc, 128 + sig);
      EXPECT_FALSE(fs::exists(path("cut"))) << "the partial folder must be removed";
      const Result resumed = ok(kStudy + threads + std::vector<std::string>{"--out", "cut", "--resume"});
      const int kept = points_from_store(resumed.out);
      if (kept <= 0) {
        delay *= 1.5;
        continue;
      }
      if (kept == kPoints) {  // every point was in: the signal came during the files
        delay *= 0.5;
        continue;
      }
      midway = true;
      std::printf("%s at %.2f s: stopped %.3f s later, %d of %d points stored; the whole study %.2f s\n",
                  sig == SIGTERM ? "SIGTERM" : "SIGINT", delay, stop_s, kept, kPoints, full_s);
      EXPECT_LT(stop_s, kStopFraction * full_s)
          << "stopped " << stop_s << " s after the signal; the whole study takes " << full_s << " s";
      for (const char* f : {"study.json", "study.csv", "study_points.csv", "study.png"})
        EXPECT_TRUE(bytes(std::string("whole/") + f) == bytes(std::string("cut/") + f)) << f;
    }
    EXPECT_TRUE(midway) << "no attempt stopped the study between its first and last point";
  }
}

}  // namespace
