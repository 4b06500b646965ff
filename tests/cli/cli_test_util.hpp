// Shared helpers of the cli tests (test_cli, test_compare, test_io): reading
// a file whole, substring and folder-listing checks, a fixture that gives
// each test a fresh scratch folder, and running the real `nlcwfs` binary
// (NLCWFS_EXE, defined for the cli label by tests/CMakeLists.txt) with
// posix_spawn: no shell, stdin from /dev/null, stdout and stderr to files.
//
// Set NLCWFS_KEEP_TEST_FILES=1 to keep the scratch folders (their paths are
// printed).
#pragma once

#include <fcntl.h>
#include <fitsio.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

extern char** environ;

namespace nlcwfs::cli_test {

// Arguments joined: a command line built from shared parts.
inline std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The N = 32 hardware configuration (the N = 32 RTL tops, default_dr4): D/r0
// = 4 with the paper's rule as printed (model/design.hpp, paper_rule_design),
// planes +-C D^2/lambda then +-Z_T in the design's loop order, crop 30 px.
// The design calculator's own D/r0 = 4 sensor is N = 64 (docs/architecture.md).
inline const std::vector<std::string> kN32Dr4{
    "--dr0", "4", "--n", "32", "--detector", "30",
    "--planes=49812.030075187962,-49812.030075187962,58740.60150375939,-58740.60150375939"};

// The whole file, as bytes ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream is(p, std::ios::binary);
  std::ostringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The names of the entries of `dir` (not recursive).
inline std::set<std::string> files_in(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

struct Result {
  int rc = -1;  // exit status, or -signal if the process was killed
  std::string out, err;
};

// Wait for child `pid`: its exit status, or -signal if a signal killed it.
inline int wait_exit_status(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Wait for child `pid` and read back the files its stdout and stderr went to.
inline Result collect_run(pid_t pid, const std::filesystem::path& out, const std::filesystem::path& err) {
  Result r;
  r.rc = wait_exit_status(pid);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// Overwrite header key `key` of an existing FITS with a real or an integer.
template <class T>
void set_fits_key(const std::string& path, const std::string& key, T value) {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, long>, "a FITS key is set as double or long");
  fitsfile* f = nullptr;
  int status = 0;
  fits_open_diskfile(&f, path.c_str(), READWRITE, &status);
  fits_update_key(f, std::is_same_v<T, double> ? TDOUBLE : TLONG, key.c_str(), &value, nullptr, &status);
  fits_close_file(f, &status);
  ASSERT_EQ(status, 0) << "cfitsio status writing " << path;
}

// Run NLCWFS_EXE with `args` in folder `cwd`, stdout to `out`, stderr to
// `err` (both read back into the result). The environment is this process's
// with the NAME=VALUE entries of `env` in place of same-named ones (later
// entries win).
inline Result run_nlcwfs(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                         const std::filesystem::path& out, const std::filesystem::path& err,
                         const std::vector<std::string>& env = {}) {
  std::map<std::string, std::string> vars;  // name -> NAME=VALUE
  for (char** e = environ; *e; ++e) vars[std::string(*e).substr(0, std::string(*e).find('='))] = *e;
  for (const auto& o : env) vars[o.substr(0, o.find('='))] = o;
  std::vector<std::string> envs;
  for (const auto& [name, entry] : vars) envs.push_back(entry);
  std::vector<std::string> argv_s{NLCWFS_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv, envp;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (auto& e : envs) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  pid_t pid = 0;
  Result r;
  const int e = posix_spawn(&pid, NLCWFS_EXE, &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (e != 0) {
    ADD_FAILURE() << "cannot start " << NLCWFS_EXE << ": " << std::strerror(e);
    return r;
  }
  return collect_run(pid, out, err);
}

// A fresh folder <tmp>/<prefix>_XXXXXX per test (dir_), removed afterwards
// unless NLCWFS_KEEP_TEST_FILES=1.
class ScratchFolderTest : public ::testing::Test {
 protected:
  explicit ScratchFolderTest(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix_ + "_XXXXXX")).string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    const char* keep = std::getenv("NLCWFS_KEEP_TEST_FILES");
    if (keep && std::string(keep) == "1")
      std::printf("kept %s\n", dir_.c_str());
    else
      std::filesystem::remove_all(dir_);
  }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace nlcwfs::cli_test
