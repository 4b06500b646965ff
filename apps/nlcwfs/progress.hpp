// Progress of a long run on a terminal: done/total, rate and time left, on one
// line of stderr redrawn in place. Silent when stderr is not a terminal (CI,
// pipes), so logs stay clean. Workers of a threaded run may step it at once.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace nlcwfs::app {

class Progress {
 public:
  Progress(std::string what, int total);
  ~Progress();
  void step();                // one more done (any thread)
  void advance_to(int done);  // `done` done in all (a count that jumps, e.g. cycles)

 private:
  void draw(int done);  // with mutex_ held
  std::string what_;
  int total_, done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace nlcwfs::app
