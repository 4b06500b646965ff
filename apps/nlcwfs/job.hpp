// The work shared by simulate, reconstruct and run: simulating screens,
// writing and reading a simulation folder, reconstructing every screen and
// summarising the metrics.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/io/fits.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/output_folder.hpp"
#include "model/evaluate.hpp"
#include "model/measurement.hpp"

namespace nlcwfs::app {

struct Simulation {
  SensorSetup setup;
  std::vector<Measurement> screens;
  std::vector<std::uint64_t> seeds;
  bool has_truth = true;
};

// Screens s = 0..S-1 with seeds seed + s; shows progress on a terminal.
Simulation simulate_screens(const SensorOptions& o);

// Header cards that describe a setup (read back by read_simulation).
std::vector<io::Card> setup_cards(const SensorSetup& s);

// intensities_sNNN.fits (P, N, N) per screen, true_phase.fits (S, N, N).
void write_simulation(const OutputFolder& out, const Simulation& sim, int oversample);

// A folder written by write_simulation (true_phase.fits optional).
Simulation read_simulation(const std::string& folder);

// What the fixed-point engine (engine.hpp) reports for a screen beyond its
// GsResult: the kernel's sticky saturation count, the detector words clamped
// at 65535, and the clocks the C model counted for the frame.
struct FixedStatus {
  long saturations = 0;
  long detector_saturations = 0;
  long long cycles = 0;
  long long cycles_model = 0;  // the cycle model's figure (hls/cycles.hpp)
  double gain = 0;             // detector words per photon
};

struct Reconstruction {
  std::string engine = "double";  // "double" (model/) or "fixed" (hls/)
  std::vector<GsResult> results;
  std::vector<Score> scores;       // empty without truth
  std::vector<FixedStatus> fixed;  // engine "fixed": one per screen; else empty
  int data_bits = 0, coef_bits = 0, cordic_iters = 0;  // engine "fixed": the kernel's widths
};

// initial: optional starting pupil field for every screen (else flat phase).
// progress_label empty: no progress line.
Reconstruction reconstruct_screens(const Simulation& sim, const GsConfig& gs, const Field* initial = nullptr,
                                   const std::string& progress_label = "reconstructing screen");

// The starting field from a phase FITS image (rad, N x N): the pupil
// amplitude of the setup with that phase, zero outside the pupil.
Field initial_field(const SensorSetup& setup, const std::string& phase_fits);

// Metrics as the --json contract gives them: means over screens, per_screen.
// Engine "fixed" adds saturations and detector_saturations (totals over the
// screens), cycles and cycles_model (means per frame) and the widths.
nlohmann::json metrics_json(const Simulation& sim, const Reconstruction& rec);

// FITS of the reconstruction, metrics.json and the PNG pictures.
void write_reconstruction(const OutputFolder& out, const Simulation& sim, const Reconstruction& rec,
                          const nlohmann::json& metrics);

// metrics.json and the PNG pictures (screen 0's images and every screen's
// convergence), for a run whose FITS were written as it went (screen_stream.hpp).
void write_results(const OutputFolder& out, const Simulation& sim, const Reconstruction& rec,
                   const nlohmann::json& metrics);

// A short table on stdout.
void print_summary(const Simulation& sim, const nlohmann::json& metrics);

std::string screen_file(const std::string& stem, int s);

}  // namespace nlcwfs::app
