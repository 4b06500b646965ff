#include "apps/nlcwfs/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace nlcwfs::app {

Progress::Progress(std::string what, int total)
    : what_(std::move(what)), total_(total), tty_(::isatty(2) == 1), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (tty_ && done_ > 0) std::fprintf(stderr, "\n");
}

void Progress::step() {
  std::lock_guard<std::mutex> lock(mutex_);
  draw(done_ + 1);
}

void Progress::advance_to(int done) {
  std::lock_guard<std::mutex> lock(mutex_);
  draw(done);
}

void Progress::draw(int done) {
  done_ = done;
  if (!tty_) return;
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = t > 0 ? done_ / t : 0.0;
  const double left = rate > 0 ? (total_ - done_) / rate : 0.0;
  std::fprintf(stderr, "\r%s %d/%d  %.2f/s  %.0f s left   ", what_.c_str(), done_, total_, rate, left);
  std::fflush(stderr);
}

}  // namespace nlcwfs::app
