#include "apps/nlcwfs/worker_memory.hpp"

#include <algorithm>
#include <string>

#include "apps/nlcwfs/memory_limit.hpp"

namespace nlcwfs::app {

void check_workers_memory(const SensorSetup& s, int oversample, bool reconstructs, int threads) {
  check_run_memory(s, oversample, reconstructs);  // one worker: the plain message
  if (threads <= 1) return;
  const double kept = reconstructs ? (8.0 * double(s.planes.size()) + 32.0) * s.grid.n * double(s.grid.n) : 0.0;
  const double one = std::max(oversample > 0 ? simulation_bytes(s, oversample) : 0.0,
                              reconstructs ? reconstruction_bytes(s) : 0.0);
  check_memory(double(threads) * one + kept,
               "--threads = " + std::to_string(threads) + " workers, each " +
                   (reconstructs ? "reconstructing" : "simulating") + " a screen at n = " + std::to_string(s.grid.n) +
                   " (fewer --threads need less)");
}

}  // namespace nlcwfs::app
