// nlcwfs design: plane distances, sampling, grid and detector size for a
// telescope, and the paper's conversion of distances to other D and lambda at
// equal Fresnel number; with --optimize, the rule's planes refined by
// simulation (design_optimize.hpp), every point tried printed as it is scored.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/design_optimize.hpp"
#include "apps/nlcwfs/design_report.hpp"

namespace nlcwfs::app {
namespace {

void run_design(const DesignOptions& o) {
  const nlohmann::json j = design_report(o);
  const std::vector<std::string> warnings = j["warnings"];
  const double r0 = j["r0_m"], z_near = j["z_near_m"], z_far = j["z_far_m"], dx = j["dx_m"];
  const double pupil_px = j["pupil_px"], far_beam_m = j["far_beam_m"];
  const int detector_px = j["detector_px"], n = j["n"];
  const auto& table = j["conversion"];

  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("nlCWFS design  D = %g m, lambda = %g m, D/r0 = %g (r0 = %g m)\n", o.diameter, o.wavelength, o.d_r0, r0);
    // Z_near = Z_far / 2^(3/2) within [Z_T, 4 Z_T] (model/design.hpp): name the rule that set it.
    std::printf("  Z_T    = 2 r0^2/lambda   %12.1f m\n", j["z_talbot_m"].get<double>());
    std::printf("  Z_near = %-16s%12.1f m   Fresnel number %.4g\n", j["z_near_rule"].get<std::string>().c_str(),
                z_near, j["fresnel_near"].get<double>());
    // Z_far = max(C D^2/lambda, 2 Z_T) (model/design.hpp): name the bound that set it.
    std::printf("  Z_far  = %-16s%12.1f m   Fresnel number %.4g   (0.106 D^2/lambda = %.1f m, 2 Z_T = %.1f m)\n",
                j["z_far_rule"] == "2 Z_T" ? "2 Z_T" : "0.106 D^2/lambda", z_far, j["fresnel_far"].get<double>(),
                j["z_far_paper_m"].get<double>(), j["z_far_talbot_m"].get<double>());
    std::printf("  planes (loop order P1..P4): %g, %g, %g, %g m\n", z_far, -z_far, z_near, -z_near);
    std::printf("  pitch dx = r0/%g          %12.6g m   pupil %.1f px\n", o.px_per_r0, dx, pupil_px);
    std::printf("  far-plane beam            %12.4g m   detector %d px, grid N = %d\n", far_beam_m, detector_px, n);
    std::printf("  same Fresnel numbers at lambda = %g m:\n      D (m)     Z_near (m)      Z_far (m)\n",
                o.wavelength);
    for (const auto& row : table)
      std::printf("  %9.3g %14.1f %14.1f\n", row["diameter_m"].get<double>(), row["z_near_m"].get<double>(),
                  row["z_far_m"].get<double>());
  }
  for (const auto& w : warnings) std::cerr << "nlcwfs: warning: " << w << "\n";
}

void print_point(const char* label, const nlohmann::json& t) {
  std::printf("  %-10s %11.3f %11.3f %6d %10.3f %7.2f %6d/%d\n", label, t["z_near_m"].get<double>() / 1e3,
              t["z_far_m"].get<double>() / 1e3, t["n"].get<int>(), t["rms_wfe_nm"].get<double>(),
              t["iterations"].get<double>(), t["converged"].get<int>(), t["screens"].get<int>());
}

// A row as it is scored. On a terminal the progress line (stderr) is cleared
// first, so the row does not land after it.
void print_tried(const nlohmann::json& t) {
  if (::isatty(1) == 1 && ::isatty(2) == 1) std::printf("\r\033[K");
  const double f = t["step_factor"];
  char step[16];
  std::snprintf(step, sizeof step, f == 1.0 ? "rule" : "x%.4f", f);
  print_point(step, t);
  std::fflush(stdout);
}

void run_optimize(const DesignOptions& o, const OptimizeOptions& opt) {
  const nlohmann::json report = design_report(o);
  const SearchPlan plan = plan_search(o, opt);
  const nlohmann::json search = search_json(plan);
  for (const std::string w : report["warnings"]) std::cerr << "nlcwfs: warning: " << w << "\n";
  if (!o.json) {
    std::printf("nlCWFS design --optimize  D = %g m, lambda = %g m, D/r0 = %g (r0 = %g m)\n", o.diameter,
                o.wavelength, o.d_r0, report["r0_m"].get<double>());
    std::printf("  search: the symmetric four planes (+Zf, -Zf, +Zn, -Zn), from the rule's; steps x2^(1/2), then x2^(1/4)\n");
    std::printf("  Z_near from %.3f km (the rule's Z_near/4), Z_far %.3f-%.3f km (from C D^2/lambda or Z_far/4, to 4 Z_far or "
                "--far-max), Z_near < Z_far\n",
                search["z_near_range_m"][0].get<double>() / 1e3, search["z_far_range_m"][0].get<double>() / 1e3,
                search["z_far_range_m"][1].get<double>() / 1e3);
    std::printf("  one %d px detector crop, the beam's at Z_far = %.3f km; each point on the grid N of its own far plane\n",
                plan.detector_px, search["z_far_range_m"][1].get<double>() / 1e3);
    std::printf("  at most %d points x %d screens (seeds %llu-%llu), default GS method, fft %s, oversample %d\n",
                plan.box.max_evaluations, plan.base.screens, (unsigned long long)search["seeds"][0].get<std::uint64_t>(),
                (unsigned long long)search["seeds"][1].get<std::uint64_t>(), plan.base.fft.c_str(), plan.base.oversample);
    std::printf("  %-10s %11s %11s %6s %10s %7s %8s\n", "step", "Z_near (km)", "Z_far (km)", "N", "WFE (nm)", "loops",
                "converged");
  }
  const nlohmann::json r = run_search(plan, [&](const nlohmann::json& t) {
    if (!o.json) print_tried(t);
  });
  if (o.json) {
    nlohmann::json j = r;
    j["design"] = report;
    j["search"] = search;
    std::cout << j.dump(2) << "\n";
    return;
  }
  const auto& cd = r["chosen_design"];
  std::printf("  %zu points tried (%s); chosen against the rule's, same screens:\n", r["tried"].size(),
              r["ended"].get<std::string>().c_str());
  print_point("rule", r["rule"]);
  print_point("chosen", r["chosen"]);
  std::printf("  gain: mean WFE %.1f%% lower (%.3f -> %.3f nm), loops %.2f -> %.2f\n", r["gain_percent"].get<double>(),
              r["rule"]["rms_wfe_nm"].get<double>(), r["chosen"]["rms_wfe_nm"].get<double>(),
              r["rule"]["iterations"].get<double>(), r["chosen"]["iterations"].get<double>());
  std::printf("  chosen planes (loop order P1..P4): %.17g, %.17g, %.17g, %.17g m\n", cd["planes_m"][0].get<double>(),
              cd["planes_m"][1].get<double>(), cd["planes_m"][2].get<double>(), cd["planes_m"][3].get<double>());
  std::printf("  their design: far-plane beam %.4g m, detector %d px, grid N = %d\n", cd["far_beam_m"].get<double>(),
              cd["detector_px"].get<int>(), cd["n"].get<int>());
}

}  // namespace

void register_design(CLI::App& app) {
  auto o = std::make_shared<DesignOptions>();
  auto opt = std::make_shared<OptimizeOptions>();
  CLI::App* c = app.add_subcommand("design", "Plane distances, pitch and grid for a telescope");
  add_design_flags(c, *o);
  add_optimize_flags(c, *opt);
  c->callback([o, opt, c] {
    check_optimize_flags(*c, *opt);
    if (opt->optimize)
      run_optimize(*o, *opt);
    else
      run_design(*o);
  });
}

}  // namespace nlcwfs::app
