// Signal handling of the nlcwfs command (interrupt.hpp).
#include "apps/nlcwfs/interrupt.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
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
  // Blocked, a SIGCONT still resumes a stopped process (the kernel does that
  // when it is sent); it is then only read here, and ignored unless
  // end_on_parents_continue(true) is in force.
  sigaddset(&set, SIGCONT);
  return set;
}

// The clock thread of end_on_parents_continue(): its last tick, and the
// last time it found a gap between two ticks (it was stopped, or not
// scheduled), in ms of the steady clock.
std::atomic<bool> continue_ends{false};
std::atomic<long long> last_tick_ms{0}, last_gap_ms{0};
constexpr long long kTickMs = 10;
// A gap longer than kGapMs is a stop. A SIGCONT read while the last tick is
// older, or within kAfterGapMs of a gap, is taken as a resume: whichever of
// the two resumed threads runs first, one of the two shows the stop. A clock
// thread not scheduled for that long looks the same; then the SIGCONT is a
// resume too, the safe side (mpirun's SIGTERM follows a second later). On
// this 2-core machine at load average 11 a 100 ms gap was common enough to
// miss the SIGCONT (mpirun exited 1.13 s after its signal), hence half a
// second; a stop shorter than that (kill -STOP, kill -CONT within 0.5 s)
// would be taken for the job's end.
constexpr long long kGapMs = 500, kAfterGapMs = 2000;

long long now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Whether a SIGCONT read now was sent to a running process.
bool was_running() {
  const long long now = now_ms(), last = last_tick_ms.load();
  return last != 0 && now - last < kGapMs && now - last_gap_ms.load() > kAfterGapMs;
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
  for (;;) {
    siginfo_t info{};
    sig = sigwaitinfo(&set, &info);
    if (sig < 0) continue;  // EINTR
    if (sig != SIGCONT) break;
    if (continue_ends.load() && info.si_pid == ::getppid() && was_running()) {
      sig = SIGTERM;  // mpirun's notice that the job ends (interrupt.hpp)
      break;
    }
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

void end_on_parents_continue(bool on) {
  static std::once_flag clock_started;
  if (!on) {
    continue_ends.store(false);
    return;
  }
  last_tick_ms.store(now_ms());
  continue_ends.store(true);
  std::call_once(clock_started, [] {
    std::thread([] {
      for (;;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(kTickMs));
        const long long now = now_ms();
        if (now - last_tick_ms.load() > kGapMs) last_gap_ms.store(now);
        last_tick_ms.store(now);
      }
    }).detach();
  });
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
