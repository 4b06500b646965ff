// The flags of nlcwfs screen and the screen they describe, shared by the
// command and the Python module's screen(), so both check the same flags
// with the same messages.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>

#include "model/phase_screen.hpp"

namespace nlcwfs::app {

// A side whose N^2 samples still index as an int (model/ uses int sizes);
// the memory limit (memory_limit.hpp) usually stops a run well before.
constexpr int kMaxScreenSide = 32768;

struct ScreenOptions {
  int n = 256;
  double dx = 0.0078125, r0 = 0.03125, L0 = 0.0, l0 = 0.0;
  std::uint64_t seed = 1;
  int subharmonics = 3;
};

// --n, --dx, --r0, --L0, --l0, --subharmonics, --seed (--max-memory is
// memory_limit.hpp's add_memory_flag).
void add_screen_flags(CLI::App* c, ScreenOptions& o);

// The screen's parameters, validated, and its memory checked against the limit.
ScreenParams screen_params(const ScreenOptions& o);

}  // namespace nlcwfs::app
