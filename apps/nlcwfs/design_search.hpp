// The search of nlcwfs design --optimize (docs/usage.md, "design"): a compass
// search for the symmetric four planes' Z_near and Z_far on a log lattice
// about the rule's planes, z = z_rule 2^(k/4).
//
// From the rule's point it polls the neighbours one step away in the order
// Z_near up, Z_near down, Z_far up, Z_far down (those inside the box, with
// Z_near < Z_far), moves to the one with the lowest score if that is lower
// than the centre's, and when none is, shrinks the step: 2^(1/2), then
// 2^(1/4); it ends when the finest step finds nothing lower, or when the
// budget of evaluations is spent. The score is the mean WFE, ties broken by
// the mean loops, then by poll order. A point is evaluated once (its score is
// kept), so the centre is always the lowest-scoring point tried. Everything
// depends on the scores alone: the same scores give the same search.
#pragma once

#include <functional>
#include <vector>

namespace nlcwfs::app {

// Where the search may go, in m, and how many points it may evaluate.
struct SearchBox {
  double z_near_rule = 0, z_far_rule = 0;  // the start
  double z_near_lo = 0, z_near_hi = 0;     // Z_near within [lo, hi]
  double z_far_lo = 0, z_far_hi = 0;       // Z_far within [lo, hi]
  int max_evaluations = 1;
};

// The steps, in quarter octaves of z: 2^(2/4), then 2^(1/4).
inline const std::vector<int> kSearchSteps{2, 1};

struct TrialScore {
  double rms_wfe_nm = 0;  // mean over the screens
  double iterations = 0;  // mean loops
  int converged = 0;      // screens that reached the tolerance
  int n = 0;              // the grid the point ran on
};

struct Trial {
  int near_k = 0, far_k = 0;  // lattice indices: z = z_rule 2^(k/4)
  double z_near = 0, z_far = 0;
  int step = 0;  // the step (quarter octaves) it was polled at; 0: the start
  TrialScore score;
};

// a scores lower than b: more screens converged, else lower mean WFE, else
// fewer loops.
bool scores_lower(const TrialScore& a, const TrialScore& b);

// rule 2^(k/4), computed as rule 2^(k mod 4 / 4) scaled by a power of two,
// so that two lattice values a whole number of octaves apart keep the ratio
// of their rules exactly (Z_far = 2 Z_T at D/r0 < 6.14: Z_near never equals
// Z_far by a rounding).
double lattice_z(double rule, int k);

// Scores of points (z_near, z_far), in the order given.
using EvaluatePoints = std::function<std::vector<TrialScore>(const std::vector<Trial>& points)>;

struct SearchResult {
  std::vector<Trial> tried;  // in the order evaluated; tried[0] is the rule's point
  std::size_t chosen = 0;    // index into tried
  bool budget_spent = false; // ended by the budget, not by the finest step finding nothing lower
};

// Evaluates points in batches (one poll at a time) through `evaluate`, and
// calls `on_tried` for every point once its batch is scored.
SearchResult compass_search(const SearchBox& box, const EvaluatePoints& evaluate,
                            const std::function<void(const Trial&)>& on_tried);

}  // namespace nlcwfs::app
