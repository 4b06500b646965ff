// Double against fixed point (compare.hpp): summaries, the target check,
// per-screen pairs, and the width sweep. Both engines see the very same
// Simulation (same photon images), so every difference is the engine's.
#include "apps/nlcwfs/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "apps/nlcwfs/progress.hpp"

namespace nlcwfs::app {
namespace {

using nlohmann::json;

json without_per_screen(json m) {
  m.erase("per_screen");
  return m;
}

// A screen's score in one engine, from its metrics_json per_screen entry.
json screen_entry(const json& e) {
  json out{{"rms_wfe_nm", e["rms_wfe_nm"]},
           {"rms_wfe_wrapped_nm", e["rms_wfe_wrapped_nm"]},
           {"strehl", e["strehl"]},
           {"iterations", e["iterations"]},
           {"converged", e["converged"]}};
  for (const char* k : {"saturations", "detector_saturations", "cycles"})
    if (e.contains(k)) out[k] = e[k];
  return out;
}

// Means over the screens where the double loop converged: a screen set that
// does not depend on the fixed engine's widths, and free of the stagnating
// screens whose end point follows LSB-level perturbations.
json double_converged(const json& per_screen) {
  int count = 0, fixed_converged = 0;
  double d = 0, f = 0;
  for (const json& e : per_screen)
    if (e["double"]["converged"].get<bool>()) {
      ++count;
      fixed_converged += e["fixed"]["converged"].get<bool>() ? 1 : 0;
      d += e["double"]["rms_wfe_nm"].get<double>();
      f += e["fixed"]["rms_wfe_nm"].get<double>();
    }
  json j{{"screens", count}, {"fixed_converged", fixed_converged}};
  if (count > 0) {
    d /= count, f /= count;
    j["double_rms_wfe_nm"] = d;
    j["fixed_rms_wfe_nm"] = f;
    j["difference_nm"] = f - d;
    j["allowed_nm"] = allowed_wfe_nm(d);
    j["within_target"] = f <= allowed_wfe_nm(d);
  }
  return j;
}

json sweep_row(const hls::FixedWidths& w, const json& dbl, const json& fix, const json& conv) {
  const double d = dbl["rms_wfe_nm"], f = fix["rms_wfe_nm"];
  json sweeps = json::array();
  if (in_data_sweep(w)) sweeps.push_back("data");
  if (in_cordic_sweep(w)) sweeps.push_back("cordic");
  return {{"data_bits", w.data_bits},
          {"coef_bits", w.coef_bits},
          {"cordic_iters", w.cordic_iters},
          {"sweeps", sweeps},
          {"rms_wfe_nm", f},
          {"rms_wfe_wrapped_nm", fix["rms_wfe_wrapped_nm"]},
          {"strehl", fix["strehl"]},
          {"iterations", fix["iterations"]},
          {"converged", fix["converged"]},
          {"saturations", fix["saturations"]},
          {"detector_saturations", fix["detector_saturations"]},
          {"cycles", fix["cycles"]},
          {"difference_nm", f - d},
          {"allowed_nm", allowed_wfe_nm(d)},
          {"within_target", f <= allowed_wfe_nm(d)},
          {"double_converged", conv}};
}

}  // namespace

double allowed_wfe_nm(double d) { return d + std::max(0.5, 0.05 * d); }

json compare_json(const SensorOptions& o, const Simulation& sim, const Reconstruction& dbl,
                  const Reconstruction& fix) {
  if (!sim.has_truth) throw std::invalid_argument("compare: the simulation has no true phase to score against");
  const json md = metrics_json(sim, dbl), mf = metrics_json(sim, fix);
  json per = json::array();
  for (std::size_t s = 0; s < sim.screens.size(); ++s) {
    const json d = screen_entry(md["per_screen"][s]), f = screen_entry(mf["per_screen"][s]);
    per.push_back({{"seed", sim.seeds[s]},
                   {"double", d},
                   {"fixed", f},
                   {"difference_nm", f["rms_wfe_nm"].get<double>() - d["rms_wfe_nm"].get<double>()}});
  }
  const double d = md["rms_wfe_nm"], f = mf["rms_wfe_nm"];
  const SensorSetup& s = sim.setup;
  return {{"double", without_per_screen(md)},
          {"fixed", without_per_screen(mf)},
          {"saturations", mf["saturations"]},
          {"detector_saturations", mf["detector_saturations"]},
          {"difference_nm", f - d},
          {"allowed_nm", allowed_wfe_nm(d)},
          {"within_target", f <= allowed_wfe_nm(d)},
          {"double_converged", double_converged(per)},
          {"widths", mf["widths"]},
          {"d_r0", o.d_r0},
          {"px_per_r0", o.px_per_r0},
          {"oversample", o.oversample},
          {"n", s.grid.n},
          {"dx_m", s.grid.dx},
          {"detector_px", s.detector_px},
          {"planes_m", s.planes},
          {"screens", sim.screens.size()},
          {"seed", o.seed},
          {"tol_m", o.tol},
          {"max_iter", o.max_iter},
          {"per_screen", per}};
}

bool in_data_sweep(const hls::FixedWidths& w) {
  return w.coef_bits == w.data_bits && w.cordic_iters == hls::FixedWidths{}.cordic_iters;
}

bool in_cordic_sweep(const hls::FixedWidths& w) {
  const hls::FixedWidths d;
  return w.data_bits == d.data_bits && w.coef_bits == d.coef_bits;
}

std::vector<hls::FixedWidths> sweep_widths() {
  std::vector<hls::FixedWidths> data, cordic;
  for (const hls::FixedWidths& w : hls::supported_widths()) {
    if (in_data_sweep(w)) data.push_back(w);
    else if (in_cordic_sweep(w)) cordic.push_back(w);  // the default is in the data sweep already
  }
  std::sort(data.begin(), data.end(), [](auto& a, auto& b) { return a.data_bits < b.data_bits; });
  std::sort(cordic.begin(), cordic.end(), [](auto& a, auto& b) { return a.cordic_iters < b.cordic_iters; });
  data.insert(data.end(), cordic.begin(), cordic.end());
  return data;
}

int sweep_grid(const SensorOptions& o) {
  const std::vector<hls::FixedWidths> widths = sweep_widths();
  auto carries_all = [&](int n) {
    return std::all_of(widths.begin(), widths.end(), [&](const hls::FixedWidths& w) { return hls::supported(n, w); });
  };
  std::string sizes;
  for (int n : hls::supported_sizes())
    if (carries_all(n)) sizes += (sizes.empty() ? "" : ", ") + std::to_string(n);
  const int want = o.setup().grid.n;
  if (o.n > 0) {
    if (!carries_all(o.n))
      throw std::invalid_argument("compare --sweep-bits: n = " + std::to_string(o.n) +
                                  " does not carry the width sweep; allowed n: " + sizes + " (or 0: from the design)");
    return o.n;
  }
  for (int n : hls::supported_sizes())
    if (n >= want && carries_all(n)) return n;
  throw std::invalid_argument("compare --sweep-bits: the design's n = " + std::to_string(want) +
                              " is larger than every size that carries the width sweep (" + sizes +
                              "); allowed: a design with n <= the largest of them");
}

json run_sweep(const SensorOptions& base, const std::vector<double>& d_r0s, const std::vector<int>& oversamples) {
  const std::vector<hls::FixedWidths> widths = sweep_widths();
  // Every configuration is checked before the first one runs.
  std::vector<SensorOptions> configs;
  for (double d : d_r0s)
    for (int k : oversamples) {
      SensorOptions o = base;
      o.d_r0 = d;
      o.oversample = k;
      o.n = sweep_grid(o);
      o.setup();
      configs.push_back(o);
    }
  const GsConfig gs = base.gs();
  json out{{"screens", base.screens},
           {"seed", base.seed},
           {"px_per_r0", base.px_per_r0},
           {"tol_m", base.tol},
           {"max_iter", base.max_iter},
           {"pupil_amplitude", gs.pupil_amplitude},
           {"relax", gs.amplitude_relax},
           {"configurations", json::array()}};
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const SensorOptions& o = configs[c];
    char tag[96];
    std::snprintf(tag, sizeof tag, "sweep %zu/%zu (D/r0 %g, K %d, N %d): ", c + 1, configs.size(), o.d_r0,
                  o.oversample, o.n);
    const Simulation sim = simulate_screens(o);
    const Reconstruction dbl = reconstruct_screens(sim, gs);
    const json md = metrics_json(sim, dbl);
    json rows = json::array();
    Progress progress(std::string(tag) + "fixed-point width", int(widths.size()));
    for (const hls::FixedWidths& w : widths) {
      const Reconstruction fix = reconstruct_screens_fixed(sim, gs, w, "");
      const json cmp = compare_json(o, sim, dbl, fix);
      rows.push_back(sweep_row(w, md, cmp["fixed"], cmp["double_converged"]));
      progress.step();
    }
    const SensorSetup& s = sim.setup;
    out["configurations"].push_back({{"d_r0", o.d_r0},
                                     {"oversample", o.oversample},
                                     {"n", s.grid.n},
                                     {"dx_m", s.grid.dx},
                                     {"detector_px", s.detector_px},
                                     {"planes_m", s.planes},
                                     {"double", without_per_screen(md)},
                                     {"runs", rows}});
  }
  return out;
}

}  // namespace nlcwfs::app
