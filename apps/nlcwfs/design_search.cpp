// The compass search (design_search.hpp).
#include "apps/nlcwfs/design_search.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace nlcwfs::app {

bool scores_lower(const TrialScore& a, const TrialScore& b) {
  // Converged screens first: a plane set where a screen runs to the loop
  // cap sits at the failing edge Z_near -> Z_far (docs/results.md,
  // "design --optimize"), however low its mean sigma.
  if (a.converged != b.converged) return a.converged > b.converged;
  if (a.rms_wfe_nm != b.rms_wfe_nm) return a.rms_wfe_nm < b.rms_wfe_nm;
  return a.iterations < b.iterations;
}

double lattice_z(double rule, int k) {
  static const double kQuarterOctave[4] = {1.0, std::pow(2.0, 0.25), std::sqrt(2.0), std::pow(2.0, 0.75)};
  const int octaves = k >= 0 ? k / 4 : -((-k + 3) / 4);  // floor(k / 4)
  return std::ldexp(rule * kQuarterOctave[k - 4 * octaves], octaves);
}

namespace {

Trial point_at(const SearchBox& box, int near_k, int far_k, int step) {
  Trial t;
  t.near_k = near_k;
  t.far_k = far_k;
  t.z_near = lattice_z(box.z_near_rule, near_k);
  t.z_far = lattice_z(box.z_far_rule, far_k);
  t.step = step;
  return t;
}

bool inside(const SearchBox& box, const Trial& t) {
  return t.z_near >= box.z_near_lo && t.z_near <= box.z_near_hi && t.z_far >= box.z_far_lo &&
         t.z_far <= box.z_far_hi && t.z_near < t.z_far;
}

}  // namespace

SearchResult compass_search(const SearchBox& box, const EvaluatePoints& evaluate,
                            const std::function<void(const Trial&)>& on_tried) {
  SearchResult r;
  std::map<std::pair<int, int>, std::size_t> seen;  // lattice point -> index into r.tried
  auto run_batch = [&](std::vector<Trial> batch) {
    const std::vector<TrialScore> scores = evaluate(batch);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      batch[i].score = scores[i];
      seen[{batch[i].near_k, batch[i].far_k}] = r.tried.size();
      r.tried.push_back(batch[i]);
      on_tried(r.tried.back());
    }
  };
  run_batch({point_at(box, 0, 0, 0)});
  std::size_t centre = 0;
  for (int step : kSearchSteps) {
    for (;;) {
      const Trial c = r.tried[centre];  // a copy: run_batch grows r.tried
      const std::pair<int, int> moves[4] = {{step, 0}, {-step, 0}, {0, step}, {0, -step}};
      std::vector<std::pair<int, int>> polled;  // the neighbours in the box, in poll order
      std::vector<Trial> fresh;
      for (const auto& [dn, df] : moves) {
        const Trial t = point_at(box, c.near_k + dn, c.far_k + df, step);
        if (!inside(box, t)) continue;
        polled.push_back({t.near_k, t.far_k});
        if (seen.count(polled.back()) == 0) fresh.push_back(t);
      }
      // The budget: the first points in poll order that it still allows.
      const std::size_t left = std::size_t(box.max_evaluations) - r.tried.size();
      const bool cut = fresh.size() > left;
      if (cut) fresh.resize(left);
      if (!fresh.empty()) run_batch(fresh);
      std::size_t best = centre;
      for (const auto& p : polled) {
        const auto it = seen.find(p);
        if (it != seen.end() && scores_lower(r.tried[it->second].score, r.tried[best].score)) best = it->second;
      }
      const bool moved = best != centre;
      centre = best;
      // Spent: stop, unless this poll ended the search anyway (the finest step found nothing lower).
      const bool finished = !moved && step == kSearchSteps.back();
      if (cut || (r.tried.size() >= std::size_t(box.max_evaluations) && !finished)) {
        r.chosen = centre;
        r.budget_spent = true;
        return r;
      }
      if (!moved) break;
    }
  }
  r.chosen = centre;
  return r;
}

}  // namespace nlcwfs::app
