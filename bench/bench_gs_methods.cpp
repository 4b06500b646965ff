// GS variants side by side (issue 9; docs/results.md, "GS loop variants"):
// the same seeded screens for every candidate; per method the mean loops, the
// screens not converged, the mean / median residual WFE (the paper's
// unwrapped metric, model/evaluate), the mean wrapped residual, the failed
// unwraps (unwrapped > 1.1 wrapped + 2 nm, issue 9's definition) and the
// frame cost in FFT passes (docs/architecture.md, "Cycle schedule": one
// propagation is 2 passes, so a loop over P planes is 2 (P + 1); a TIE start
// adds a forward and an inverse 2-D DCT, counted as 4 passes).
//
//   build/bench/bench_gs_methods [--config paper|default] [--oversample K]
//       [--screens S] [--seed SEED] [--fft kiss|fftw] [--unwrap cuts|ls]
//       [--cut-max L] [--verbose] [--method LABEL[:KEY[=VALUE],...]]...
//
// Method keys (model/gs.hpp, GsConfig): order=3210 (plane indices in loop
// order), whole (replace_whole_grid), pupamp (pupil_amplitude), relax=R
// (amplitude_relax), mom=B (momentum), amom=B (momentum_adaptive_max),
// hb=B (heavy_ball), gsstep (change_of_gs_step), start=tilt (start, the
// centroids' tilt), esc=Q (escape_ratio), escr=R (escape_relax), tol=T (the
// stopping tolerance in nm; without it 1 nm, bench::kIssue9Tol); tie: start
// from the transport-of-intensity phase of the near pair (this file, tie_phase).
// A label alone is the plain loop (GsConfig::plain_loop()).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/issue9_setup.hpp"
#include "model/constants.hpp"
#include "model/dct.hpp"
#include "model/evaluate.hpp"
#include "model/gs.hpp"
#include "model/measurement.hpp"
#include "model/metrics.hpp"
#include "model/pupil.hpp"
#include "model/sensor.hpp"
#include "model/unwrap_cuts.hpp"

using namespace nlcwfs;

namespace {

struct Options {
  std::string config = "paper";
  int oversample = 4;
  int screens = 100;
  std::uint64_t seed = 501;
  FftBackend fft = FftBackend::fftw;
  Unwrapper unwrapper = Unwrapper::branch_cuts;
  int cut_max = 0;  // 0: the phase-following cuts (the default); L >= 1: the length rule, up to L
  bool verbose = false;
  std::vector<std::string> methods;
};

// Transport of intensity from the near pair (planes 0 at -z, 1 at +z):
// -lap(phi) = k (I+ - I-) / (2 z I0) on the pixel grid, I0 the mean pupil
// intensity, solved with Neumann boundaries by the DCT (model/dct), zero mean.
Image tie_phase(const SensorSetup& s, const Image& i_minus, const Image& i_plus, double z, double i0) {
  const int n = s.grid.n;
  const double k = 2.0 * kPi / s.grid.wavelength;
  Image rhs = (i_plus - i_minus) * (k * s.grid.dx * s.grid.dx / (2.0 * z * i0));
  rhs -= rhs.mean();
  Dct2 dct(n, n);
  dct.forward(rhs);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double e = 4.0 - 2.0 * std::cos(kPi * a / n) - 2.0 * std::cos(kPi * b / n);
      rhs(a, b) = (a == 0 && b == 0) ? 0.0 : rhs(a, b) / e;
    }
  dct.inverse(rhs);
  return rhs;
}

struct Method {
  std::string label;
  GsConfig gs;
  bool tie = false;
};

Method parse_method(const std::string& spec, const GsConfig& base) {
  Method m{spec, base};
  const std::size_t colon = spec.find(':');
  if (colon == std::string::npos) return m;
  m.label = spec.substr(0, colon);
  std::string rest = spec.substr(colon + 1);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string item = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq), val = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (key == "order") {
      m.gs.order.clear();
      for (char ch : val) m.gs.order.push_back(ch - '0');
    } else if (key == "whole") m.gs.replace_whole_grid = true;
    else if (key == "pupamp") m.gs.pupil_amplitude = true;
    else if (key == "relax") m.gs.amplitude_relax = std::stod(val);
    else if (key == "mom") m.gs.momentum = std::stod(val);
    else if (key == "amom") m.gs.momentum_adaptive_max = std::stod(val);
    else if (key == "hb") m.gs.heavy_ball = std::stod(val);
    else if (key == "gsstep") m.gs.change_of_gs_step = true;
    else if (key == "tie") m.tie = true;
    else if (key == "start" && (val == "tilt" || val == "flat"))
      m.gs.start = val == "tilt" ? GsStart::centroid_tilt : GsStart::flat;
    else if (key == "esc") m.gs.escape_ratio = std::stod(val);
    else if (key == "escr") m.gs.escape_relax = std::stod(val);
    else if (key == "tol") m.gs.tol = std::stod(val) * 1e-9;
    else throw std::invalid_argument("method " + spec + ": unknown key '" + key + "'");
  }
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--verbose") {
      o.verbose = true;
      continue;
    }
    if (i + 1 >= argc) throw std::invalid_argument(a + ": needs a value (or is unknown)");
    const std::string v = argv[++i];
    if (a == "--config") o.config = v;
    else if (a == "--oversample") o.oversample = std::stoi(v);
    else if (a == "--screens") o.screens = std::stoi(v);
    else if (a == "--seed") o.seed = std::stoull(v);
    else if (a == "--fft") o.fft = parse_fft_backend(v);
    else if (a == "--unwrap" && (v == "cuts" || v == "ls"))
      o.unwrapper = v == "cuts" ? Unwrapper::branch_cuts : Unwrapper::least_squares;
    else if (a == "--cut-max") o.cut_max = std::stoi(v);
    else if (a == "--method") o.methods.push_back(v);
    else throw std::invalid_argument(a + " " + v + ": unknown option or value");
  }
  if (o.screens < 1) throw std::invalid_argument("screens = " + std::to_string(o.screens) + ": must be >= 1");
  if (o.methods.empty()) o.methods.push_back("baseline");
  return o;
}

int run(const Options& o) {
  double r0 = 0;
  const SensorSetup setup = bench::issue9_setup(o.config, r0);
  std::fprintf(stderr, "%s, K = %d: N = %d, crop %d, pupil %.1f px, r0 = %.4f m, %d screens from seed %llu\n",
               o.config.c_str(), o.oversample, setup.grid.n, setup.crop(), setup.diameter / setup.grid.dx, r0,
               o.screens, static_cast<unsigned long long>(o.seed));
  const std::vector<Measurement> screens = bench::issue9_screens(setup, r0, o.oversample, o.screens, o.seed, o.fft);

  // The methods are named against the plain loop ("baseline").
  GsConfig base = GsConfig::plain_loop();
  base.fft = o.fft;
  base.tol = bench::kIssue9Tol;
  const double loop_passes = 2.0 * double(setup.planes.size() + 1);
  std::printf("| method | mean loops | not converged in %d | WFE mean / median (nm) | wrapped mean (nm) | failed unwraps | FFT passes per frame |\n",
              base.max_iter);
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const std::string& spec : o.methods) {
    const Method method = parse_method(spec, base);
    const GsReconstructor gs(setup, method.gs);
    double loops = 0, wrapped = 0, passes = 0;
    int not_converged = 0, failed_unwraps = 0;
    std::vector<double> wfe;
    for (int s = 0; s < o.screens; ++s) {
      const Measurement& m = screens[std::size_t(s)];
      Field start;
      if (method.tie) {
        const double i0 = m.intensities[0].sum() / double(count(gs.pupil()));
        const Image ph = tie_phase(setup, m.intensities[0], m.intensities[1], setup.planes[1], i0);
        start = pupil_field(setup, gs.pupil().select(ph, 0.0));
      }
      const GsResult r = gs.run(m.intensities, method.tie ? &start : nullptr, &m.true_phase);
      const Score sc = score_reconstruction(setup, r, m, o.unwrapper, o.cut_max);
      const bool failed = sc.rms_wfe_nm > 1.1 * sc.rms_wfe_wrapped_nm + 2.0;
      loops += r.iterations;
      not_converged += !r.converged;
      failed_unwraps += failed;
      wfe.push_back(sc.rms_wfe_nm);
      wrapped += sc.rms_wfe_wrapped_nm;
      passes += loop_passes * r.iterations + (method.tie ? 4.0 : 0.0);
      if (o.verbose)
        std::fprintf(stderr, "%s seed %llu: %d loops%s, %.2f nm (wrapped %.2f)%s\n", method.label.c_str(),
                     static_cast<unsigned long long>(o.seed + s), r.iterations, r.converged ? "" : " (not converged)",
                     sc.rms_wfe_nm, sc.rms_wfe_wrapped_nm, failed ? " FAILED UNWRAP" : "");
    }
    const double n = o.screens;
    double mean = 0;
    for (double v : wfe) mean += v / n;
    std::printf("| %s | %.2f | %d | %.2f / %.2f | %.2f | %d | %.1f |\n", method.label.c_str(), loops / n,
                not_converged, mean, median(wfe), wrapped / n, failed_unwraps, passes / n);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_gs_methods: %s\n", e.what());
    return 2;
  }
}
