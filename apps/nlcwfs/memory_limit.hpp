// Bounded memory (docs/usage.md, "Memory"): before a command allocates its
// grids it estimates the peak it will need, and refuses (exit 2, the estimate
// in the message) when that is above the limit: --max-memory, by default 75%
// of the physical memory (or of the control group's limit when that is
// lower). The estimates are per-pixel costs measured on this code (peak
// resident size over grids of 128 to 4096 px) with a margin; they do not grow
// with --screens, since screens stream to disk.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "model/sensor.hpp"

namespace nlcwfs::app {

// --max-memory SIZE: bytes, or with a suffix K, M, G or T (powers of 1024).
void add_memory_flag(CLI::App* c);

// The limit in bytes now in force.
double memory_limit_bytes();

// "3.2 GB"
std::string bytes_text(double bytes);

// Throws std::invalid_argument when `bytes` is above the limit; `what`
// says what needs it ("simulate at N = 16384, oversampling 1, 4 planes").
void check_memory(double bytes, const std::string& what);

// Peak estimates, bytes.
double simulation_bytes(const SensorSetup& s, int oversample);   // one screen simulated
double reconstruction_bytes(const SensorSetup& s);                // one screen reconstructed and scored
double screen_bytes(long n);                                      // nlcwfs screen
double propagation_bytes(long n);                                 // nlcwfs propagate

// check_memory for a run that simulates (oversample > 0) and/or
// reconstructs screens of a setup.
void check_run_memory(const SensorSetup& s, int oversample, bool reconstructs);

}  // namespace nlcwfs::app
