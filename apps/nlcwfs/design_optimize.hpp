// nlcwfs design --optimize (docs/usage.md, "design"): the rule's symmetric
// four planes refined by simulation. Each point of the search
// (design_search.hpp) is a study configuration, run as a study point runs it
// (study_point.hpp) on --screens seeded screens: the design's loop order
// (+Z_far, -Z_far, +Z_near, -Z_near), the default GS method, one detector crop
// for the whole search (the one for the farthest Z_far allowed), each point on
// the grid of its own farthest plane (study_grid.hpp), its screens cut from
// the widest one. Points are spread over --threads workers and reduced in
// screen order, so the output is the same for every thread count.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/nlcwfs/design_report.hpp"
#include "apps/nlcwfs/design_search.hpp"
#include "apps/nlcwfs/options.hpp"

namespace nlcwfs::app {

struct OptimizeOptions {
  bool optimize = false;
  int screens = 4;
  std::uint64_t seed = 1;
  std::string fft = kDefaultFft;
  int oversample = 4;
  double tol = GsConfig::kDefaultTol;  // m: the GS loop's stop, as the other commands' --tol
  int threads = 1;
  int evaluations = 32;
  double far_max = 0;  // m; 0 (not given): 4 times the rule's Z_far
};

// --optimize and the search's flags: --screens, --seed, --fft, --oversample,
// --tol, --threads, --evaluations, --far-max (the shared flags' kinds and ranges).
void add_optimize_flags(CLI::App* c, OptimizeOptions& o);

// The search's flags need --optimize: throws naming the first one given
// without it.
void check_optimize_flags(const CLI::App& c, const OptimizeOptions& o);

// What the search runs: the sensor of every point, the box and its crop.
struct SearchPlan {
  SensorOptions base;   // the design's optics and the search's screens; no planes
  SearchBox box;
  int detector_px = 0;  // the crop for planes at box.z_far_hi
  int threads = 1;
};

// Checks the flags (a bad value named by its flag) and sizes the crop.
SearchPlan plan_search(const DesignOptions& d, const OptimizeOptions& o);

// The plan as the JSON "search" object: box, steps, budget, screens, seeds.
nlohmann::json search_json(const SearchPlan& plan);

// Runs the search; `on_tried` gets each point's JSON row once it is scored.
// Returns {"tried", "rule", "chosen", "gain_percent", "ended",
// "chosen_design"} (docs/usage.md, "design").
nlohmann::json run_search(const SearchPlan& plan, const std::function<void(const nlohmann::json&)>& on_tried);

}  // namespace nlcwfs::app
