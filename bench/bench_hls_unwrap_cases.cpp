// The unwrapper on stored reconstructions (issue 9's unwrapping target;
// docs/results.md, "Unwrapping"). Runs the product's GS method (planes far
// first, order 3210 of the bench indices; pupil amplitude reset; relax 1.2,
// as bench_hls_plane_order --order 3210 --pupamp on --relax 1.2, at its
// tol 1 nm, bench::kIssue9Tol) on both engines once, keeps their wrapped
// phases in a cache file, then scores each cut rule on the same phases, so a rule can be measured without re-running
// GS. --method plain runs the plain loop in the bench order 0123 instead
// (bench_gs_methods' baseline, whose stagnated screens hold many residues).
// Per rule and engine: failed unwraps (issue 9's definition: unwrapped
// residual above 1.1 x wrapped + 2 nm), mean / median unwrapped WFE, and the
// screens whose unwrapped WFE differs between the rules.
//
//   build/bench/bench_hls_unwrap_cases [--config paper|default] [--oversample K]
//       [--screens S] [--seed SEED] [--method product|plain] [--cache FILE] [--show I]
// --cache FILE: read the phases from FILE if it holds this run's (config,
// K, screens, seed), else run GS and write them there. --show I prints the
// residues of screen I (0-based) of the double engine, with the wrapped
// differences around each.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/issue9_setup.hpp"
#include "hls/host/host.hpp"
#include "model/constants.hpp"
#include "model/evaluate.hpp"
#include "model/gs.hpp"
#include "model/metrics.hpp"
#include "model/pupil.hpp"
#include "model/unwrap_cuts.hpp"

using namespace nlcwfs;

namespace {

struct Options {
  std::string config = "default";
  int oversample = 4, screens = 100;
  std::uint64_t seed = 501;
  std::string cache;
  int show = -1;
  bool plain = false;  // --method plain: the plain loop in the bench order 0123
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
    else if (a == "--cache") o.cache = v;
    else if (a == "--show") o.show = std::stoi(v);
    else if (a == "--method" && (v == "product" || v == "plain")) o.plain = v == "plain";
    else throw std::invalid_argument(a + " " + v + ": unknown option");
  }
  if (o.screens < 1) throw std::invalid_argument("screens = " + std::to_string(o.screens) + ": must be >= 1");
  return o;
}

// One screen: the truth and each engine's wrapped phase.
struct Case {
  Image truth, phase[2];
};

std::string key_of(const Options& o) {
  return o.config + (o.plain ? " plain " : " ") + std::to_string(o.oversample) + " " + std::to_string(o.screens) + " " +
         std::to_string(o.seed);
}

void write_image(std::ofstream& f, const Image& a) {
  f.write(reinterpret_cast<const char*>(a.data()), std::streamsize(sizeof(double) * std::size_t(a.size())));
}

bool read_image(std::ifstream& f, Image& a, int n) {
  a.resize(n, n);
  f.read(reinterpret_cast<char*>(a.data()), std::streamsize(sizeof(double) * std::size_t(a.size())));
  return bool(f);
}

bool load(const Options& o, int n, std::vector<Case>& cases) {
  std::ifstream f(o.cache, std::ios::binary);
  std::string key;
  if (!f || !std::getline(f, key) || key != key_of(o)) return false;
  cases.assign(std::size_t(o.screens), {});
  for (Case& c : cases)
    if (!read_image(f, c.truth, n) || !read_image(f, c.phase[0], n) || !read_image(f, c.phase[1], n)) return false;
  return true;
}

std::vector<Case> run_gs(const Options& o, const SensorSetup& s, const std::vector<Measurement>& screens) {
  GsConfig cfg = o.plain ? GsConfig::plain_loop() : GsConfig{};  // product: pupil amplitude reset, relax 1.2
  cfg.fft = FftBackend::fftw;
  cfg.tol = bench::kIssue9Tol;
  const GsReconstructor gs(s, cfg);
  std::vector<Case> cases;
  for (const Measurement& m : screens) {
    std::vector<Image> frames;
    for (int i = 0; i < 4; ++i) frames.push_back(m.intensities[std::size_t(o.plain ? i : 3 - i)]);
    Case c;
    c.truth = m.true_phase;
    c.phase[0] = gs.run(frames).phase;
    c.phase[1] = hls::as_gs_result(hls::reconstruct_fixed(s, cfg, frames)).phase;
    cases.push_back(c);
  }
  if (!o.cache.empty()) {
    std::ofstream f(o.cache, std::ios::binary);
    f << key_of(o) << "\n";
    for (const Case& c : cases) {
      write_image(f, c.truth);
      write_image(f, c.phase[0]);
      write_image(f, c.phase[1]);
    }
    if (!f) throw std::runtime_error("cache " + o.cache + ": write failed");
  }
  return cases;
}

// The rules compared: the old default (length, L = 1) and the new.
struct Rule {
  std::string name;
  CutOptions opt;
};

std::vector<Rule> rules() {
  std::vector<Rule> r;
  CutOptions length;
  length.cost = CutCost::length;
  r.push_back({"length, L = 1 (old default)", length});
  for (double c : {1.0, 0.75, 0.5, 1.5}) {
    CutOptions phase;
    phase.max_cost = c;
    r.push_back({"phase, max cost " + format_g(c), phase});
  }
  return r;
}

void show(const Image& w, const Mask& pupil) {
  const Eigen::ArrayXXi q = residues(w, pupil);
  for (Eigen::Index r = 0; r < q.rows(); ++r)
    for (Eigen::Index c = 0; c < q.cols(); ++c) {
      if (q(r, c) == 0) continue;
      std::printf("residue %+d at loop (%ld, %ld); wrapped differences / pi, x then y, rows %ld..%ld:\n", q(r, c),
                  long(r), long(c), long(r - 2), long(r + 3));
      for (Eigen::Index rr = std::max<Eigen::Index>(r - 2, 0); rr <= std::min<Eigen::Index>(r + 3, w.rows() - 1);
           ++rr) {
        std::printf("  row %3ld x:", long(rr));
        for (Eigen::Index cc = std::max<Eigen::Index>(c - 3, 0); cc <= std::min<Eigen::Index>(c + 3, w.cols() - 2);
             ++cc)
          std::printf(pupil(rr, cc) && pupil(rr, cc + 1) ? " %+5.2f" : "     .",
                      wrap_phase(w(rr, cc + 1) - w(rr, cc)) / kPi);
        std::printf("   y:");
        for (Eigen::Index cc = std::max<Eigen::Index>(c - 3, 0); cc <= std::min<Eigen::Index>(c + 3, w.cols() - 1);
             ++cc)
          std::printf(rr + 1 < w.rows() && pupil(rr, cc) && pupil(rr + 1, cc) ? " %+5.2f" : "     .",
                      rr + 1 < w.rows() ? wrap_phase(w(rr + 1, cc) - w(rr, cc)) / kPi : 0.0);
        std::printf("\n");
      }
    }
}

int run(const Options& o) {
  double r0 = 0;
  const SensorSetup base = bench::issue9_setup(o.config, r0);
  SensorSetup s = base;  // product: planes far first, the bench's order 3210
  if (!o.plain)
    for (int i = 0; i < 4; ++i) s.planes[std::size_t(i)] = base.planes[std::size_t(3 - i)];
  std::vector<Case> cases;
  if (o.cache.empty() || !load(o, s.grid.n, cases))
    cases = run_gs(o, s, bench::issue9_screens(base, r0, o.oversample, o.screens, o.seed, FftBackend::fftw));
  const Mask pupil = circular_mask(s.grid, s.diameter), inner = inner_pupil(s.grid, s.diameter);
  const double lambda = s.grid.wavelength;
  std::fprintf(stderr, "%s, K = %d, N = %d, %d screens from seed %llu\n", o.config.c_str(), o.oversample, s.grid.n,
               o.screens, static_cast<unsigned long long>(o.seed));
  if (o.show >= 0 && o.show < o.screens) show(cases[std::size_t(o.show)].phase[0], pupil);

  const std::vector<Rule> rs = rules();
  const char* engines[2] = {"double", "fixed (C model)"};
  // wfe[rule][engine][screen]
  std::vector<std::vector<std::vector<double>>> wfe(rs.size(), std::vector<std::vector<double>>(2));
  std::vector<double> wrapped[2];
  for (int e = 0; e < 2; ++e)
    for (const Case& c : cases) wrapped[e].push_back(rad_to_nm(rms_wrapped_piston_removed(c.phase[e], c.truth, inner), lambda));
  std::printf("| rule | engine | failed unwraps | WFE mean / median (nm) |\n|---|---|---|---|\n");
  for (std::size_t k = 0; k < rs.size(); ++k)
    for (int e = 0; e < 2; ++e) {
      int failed = 0;
      double mean = 0;
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const Image u = unwrap_cuts(cases[i].phase[e], pupil, rs[k].opt);
        const double v = rad_to_nm(rms_piston_removed(u, cases[i].truth, inner), lambda);
        wfe[k][std::size_t(e)].push_back(v);
        failed += v > 1.1 * wrapped[e][i] + 2.0;
        mean += v / double(cases.size());
      }
      std::vector<double> w = wfe[k][std::size_t(e)];
      std::sort(w.begin(), w.end());
      const std::size_t m = w.size();
      const double median = m % 2 ? w[m / 2] : 0.5 * (w[m / 2 - 1] + w[m / 2]);
      std::printf("| %s | %s | %d | %.2f / %.2f |\n", rs[k].name.c_str(), engines[e], failed, mean, median);
    }
  // Screens where a rule other than the first changes the WFE.
  for (std::size_t k = 1; k < rs.size(); ++k)
    for (int e = 0; e < 2; ++e)
      for (std::size_t i = 0; i < cases.size(); ++i)
        if (std::abs(wfe[k][std::size_t(e)][i] - wfe[0][std::size_t(e)][i]) > 0.005) {
          CutStats a, b;
          unwrap_cuts(cases[i].phase[e], pupil, rs[0].opt, &a);
          unwrap_cuts(cases[i].phase[e], pupil, rs[k].opt, &b);
          std::fprintf(stderr,
                       "seed %llu %s: %s %.2f nm (%d cut edges), %s %.2f nm (%d cut edges), wrapped %.2f nm, "
                       "%d residues\n",
                       static_cast<unsigned long long>(o.seed + i), engines[e], rs[0].name.c_str(),
                       wfe[0][std::size_t(e)][i], a.cut_edges, rs[k].name.c_str(), wfe[k][std::size_t(e)][i],
                       b.cut_edges, wrapped[e][i], a.residues);
        }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_hls_unwrap_cases: %s\n", e.what());
    return 2;
  }
}
