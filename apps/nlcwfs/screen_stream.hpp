// A run's screens one at a time (docs/usage.md, "Memory"): simulated from the
// sensor flags or read from a simulation folder, handed out in order and
// written as they come, so that the memory of simulate, reconstruct and run
// does not grow with --screens. SimulationWriter and ReconstructionWriter
// write the folder's files screen by screen (the cubes through
// io::CubeWriter), with the same bytes as writing them at the end would.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "apps/io/fits.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/output_folder.hpp"
#include "model/evaluate.hpp"
#include "model/measurement.hpp"

namespace nlcwfs::app {

struct ScreenStream {
  SensorSetup setup;
  bool has_truth = true;
  int count = 0;
  // Screen s (called for s = 0, 1, ... in order), its seed in *seed.
  std::function<Measurement(int s, std::uint64_t* seed)> screen;
  // screen may be called from several threads at once and in any order (a
  // simulated screen depends on s alone; a folder is read in order).
  bool any_order = false;
};

// The measurement of screen s of a run from its fine-grid phase (rad, on
// fine_grid(setup, o.oversample)): the flags' FFT and screen s's noise.
Measurement measure_screen(const SensorOptions& o, const SensorSetup& setup, const Image& fine_phase, int s);

// The design's and the propagation's warnings for the flags' setup, each once
// (they depend on |z| only).
std::vector<std::string> sensor_warnings(const SensorOptions& o, const SensorSetup& setup);

// Refuses intensities that hold no light (else the loop ends in a division
// by a zero energy, far from the input); `source` names them in the message.
void check_light(const std::vector<Image>& intensities, const std::string& source);

// Screens simulated from the flags (seeds seed + s); prints the plane warnings.
ScreenStream simulated_stream(const SensorOptions& o);

// The screens of a folder written by simulate: every header checked first
// (screen_header.hpp), then the pixels read screen by screen.
ScreenStream folder_stream(const std::string& folder);

// intensities_sNNN.fits per screen, true_phase.fits (S, N, N) plane by plane.
class SimulationWriter {
 public:
  SimulationWriter(const OutputFolder& out, const SensorSetup& s, int screens, int oversample);
  void add(int s, const Measurement& m, std::uint64_t seed);
  void commit();

 private:
  const OutputFolder& out_;
  SensorSetup setup_;
  int oversample_;
  std::unique_ptr<io::CubeWriter> truth_;
};

// reconstructed_phase.fits, and with truth unwrapped_phase.fits and
// residual_phase.fits, plane by plane.
class ReconstructionWriter {
 public:
  ReconstructionWriter(const OutputFolder& out, const SensorSetup& s, int screens, bool has_truth);
  void add(const GsResult& r, const Score* score);
  void commit();

 private:
  std::unique_ptr<io::CubeWriter> phase_, unwrapped_, residual_;
};

}  // namespace nlcwfs::app
