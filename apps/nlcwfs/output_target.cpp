// Output targets (output_target.hpp): parents, lock, stale partials.
//
// The lock file is removed when the run ends. Removing a lock file is safe
// only with a check: a waiter may have opened the file just before it was
// unlinked and then hold a lock on a file nobody else sees, so after flock()
// the holder checks that the path still names the file it locked, and starts
// again if not.
#include "apps/nlcwfs/output_target.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "apps/nlcwfs/interrupt.hpp"

namespace fs = std::filesystem;

namespace nlcwfs::app {
namespace {

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

bool process_gone(long pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

// "<name>.partial-<pid>" beside `path` whose process is gone.
void remove_stale_partials(const fs::path& path) {
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::string stem = path.filename().string() + ".partial-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= stem.size() || name.compare(0, stem.size(), stem) != 0) continue;
    const std::string digits = name.substr(stem.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(digits);
    if (pid == ::getpid() || !process_gone(pid)) continue;
    std::error_code rm;
    fs::remove_all(e.path(), rm);
  }
}

}  // namespace

OutputTarget::OutputTarget(const std::string& given, const std::string& flag, bool create_parents)
    : given_(given), flag_(flag) {
  while (given_.size() > 1 && given_.back() == '/') given_.pop_back();
  if (given_.empty()) throw std::invalid_argument(flag + ": an output name is needed");
  try {
    acquire(create_parents);
  } catch (...) {
    release();
    throw;
  }
}

void OutputTarget::acquire(bool create_parents) {
  const std::string& flag = flag_;
  std::error_code ec;
  path_ = fs::is_symlink(given_, ec) && fs::exists(given_, ec) ? fs::canonical(given_, ec).string() : given_;
  if (path_.empty()) path_ = given_;
  const std::string what = "cannot write " + flag + " " + in_quotes(given_);

  // Missing parents: made (folders) or refused (files).
  const fs::path parent = fs::path(path_).parent_path();
  std::vector<fs::path> missing;
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) missing.insert(missing.begin(), p);
  if (!missing.empty() && !create_parents)
    throw std::runtime_error(what + ": folder " + in_quotes(parent.string()) + " does not exist");
  for (const fs::path& p : missing) {
    auto guard = output_guard();
    if (!fs::create_directory(p, ec) && ec)
      throw std::runtime_error(what + ": cannot create folder " + in_quotes(p.string()) + ": " + ec.message());
    created_parents_.push_back(p.string());
    own_partial(p.string(), PartialKind::empty_folder);
  }

  lock_path_ = path_ + ".nlcwfs-lock";
  for (;;) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(what + ": cannot create " + in_quotes(lock_path_) + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char pid[32] = {};
      const ssize_t got = ::pread(fd, pid, sizeof pid - 1, 0);
      ::close(fd);
      throw std::runtime_error(flag + " " + in_quotes(given_) + " is being written by another nlcwfs (process " +
                               (got > 0 ? std::string(pid) : std::string("unknown")) +
                               "); one writer at a time: wait for it to end, or choose another " + flag);
    }
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      lock_fd_ = fd;
      break;
    }
    ::close(fd);  // unlinked by its last holder while we waited: lock the new one
  }
  {
    auto guard = output_guard();
    own_partial(lock_path_, PartialKind::file);
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0) {
    // Only the message of a second writer would lack the pid.
  }
  remove_stale_partials(path_);
}

OutputTarget::~OutputTarget() { release(); }

void OutputTarget::release() {
  auto guard = output_guard();
  if (lock_fd_ >= 0) {
    ::unlink(lock_path_.c_str());
    forget_partial(lock_path_);
    ::close(lock_fd_);
    lock_fd_ = -1;
  }
  std::error_code ec;
  for (auto it = created_parents_.rbegin(); it != created_parents_.rend(); ++it) {
    if (fs::is_empty(*it, ec)) fs::remove(*it, ec);
    forget_partial(*it);
  }
  created_parents_.clear();
}

void OutputTarget::keep_parents() {
  auto guard = output_guard();
  for (const std::string& p : created_parents_) forget_partial(p);
  created_parents_.clear();
}

std::string OutputTarget::partial() const { return path_ + ".partial-" + std::to_string(::getpid()); }

}  // namespace nlcwfs::app
