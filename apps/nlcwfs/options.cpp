// The shared sensor and output flags (options.hpp), each with its kind and
// range (typed_flags.hpp); what they build is in sensor_setup.cpp.
#include "apps/nlcwfs/options.hpp"

#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {
namespace {

bool even_or_zero(long long v) { return v == 0 || (v >= 8 && v % 2 == 0); }
bool detector_side(long long v) { return v == -1 || v == 0 || (v >= 2 && v % 2 == 0); }

}  // namespace

void add_sensor_flags(CLI::App* c, SensorOptions& o) {
  add_real(c, "--diameter", o.diameter, "Pupil diameter D, m", Bounds::positive());
  add_real(c, "--wavelength", o.wavelength, "Wavelength, m", Bounds::positive());
  add_real(c, "--dr0", o.d_r0, "D / r0", Bounds::positive());
  add_real(c, "--px-per-r0", o.px_per_r0, "Detector pixels per r0", Bounds::positive());
  add_integer(c, "--n", o.n, "Grid size N (0: from the design calculator)", 0, kMaxGrid, even_or_zero,
              "0 (the design's grid) or an even number from 8 to " + std::to_string(kMaxGrid));
  add_list(c, "--planes", o.planes,
           "Plane distances z in m, comma-separated, in loop order (default: +Z_far,-Z_far,+Z_near,-Z_near)",
           Bounds::any());
  add_integer(c, "--detector", o.detector_px, "Detector crop side in px (-1: design, 0: whole grid)", -1, kMaxGrid,
              detector_side, "-1 (the design's crop), 0 (the whole grid) or an even number of px up to n");
  add_integer(c, "--oversample", o.oversample, "Truth oversampling K (1-16)", 1, 16);
  add_integer(c, "--screens", o.screens, "Number of phase screens", 1, kMaxScreens);
  add_seed(c, "--seed", o.seed, "Seed of screen 0 (screen s uses seed + s)");
  add_real(c, "--photons", o.photons, "Photons in the pupil, all planes together",
           {kMinPhotons, kMaxPhotons, false});
  c->add_flag("--poisson", o.poisson, "Add photon noise");
  add_real(c, "--read-noise", o.read_noise, "Gaussian read noise, e- RMS", Bounds::at_least(0.0));
  add_real(c, "--tol", o.tol, "GS tolerance: RMS wavefront change, m", Bounds::at_least(0.0));
  add_integer(c, "--max-iter", o.max_iter, "GS maximum iterations", 1, 100000);
  add_text(c, "--pupil-amplitude", o.pupil_amplitude,
           "GS: reset the pupil amplitude every loop, on or off (off with --relax 1 --escape-ratio 0 --start flat: "
           "the plain loop)");
  add_real(c, "--relax", o.relax, "GS: relaxation r of the amplitude replacement |U| + r (A - |U|), in (0, 2)",
           Bounds::positive(2.0));
  add_text(c, "--start", o.start,
           "GS: start phase, tilt (the default: the tilt of the planes' intensity centroids) or flat");
  add_real(c, "--escape-ratio", o.escape_ratio,
           "GS: run a loop at --escape-relax when the last change fell by less than this factor (0: off; "
           "the fixed engine and cosim take 2^(-s/2): 1, 0.7071, 0.5, 0.3536, ...)",
           Bounds::at_least(0.0, 10.0));
  add_real(c, "--escape-relax", o.escape_relax, "GS: the relaxation of an escape loop, in (0, 2)",
           Bounds::positive(2.0));
  add_text(c, "--fft", o.fft, "FFT backend: kiss or fftw");
  add_real(c, "--L0", o.L0, "Outer scale, m (0: Kolmogorov)", Bounds::at_least(0.0));
  add_real(c, "--l0", o.l0, "Inner scale, m (0: none)", Bounds::at_least(0.0));
  add_memory_flag(c);
}

void add_output_flags(CLI::App* c, OutputOptions& o, const std::string& out_help) {
  c->add_flag("--json", o.json, "Print the results as JSON on stdout");
  add_text(c, "--out", o.out, out_help);
}

}  // namespace nlcwfs::app
