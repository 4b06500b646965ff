// --threads T for the commands that run many screens or configurations at
// once (study, simulate, reconstruct, run); default: every core. Results do
// not depend on T (docs/usage.md, "Threads").
#pragma once

#include <CLI/CLI.hpp>

namespace nlcwfs::app {

constexpr int kMaxThreads = 1024;

// Sets `threads` to the core count first, so --help shows the default.
void add_threads_flag(CLI::App* c, int& threads);

}  // namespace nlcwfs::app
