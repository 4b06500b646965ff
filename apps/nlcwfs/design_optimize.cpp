// The search of nlcwfs design --optimize run on study points
// (design_optimize.hpp).
#include "apps/nlcwfs/design_optimize.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/study_configs.hpp"
#include "apps/nlcwfs/study_grid.hpp"
#include "apps/nlcwfs/study_point.hpp"
#include "apps/nlcwfs/threads_flag.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "apps/nlcwfs/worker_pool.hpp"

namespace nlcwfs::app {
namespace {

// The flags that only the search reads.
const char* const kSearchFlags[] = {"--screens", "--seed",        "--fft",     "--oversample",
                                    "--tol",     "--threads",     "--evaluations", "--far-max"};

// Z_near from the rule's over this, Z_far from its over this to its times
// this: the default map of study zmap (docs/usage.md, "study zmap").
constexpr double kBoxFactor = 4.0;

SensorOptions point_options(const SearchPlan& p, const std::vector<double>& z) {
  SensorOptions o = p.base;
  o.planes = plane_list(z);
  o.detector_px = p.detector_px;
  return with_own_grid(o);
}

// Scores points as study points: configuration 0 is the box's farthest
// plane, never run, so that every batch cuts its screens from the same
// widest screen (study_point.hpp) and a point's score does not depend on the
// batch it came in.
std::vector<TrialScore> score_points(const SearchPlan& p, const std::vector<Trial>& points, Progress& progress) {
  std::vector<StudyConfig> configs;
  const std::vector<double> widest{p.box.z_far_hi, -p.box.z_far_hi};
  configs.push_back({"far bound", widest, 0, point_options(p, widest)});
  for (const Trial& t : points) {
    const std::vector<double> z = symmetric_planes(t.z_near, t.z_far);  // the design's loop order
    configs.push_back({"point", z, 0, point_options(p, z)});
  }
  const std::vector<PreparedConfig> prepared = prepare_configs(configs, p.threads);
  const int screens = p.base.screens;
  std::vector<PointResult> slots(points.size() * std::size_t(screens));
  std::vector<PointRunner> runners(std::size_t(p.threads));
  run_parallel(int(slots.size()), p.threads, [&](int worker, int i) {
    slots[std::size_t(i)] = runners[std::size_t(worker)].run(prepared, 1 + i / screens, i % screens);
    progress.step();
  });
  std::vector<TrialScore> out;
  for (std::size_t k = 0; k < points.size(); ++k) {
    TrialScore s;
    for (int j = 0; j < screens; ++j) {  // in screen order: the same sums for every thread count
      const PointResult& r = slots[k * std::size_t(screens) + std::size_t(j)];
      s.rms_wfe_nm += r.rms_wfe_nm;
      s.iterations += r.iterations;
      s.converged += r.converged ? 1 : 0;
    }
    s.rms_wfe_nm /= screens;
    s.iterations /= screens;
    s.n = prepared[k + 1].stream.setup.grid.n;
    out.push_back(s);
  }
  return out;
}

double step_factor(int quarter_octaves) { return std::pow(2.0, quarter_octaves / 4.0); }

nlohmann::json trial_json(const Trial& t, int screens) {
  return {{"z_near_m", t.z_near},
          {"z_far_m", t.z_far},
          {"step_factor", t.step == 0 ? 1.0 : step_factor(t.step)},
          {"n", t.score.n},
          {"rms_wfe_nm", t.score.rms_wfe_nm},
          {"iterations", t.score.iterations},
          {"converged", t.score.converged},
          {"screens", screens}};
}

}  // namespace

void add_optimize_flags(CLI::App* c, OptimizeOptions& o) {
  c->add_flag("--optimize", o.optimize, "Refine Z_near and Z_far by simulation on --screens screens; prints each point tried");
  add_integer(c, "--screens", o.screens, "--optimize: screens per point", 1, kMaxScreens);
  add_seed(c, "--seed", o.seed, "--optimize: seed of screen 0 (screen s uses seed + s)");
  add_text(c, "--fft", o.fft, "--optimize: FFT backend, kiss or fftw");
  add_integer(c, "--oversample", o.oversample, "--optimize: truth oversampling K (1-16)", 1, 16);
  add_real(c, "--tol", o.tol, "--optimize: GS tolerance, RMS wavefront change, m", Bounds::at_least(0.0));
  add_threads_flag(c, o.threads);
  add_integer(c, "--evaluations", o.evaluations, "--optimize: most points evaluated, the rule's included", 1, 1000);
  add_real(c, "--far-max", o.far_max, "--optimize: farthest Z_far, m (default 4 times the rule's); the crop holds it",
           Bounds::positive());
}

void check_optimize_flags(const CLI::App& c, const OptimizeOptions& o) {
  if (o.optimize) return;
  for (const char* flag : kSearchFlags)
    if (c.count(flag) > 0)
      throw std::invalid_argument(flag_label(flag) + ": a flag of the search; allowed only with --optimize (nlcwfs "
                                                     "design alone applies the rule and simulates nothing)");
}

SearchPlan plan_search(const DesignOptions& d, const OptimizeOptions& o) {
  SearchPlan p;
  p.base.diameter = d.diameter;
  p.base.wavelength = d.wavelength;
  p.base.d_r0 = d.d_r0;
  p.base.px_per_r0 = d.px_per_r0;
  p.base.screens = o.screens;
  p.base.seed = o.seed;
  p.base.fft = o.fft;
  p.base.oversample = o.oversample;
  p.base.tol = o.tol;
  p.threads = o.threads;
  try {
    parse_fft_backend(o.fft);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(flag_label("--fft") + ": " + e.what());
  }
  const Design rule = p.base.design();  // the rule's planes, a bad optics flag named
  const double paper_far = DesignInput{}.c_far * d.diameter * d.diameter / d.wavelength;
  SearchBox& b = p.box;
  b.z_near_rule = rule.z_near;
  b.z_far_rule = rule.z_far;
  b.z_near_lo = rule.z_near / kBoxFactor;
  // No bound of its own above: Z_near < Z_far bounds it (at D/r0 = 16 the
  // map's best cell is at 4 Z_T, its largest Z_near; docs/results.md).
  // The paper's C D^2/lambda is a lower bound on Z_far (model/design.hpp).
  b.z_far_lo = std::max(rule.z_far / kBoxFactor, paper_far);
  b.z_far_hi = o.far_max > 0 ? o.far_max : rule.z_far * kBoxFactor;
  b.z_near_hi = b.z_far_hi;
  b.max_evaluations = o.evaluations;
  const std::string far_label =
      o.far_max > 0 ? flag_value("--far-max", o.far_max) : "the search's far bound 4 Z_far = " + number_text(b.z_far_hi) + " m (--far-max)";
  if (b.z_far_hi < rule.z_far)
    throw std::invalid_argument(far_label + ": below the rule's Z_far = " + number_text(rule.z_far) +
                                " m, where the search starts; allowed: --far-max >= " + number_text(rule.z_far));
  // The crop and the widest grid hold the farthest plane: refuse it here, named, rather than as a plane list.
  // The smallest grid, as study_grid.hpp sizes a point's (grid_needed would round it to a power of two).
  const double need = grid_minimum(rule, p.base.design_input(), b.z_far_hi);
  if (!(need <= kMaxGrid))
    throw std::invalid_argument(far_label + ": planes there need a grid of n >= " + number_text(need) + " px at dx = " +
                                number_text(rule.dx) + " m; allowed: n <= " + std::to_string(kMaxGrid) +
                                " (a nearer --far-max, fewer px per r0 or a smaller D/r0)");
  SensorOptions widest = p.base;
  widest.planes = plane_list({b.z_far_hi, -b.z_far_hi});
  p.detector_px = widest.setup().detector_px;
  p.base.setup();  // the seed and screen count, checked with their flags' names
  return p;
}

nlohmann::json search_json(const SearchPlan& p) {
  const SearchBox& b = p.box;
  nlohmann::json steps = nlohmann::json::array();
  for (int s : kSearchSteps) steps.push_back(step_factor(s));
  const std::uint64_t last_seed = p.base.screen_seed(p.base.screens - 1);
  return {{"z_near_range_m", {b.z_near_lo, b.z_near_hi}},
          {"z_far_range_m", {b.z_far_lo, b.z_far_hi}},
          {"step_factors", steps},
          {"max_evaluations", b.max_evaluations},
          {"screens", p.base.screens},
          {"seeds", {p.base.seed, last_seed}},
          {"fft", p.base.fft},
          {"oversample", p.base.oversample},
          {"tol_m", p.base.tol},
          {"detector_px", p.detector_px}};
}

nlohmann::json run_search(const SearchPlan& p, const std::function<void(const nlohmann::json&)>& on_tried) {
  const int screens = p.base.screens;
  SearchResult r;
  {
    Progress progress("point", p.box.max_evaluations * screens);  // the bound; the search may end sooner
    r = compass_search(
        p.box, [&](const std::vector<Trial>& points) { return score_points(p, points, progress); },
        [&](const Trial& t) { on_tried(trial_json(t, screens)); });
  }
  nlohmann::json j;
  j["tried"] = nlohmann::json::array();
  for (const Trial& t : r.tried) j["tried"].push_back(trial_json(t, screens));
  const Trial& rule = r.tried.front();
  const Trial& best = r.tried[r.chosen];
  j["rule"] = trial_json(rule, screens);
  j["chosen"] = trial_json(best, screens);
  j["chosen_index"] = r.chosen;
  j["gain_percent"] = 100.0 * (rule.score.rms_wfe_nm - best.score.rms_wfe_nm) / rule.score.rms_wfe_nm;
  j["ended"] = r.budget_spent ? "budget spent" : "the finest step found nothing lower";
  // The chosen planes as the design calculator would size them (model/design.hpp).
  const DesignInput in = p.base.design_input();
  Design d = design_sensor(in);
  d.z_near = best.z_near;
  d.z_far = best.z_far;
  fit_grid(d, in, d.z_far);
  j["chosen_design"] = {{"z_near_m", d.z_near}, {"z_far_m", d.z_far},         {"planes_m", d.planes()},
                        {"far_beam_m", d.far_beam_m}, {"detector_px", d.detector_px}, {"n", d.n}};
  return j;
}

}  // namespace nlcwfs::app
