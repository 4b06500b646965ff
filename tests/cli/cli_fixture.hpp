// The fixture of the reliability tests (issue 10; docs/usage.md, "Guarantees"):
// a scratch folder per test with a work/ folder the commands run in, runs of
// the real binary that wait (run, ok, expect_bad) or not (start), and checks
// that bad input leaves the folder exactly as it was.
#pragma once

#include <fitsio.h>
#include <signal.h>
#include <unistd.h>
#include <sys/resource.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "cli_test_util.hpp"

namespace nlcwfs::cli_test {

inline std::string join_args(const std::vector<std::string>& args) {
  std::string s = "nlcwfs";
  for (const auto& a : args) s += " " + a;
  return s;
}

// A run started and not yet waited for.
struct Started {
  pid_t pid = -1;
  std::filesystem::path out, err;
};

class CliFixture : public ScratchFolderTest {
 protected:
  explicit CliFixture(const std::string& prefix) : ScratchFolderTest(prefix) {}
  void SetUp() override {
    ScratchFolderTest::SetUp();
    if (HasFatalFailure()) return;
    // FFTW plans by estimate, so no run (started ones included) touches the user's wisdom cache.
    ::setenv("NLCWFS_FFTW_WISDOM", "none", 1);
    work_ = dir_ / "work";
    std::filesystem::create_directory(work_);
  }

  // FFTW wisdom off, so no test touches the user's cache.
  Result run(const std::vector<std::string>& args) {
    return run_nlcwfs(args, work_, dir_ / "stdout", dir_ / "stderr", {"NLCWFS_FFTW_WISDOM=none"});
  }

  Result ok(const std::vector<std::string>& args) {
    Result r = run(args);
    EXPECT_EQ(r.rc, 0) << join_args(args) << "\nstderr: " << r.err;
    return r;
  }

  // Exit `rc`, every part in stderr, and the work folder as it was.
  void expect_bad(const std::vector<std::string>& args, const std::vector<std::string>& parts, int rc = 2) {
    SCOPED_TRACE(join_args(args));
    const std::set<std::string> before = tree();
    const Result r = run(args);
    EXPECT_EQ(r.rc, rc) << "stderr: " << r.err;
    for (const std::string& part : parts)
      EXPECT_TRUE(contains(r.err, part)) << "stderr should name '" << part << "': " << r.err;
    EXPECT_EQ(tree(), before) << "files left behind";
  }

  // Every path under work/, relative.
  std::set<std::string> tree() const {
    std::set<std::string> names;
    for (const auto& e : std::filesystem::recursive_directory_iterator(work_))
      names.insert(std::filesystem::relative(e.path(), work_).string());
    return names;
  }

  // Start a run in work/ and return at once (stdout, stderr to files named by `tag`).
  Started start(const std::vector<std::string>& args, const std::string& tag) {
    std::vector<std::string> argv{NLCWFS_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    return start_program(argv, tag);
  }

  // Start any program (argv[0] a path) in work/ likewise.
  Started start_program(const std::vector<std::string>& argv_s, const std::string& tag) {
    Started s;
    s.out = dir_ / (tag + ".out");
    s.err = dir_ / (tag + ".err");
    std::vector<std::string> copy = argv_s;
    std::vector<char*> argv;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, s.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, s.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addchdir_np(&fa, work_.c_str());
    const int e = posix_spawn(&s.pid, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (e != 0) {
      ADD_FAILURE() << "cannot start " << argv_s[0] << ": " << std::strerror(e);
      s.pid = -1;
    }
    return s;
  }

  // Exit status of a started run (-signal if killed by one).
  static int wait_for(const Started& s) { return wait_exit_status(s.pid); }

  // Peak resident size of a started run once it ends, KB (its exit status in *rc).
  static long wait_for_peak_kb(const Started& s, int* rc) {
    int status = 0;
    struct rusage use {};
    while (::wait4(s.pid, &status, 0, &use) < 0 && errno == EINTR) {
    }
    *rc = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    return use.ru_maxrss;
  }

  // Run with the address space limited to `bytes` (RLIMIT_AS in the child
  // only), so that an allocation fails as on a machine with less memory.
  Result run_with_address_limit(const std::vector<std::string>& args, rlim_t bytes) {
    std::vector<std::string> argv_s{NLCWFS_EXE};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string out = (dir_ / "stdout").string(), err = (dir_ / "stderr").string();
    const pid_t pid = ::fork();
    if (pid == 0) {
      const struct rlimit lim {bytes, bytes};
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (o < 0 || e < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0 || ::chdir(work_.c_str()) != 0 ||
          ::setrlimit(RLIMIT_AS, &lim) != 0)
        ::_exit(99);
      ::execv(NLCWFS_EXE, argv.data());
      ::_exit(98);
    }
    return collect_run(pid, out, err);
  }

  // Poll until `done` holds (true) or about `seconds` passed (false).
  template <class Pred>
  static bool wait_until(Pred done, double seconds = 60.0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return done();
  }

  std::string path(const std::string& name) const { return (work_ / name).string(); }
  std::string bytes(const std::string& name) const { return slurp(work_ / name); }

  std::filesystem::path work_;
};

}  // namespace nlcwfs::cli_test
