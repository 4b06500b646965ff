// The sensor flags that several subcommands share, and what they build: the
// design, the sensor setup, the GS configuration. Defaults are the main job's
// built-in configuration: D = 0.5 m, lambda = 532 nm, D/r0 = 8, 4 px per r0,
// truth at 4x oversampling, symmetric four planes from the design calculator
// (far planes first), the GS loop with the pupil amplitude reset and the
// relaxed replacement (model/gs.hpp), one seeded screen.
//
// Each flag is range-checked when it is parsed (typed_flags.hpp); what the
// flags build together (r0, the plane distances, the pitch, the grid) is
// checked by design() and setup(), and a bad result is named by the flags it
// came from (docs/usage.md, "Limits").
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "apps/nlcwfs/strict_number.hpp"
#include "model/design.hpp"
#include "model/fft.hpp"
#include "model/gs.hpp"
#include "model/noise.hpp"
#include "model/phase_screen.hpp"
#include "model/sensor.hpp"

namespace nlcwfs::app {

// The largest grid side of simulate, reconstruct, run, study, compare.
constexpr int kMaxGrid = 8192;
constexpr int kMaxScreens = 100000;
// Photons in the pupil: beyond these the field's energies (products of two
// sums of |U|^2) leave the range of a double, and the Strehl would be NaN.
constexpr double kMinPhotons = 1e-30, kMaxPhotons = 1e30;
// The Poisson generator's largest mean (model/random.hpp).
constexpr double kMaxPoissonPhotons = 4503599627370496.0;  // 2^52

// The FFT backend by default: FFTW when this build has it (faster; its plans
// are kept as wisdom so runs repeat bit for bit, model/fft.hpp), else KISS.
#ifdef NLCWFS_HAVE_FFTW
constexpr const char* kDefaultFft = "fftw";
#else
constexpr const char* kDefaultFft = "kiss";
#endif

struct SensorOptions {
  double diameter = 0.5;
  double wavelength = 532e-9;
  double d_r0 = 8.0;
  double px_per_r0 = 4.0;
  int n = 0;                    // 0: from the design calculator
  std::string planes;           // comma-separated z in m; empty: the design's symmetric four
  int detector_px = -1;         // -1: the design's crop; 0: whole grid
  int oversample = 4;
  int screens = 1;
  std::uint64_t seed = 1;
  double photons = 1e7;
  bool poisson = false;
  double read_noise = 0.0;
  double tol = GsConfig::kDefaultTol;         // GsConfig::tol, m
  int max_iter = 20;
  std::string pupil_amplitude = "on";         // GsConfig::pupil_amplitude: on or off
  double relax = GsConfig::kDefaultRelax;     // GsConfig::amplitude_relax, in (0, 2)
  std::string start = "tilt";                 // GsConfig::start: flat or tilt (the default)
  double escape_ratio = GsConfig{}.escape_ratio;  // GsConfig::escape_ratio, 0 (off) or in (0, 10]
  double escape_relax = GsConfig{}.escape_relax;  // GsConfig::escape_relax, in (0, 2)
  std::string fft = kDefaultFft;
  double L0 = 0.0;              // 0: Kolmogorov
  double l0 = 0.0;

  // Everything the options build, validated.
  DesignInput design_input() const;  // the optics flags, unchecked (design() checks them)
  Design design() const;
  SensorSetup setup() const;
  GsConfig gs() const;
  NoiseModel noise(int screen) const;
  ScreenParams screen_params() const;  // on the oversampled grid
  std::uint64_t screen_seed(int screen) const { return seed + std::uint64_t(screen); }
};

// Output options every subcommand has.
struct OutputOptions {
  bool json = false;
  std::string out;
};

void add_sensor_flags(CLI::App* cmd, SensorOptions& o);
void add_output_flags(CLI::App* cmd, OutputOptions& o, const std::string& out_help);

}  // namespace nlcwfs::app
