// The plane order on both engines (issue 9; docs/results.md, "GS loop
// variants"): the one candidate the fixed-point kernel runs without a change,
// since it visits the planes in the order of its transfer tables and
// intensity frames (hls/params.hpp). Each order permutes the setup's planes
// and the measured frames alike (so a0 comes from the order's first plane),
// then runs the double GsReconstructor and the C model (hls/host) on the
// same screens and scores both with score_reconstruction. Per order and
// engine: mean loops, not converged, mean / median WFE, failed unwraps
// (issue 9's definition), and for the C model the clocks it counted per
// frame. --pupamp and --relax r run the kernel's GS variants (the pupil
// amplitude reset to a0, the relaxed replacement; hls/relax.hpp) on both
// engines; the rows then name them after the order. --escape Q runs the
// escape relaxation on both (GsConfig::escape_ratio; the kernel's word is a
// shift, so Q = 2^(-s/2): 1, 0.7071, 0.5, ...).
//
//   build/bench/bench_hls_plane_order [--config paper|default] [--oversample K]
//       [--screens S] [--seed SEED] [--fft kiss|fftw] [--order 0123]...
//       [--pupamp on|off] [--relax R] [--escape Q] [--escape-relax R]
//       [--outliers on|off] [--max-iter M] [--tol NM]... [--stall Q]...
// --tol (nm, repeatable; default 1) runs every order at each tolerance on
// both engines (the stopping rule, docs/results.md "The stopping rule").
// --stall Q (repeatable) adds rows that also stop when the metric fails to
// fall by the factor Q (GsConfig::stall_ratio; the kernel does not have the
// rule, so its rows are the kernel cut at the loop where the rule, applied
// to the metrics the kernel streamed, would stop it: stall_cut below).
// --outliers on lists on stderr every screen where the fixed WFE exceeds the
// double one by more than max(0.5 nm, 5%), with both loop counts.
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/issue9_setup.hpp"
#include "hls/host/host.hpp"
#include "model/evaluate.hpp"
#include "model/gs.hpp"

using namespace nlcwfs;

namespace {

struct Options {
  std::string config = "paper";
  int oversample = 4, screens = 100;
  std::uint64_t seed = 501;
  FftBackend fft = FftBackend::fftw;
  std::vector<std::string> orders;
  bool pupamp = false;
  double relax = 1.0;
  double escape = 0.0;  // GsConfig::escape_ratio (0: off); the kernel takes q = 2^(-s/2)
  double escape_relax = GsConfig{}.escape_relax;
  bool outliers = false;
  int max_iter = 20;
  std::vector<double> tols_nm;
  std::vector<double> stalls = {0.0};  // 0: the tolerance alone
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(a + ": needs a value (or is unknown)");
    const std::string v = argv[++i];
    if (a == "--config") o.config = v;
    else if (a == "--oversample") o.oversample = std::stoi(v);
    else if (a == "--screens") o.screens = std::stoi(v);
    else if (a == "--seed") o.seed = std::stoull(v);
    else if (a == "--fft") o.fft = parse_fft_backend(v);
    else if (a == "--order") o.orders.push_back(v);
    else if (a == "--pupamp" && (v == "on" || v == "off")) o.pupamp = v == "on";
    else if (a == "--relax") o.relax = std::stod(v);
    else if (a == "--escape") o.escape = std::stod(v);
    else if (a == "--escape-relax") o.escape_relax = std::stod(v);
    else if (a == "--outliers" && (v == "on" || v == "off")) o.outliers = v == "on";
    else if (a == "--max-iter") o.max_iter = std::stoi(v);
    else if (a == "--tol") o.tols_nm.push_back(std::stod(v));
    else if (a == "--stall") o.stalls.push_back(std::stod(v));
    else throw std::invalid_argument(a + " " + v + ": unknown option");
  }
  if (o.screens < 1) throw std::invalid_argument("screens = " + std::to_string(o.screens) + ": must be >= 1");
  if (o.orders.empty()) o.orders = {"0123", "3210"};
  if (o.tols_nm.empty()) o.tols_nm = {bench::kIssue9Tol * 1e9};
  for (double t : o.tols_nm)
    if (!(t >= 0.0 && t < 1e6)) throw std::invalid_argument("tol = " + format_g(t) + " nm: must be in [0, 1e6)");
  for (std::size_t i = 1; i < o.stalls.size(); ++i)
    if (!(o.stalls[i] > 0.0 && o.stalls[i] <= 10.0))
      throw std::invalid_argument("stall = " + format_g(o.stalls[i]) + ": must be in (0, 10]");
  return o;
}

// The plane indices of an order string, checked against P planes.
std::vector<int> order_of(const std::string& s, int p) {
  std::vector<int> k;
  std::vector<bool> seen(std::size_t(p), false);
  for (char ch : s) {
    const int i = ch - '0';
    if (i < 0 || i >= p || seen[std::size_t(i)])
      throw std::invalid_argument("order " + s + ": give each plane index 0.." + std::to_string(p - 1) + " once");
    seen[std::size_t(i)] = true;
    k.push_back(i);
  }
  if (int(k.size()) != p) throw std::invalid_argument("order " + s + ": needs " + std::to_string(p) + " planes");
  return k;
}

// The loop the stall rule stops at (1-based), from the metrics of a run that
// used the tolerance alone: the first loop k >= 2 whose metric exceeds q times
// the one before, unless the tolerance stopped the run first (GsConfig::
// stall_ratio). 0: the rule never fires.
int stall_cut(const std::vector<double>& change_m, double q) {
  for (std::size_t k = 1; k < change_m.size(); ++k)
    if (change_m[k] > q * change_m[k - 1]) return int(k) + 1;
  return 0;
}

struct Tally {
  double loops = 0, cycles = 0;
  int not_converged = 0, stalled = 0, failed = 0, passes_per_loop = 0;
  std::vector<double> wfe;
  void add(const Score& s, int iterations, bool converged, bool stall) {
    loops += iterations;
    not_converged += !converged && !stall;
    stalled += stall;
    failed += s.rms_wfe_nm > 1.1 * s.rms_wfe_wrapped_nm + 2.0;
    wfe.push_back(s.rms_wfe_nm);
  }
  void print(const std::string& order, const char* engine) const {
    const double n = double(wfe.size());
    double mean = 0;
    for (double v : wfe) mean += v / n;
    std::vector<double> w = wfe;
    std::sort(w.begin(), w.end());
    const std::size_t m = w.size();
    const double median = m % 2 ? w[m / 2] : 0.5 * (w[m / 2 - 1] + w[m / 2]);
    std::printf("| %s | %s | %.2f | %d | %d | %.2f / %.2f | %d | %.1f | %s |\n", order.c_str(), engine, loops / n,
                not_converged, stalled, mean, median, failed, passes_per_loop * loops / n,
                cycles > 0 ? std::to_string(static_cast<long long>(cycles / n)).c_str() : "-");
  }
};

int run(const Options& o) {
  double r0 = 0;
  const SensorSetup setup = bench::issue9_setup(o.config, r0);
  const std::vector<Measurement> screens = bench::issue9_screens(setup, r0, o.oversample, o.screens, o.seed, o.fft);
  std::fprintf(stderr, "%s, K = %d, N = %d, %d screens from seed %llu\n", o.config.c_str(), o.oversample,
               setup.grid.n, o.screens, static_cast<unsigned long long>(o.seed));
  GsConfig cfg = GsConfig::plain_loop();  // --pupamp and --relax choose the variants
  cfg.fft = o.fft;
  cfg.pupil_amplitude = o.pupamp;
  cfg.amplitude_relax = o.relax;
  cfg.escape_ratio = o.escape;
  cfg.escape_relax = o.escape_relax;
  cfg.max_iter = o.max_iter;
  cfg.validate();
  std::string variants;
  if (o.pupamp) variants += ",pupamp";
  if (o.relax != 1.0) variants += ",relax=" + format_g(o.relax);
  if (o.escape != 0.0) variants += ",esc=" + format_g(o.escape) + "/" + format_g(o.escape_relax);
  const int passes_per_loop = 2 * (int(setup.planes.size()) + 1);  // hls/cycles.hpp, iteration
  std::printf("| method | engine | mean loops | not converged in %d | stalled | WFE mean / median (nm) | failed unwraps | FFT passes per frame (mean) | C model clocks per frame (mean) |\n",
              cfg.max_iter);
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& os : o.orders) {
    const std::vector<int> k = order_of(os, int(setup.planes.size()));
    SensorSetup s = setup;
    for (std::size_t i = 0; i < k.size(); ++i) s.planes[i] = setup.planes[std::size_t(k[i])];
    for (double tol_nm : o.tols_nm) {
      GsConfig ct = cfg;
      ct.tol = tol_nm * 1e-9;
      std::vector<GsReconstructor> gs;  // one per stall ratio
      for (double q : o.stalls) {
        GsConfig cq = ct;
        cq.stall_ratio = q;
        gs.emplace_back(s, cq);
      }
      std::vector<Tally> d(o.stalls.size()), f(o.stalls.size());
      for (Tally& t : d) t.passes_per_loop = passes_per_loop;
      for (Tally& t : f) t.passes_per_loop = passes_per_loop;
      std::uint64_t seed = o.seed;
      for (const Measurement& m : screens) {
        std::vector<Image> frames;
        for (int i : k) frames.push_back(m.intensities[std::size_t(i)]);
        const hls::FixedOutcome fo = hls::reconstruct_fixed(s, ct, frames);
        if (fo.saturations > 0 || fo.detector_saturations > 0)
          std::fprintf(stderr, "order %s: %ld saturations, %ld detector clamps\n", os.c_str(), fo.saturations,
                       fo.detector_saturations);
        for (std::size_t j = 0; j < o.stalls.size(); ++j) {
          const GsResult rd = gs[j].run(frames);
          const Score sd = score_reconstruction(s, rd, m);
          d[j].add(sd, rd.iterations, rd.converged, rd.stalled);
          // The kernel's first c loops do not depend on max_iter, so the
          // kernel cut at c loops is the kernel with the rule.
          const int cut = j == 0 ? 0 : stall_cut(fo.change_m, o.stalls[j]);
          // At the loop the tolerance stops, the tolerance wins (as in model/gs.cpp).
          const bool stall = cut > 0 && (cut < fo.iterations || !fo.converged);
          hls::FixedOutcome fc;
          if (stall && cut < fo.iterations) {
            GsConfig cc = ct;
            cc.max_iter = cut;
            fc = hls::reconstruct_fixed(s, cc, frames);
          }
          const hls::FixedOutcome& fr = stall && cut < fo.iterations ? fc : fo;
          const Score sf = score_reconstruction(s, hls::as_gs_result(fr), m);
          f[j].add(sf, fr.iterations, fr.converged, stall);
          f[j].cycles += double(fr.cycles);
          if (o.outliers && sf.rms_wfe_nm > sd.rms_wfe_nm + std::max(0.5, 0.05 * sd.rms_wfe_nm))
            std::fprintf(stderr, "order %s tol %g stall %g seed %llu: double %.2f nm in %d loops%s, fixed %.2f nm in %d loops%s\n",
                         os.c_str(), tol_nm, o.stalls[j], static_cast<unsigned long long>(seed), sd.rms_wfe_nm,
                         rd.iterations, rd.converged ? "" : " (not converged)", sf.rms_wfe_nm, fr.iterations,
                         fr.converged ? "" : " (not converged)");
        }
        ++seed;
      }
      for (std::size_t j = 0; j < o.stalls.size(); ++j) {
        std::string name = os + variants + ",tol=" + format_g(tol_nm);
        if (o.stalls[j] > 0) name += ",stall=" + format_g(o.stalls[j]);
        d[j].print(name, "double");
        f[j].print(name, "fixed (C model)");
      }
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_hls_plane_order: %s\n", e.what());
    return 2;
  }
}
