// The memory estimate of a threaded run (docs/usage.md, "Memory"): every
// worker holds one screen being simulated and/or reconstructed, so the peak
// is --threads times one screen's (memory_limit.hpp), plus what is kept.
#pragma once

#include "model/sensor.hpp"

namespace nlcwfs::app {

// check_run_memory for `threads` workers; the refusal names --threads.
void check_workers_memory(const SensorSetup& s, int oversample, bool reconstructs, int threads);

}  // namespace nlcwfs::app
