// Issue 10, items 1, 5 and 6: an output folder or file appears whole or not
// at all, also when a commit fails halfway or the run is interrupted, and one
// writer at a time holds an --out (docs/usage.md, "Guarantees").
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <map>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs::cli_test;

namespace {

class OutputGuarantees : public CliFixture {
 protected:
  OutputGuarantees() : CliFixture("nlcwfs_test_output") {}

  // Every file of a folder with its bytes.
  std::map<std::string, std::string> contents(const std::string& folder) const {
    std::map<std::string, std::string> m;
    for (const auto& e : fs::recursive_directory_iterator(path(folder)))
      if (e.is_regular_file()) m[fs::relative(e.path(), path(folder)).string()] = slurp(e.path());
    return m;
  }

  bool any_partial() const {
    for (const std::string& p : tree())
      if (contains(p, ".partial-")) return true;
    return false;
  }

  // The pid of a process that has ended (a child, started and reaped).
  static pid_t gone_pid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
  }
};

// Item 1: a commit that fails halfway leaves the old folder as it was.
TEST_F(OutputGuarantees, FailedCommitLeavesTheOldFolderWhole) {
  ok({"simulate", "--oversample", "1", "--out", "sim"});
  ok({"reconstruct", "--in", "sim", "--max-iter", "5", "--out", "mix"});
  fs::remove(path("mix/residual_phase.fits"));
  fs::create_directory(path("mix/residual_phase.fits"));
  const auto before = contents("mix");
  ASSERT_GT(before.size(), 3u);
  const Result r = run({"reconstruct", "--in", "sim", "--max-iter", "2", "--out", "mix"});
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "residual_phase.fits")) << "the message names the file: " << r.err;
  EXPECT_EQ(contents("mix"), before) << "the folder must keep its old files, every one";
  EXPECT_TRUE(fs::is_directory(path("mix/residual_phase.fits")));
  EXPECT_FALSE(any_partial());
  // Once the way is clear, the new run replaces the files as a unit.
  fs::remove(path("mix/residual_phase.fits"));
  ok({"reconstruct", "--in", "sim", "--max-iter", "2", "--out", "mix"});
  EXPECT_TRUE(contains(bytes("mix/metrics.json"), "\"iterations\": 2")) << bytes("mix/metrics.json");
}

// Item 5: on SIGINT, SIGTERM or SIGHUP the run removes its partial and exits 128 + signal.
TEST_F(OutputGuarantees, SignalRemovesThePartialFolder) {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE("signal " + std::to_string(sig));
    const Started s = start({"simulate", "--oversample", "1", "--screens", "400", "--out", "o"}, "sim");
    const std::string partial = path("o.partial-" + std::to_string(s.pid));
    // Mid-write: the partial folder holds a screen file.
    const bool writing = wait_until([&] {
      std::error_code ec;
      return fs::exists(partial + "/intensities_s000.fits", ec) || fs::exists(partial + "/true_phase.fits", ec);
    });
    ::kill(s.pid, sig);
    EXPECT_EQ(wait_for(s), 128 + sig) << slurp(s.err);
    EXPECT_TRUE(writing) << "the run never started writing";
    EXPECT_TRUE(tree().empty()) << "left behind: " << *tree().begin();
  }
}

TEST_F(OutputGuarantees, SignalRemovesThePartialFile) {
  const Started s = start({"screen", "--n", "8192", "--out", "s.fits"}, "screen");
  const std::string partial = path("s.fits.partial-" + std::to_string(s.pid));
  EXPECT_TRUE(wait_until([&] { return fs::exists(partial); }));
  ::kill(s.pid, SIGTERM);
  EXPECT_EQ(wait_for(s), 128 + SIGTERM) << slurp(s.err);
  EXPECT_TRUE(tree().empty()) << "left behind: " << *tree().begin();
}

// Item 5: partials of runs whose process is gone are removed on start.
TEST_F(OutputGuarantees, StalePartialsAreRemoved) {
  const std::string stale = path("o.partial-" + std::to_string(gone_pid()));
  fs::create_directory(stale);
  std::ofstream(stale + "/intensities_s000.fits") << "junk";
  const std::string stale_file = path("s.fits.partial-" + std::to_string(gone_pid()));
  fs::create_directory(stale_file);
  // A live process's partial is not touched.
  const std::string live = path("o.partial-" + std::to_string(::getpid()));
  fs::create_directory(live);
  ok({"simulate", "--oversample", "1", "--out", "o"});
  ok({"screen", "--n", "64", "--out", "s.fits"});
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(stale_file));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::is_regular_file(path("o/true_phase.fits")));
}

// Item 6: a second writer to the same --out fails at once, naming the first.
TEST_F(OutputGuarantees, SecondWriterToOneOutFails) {
  const Started s = start({"simulate", "--oversample", "1", "--screens", "400", "--out", "o"}, "first");
  ASSERT_TRUE(wait_until([&] { return fs::exists(path("o.partial-" + std::to_string(s.pid))); }));
  const Result r = run({"simulate", "--oversample", "1", "--out", "o"});
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "being written by another nlcwfs")) << r.err;
  EXPECT_TRUE(contains(r.err, std::to_string(s.pid))) << r.err;
  // A path to the same folder through a trailing slash shares the lock.
  const Result r2 = run({"simulate", "--oversample", "1", "--out", "o/"});
  EXPECT_EQ(r2.rc, 1) << r2.err;
  ::kill(s.pid, SIGTERM);
  EXPECT_EQ(wait_for(s), 128 + SIGTERM);
  EXPECT_TRUE(tree().empty());
}

}  // namespace
