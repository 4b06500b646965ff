// One point of a study: one screen of one configuration, simulated,
// reconstructed and scored. What a point computes depends only on the
// configuration and the screen index (its seeds are seed + screen and the
// noise seed of that screen, apps/nlcwfs/options.hpp), never on the thread
// that runs it, so a study gives the same numbers for every --threads.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "apps/nlcwfs/screen_stream.hpp"
#include "apps/nlcwfs/study_configs.hpp"
#include "model/gs.hpp"

namespace nlcwfs::app {

// The numbers a point leaves in the store (study_store.hpp), one row each.
struct PointResult {
  std::uint64_t seed = 0;
  double rms_wfe_nm = 0;
  double rms_wfe_wrapped_nm = 0;
  double strehl = 0;
  int iterations = 0;
  bool converged = false;
  bool unwrap_failed = false;
  long negative_pixels = 0;
  double time_s = 0;  // GS time: kept in the store, left out of study.json (it is not a result)
};

// Per configuration, made once on the calling thread: the screen source
// (which prints the plane warnings once) and the setup; the memory of
// `threads` workers checked.
struct PreparedConfig {
  ScreenStream stream;
  GsConfig gs;
};
std::vector<PreparedConfig> prepare_configs(const std::vector<StudyConfig>& configs, int threads);

// A worker's reconstructor, rebuilt only when the worker moves to another
// configuration (its transfer functions and FFT plans are reused within one).
class PointRunner {
 public:
  PointResult run(const std::vector<PreparedConfig>& configs, int config, int screen);

 private:
  int config_ = -1;
  std::unique_ptr<GsReconstructor> gs_;
};

}  // namespace nlcwfs::app
