// Signal handling of the nlcwfs command (interrupt.hpp).
#include "apps/nlcwfs/interrupt.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <thread>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace nlcwfs::app {
namespace {

std::recursive_mutex& guard_mutex() {
  static std::recursive_mutex m;
  return m;
}

std::vector<std::pair<std::string, PartialKind>>& partials() {
  static std::vector<std::pair<std::string, PartialKind>> p;
  return p;
}

sigset_t handled_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

void remove_partial(const std::string& path, PartialKind kind) {
  std::error_code ec;
  if (kind == PartialKind::file) {
    fs::remove(path, ec);
  } else if (kind == PartialKind::empty_folder) {
    if (fs::is_directory(path, ec) && fs::is_empty(path, ec)) fs::remove(path, ec);
  } else {
    // The main thread keeps running while this one works and may add a file
    // to the folder being removed; once the folder is gone it cannot.
    for (int attempt = 0; attempt < 100 && fs::exists(fs::symlink_status(path, ec)); ++attempt) fs::remove_all(path, ec);
  }
}

[[noreturn]] void serve_signals() {
  const sigset_t set = handled_signals();
  int sig = 0;
  while (sigwait(&set, &sig) != 0) {
  }
  guard_mutex().lock();  // never released: the process ends below
  // Newest first: a file inside a folder created later goes before its folder.
  for (auto it = partials().rbegin(); it != partials().rend(); ++it) remove_partial(it->first, it->second);
  ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_handling() {
  const sigset_t set = handled_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread(serve_signals).detach();
}

std::unique_lock<std::recursive_mutex> output_guard() { return std::unique_lock<std::recursive_mutex>(guard_mutex()); }

void own_partial(const std::string& path, PartialKind kind) { partials().emplace_back(path, kind); }

void forget_partial(const std::string& path) {
  auto& p = partials();
  for (auto it = p.begin(); it != p.end(); ++it)
    if (it->first == path) {
      p.erase(it);
      return;
    }
}

}  // namespace nlcwfs::app
